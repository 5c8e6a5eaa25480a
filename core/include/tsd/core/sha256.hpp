#pragma once
// SHA-256 (FIPS 180-4), for the checksum model.json records of its weights: the same hex digest
// `sha256sum weights.safetensors` prints.

#include <string>
#include <string_view>

namespace tsd {

/// The SHA-256 digest of `bytes` as 64 lowercase hex digits.
std::string sha256_hex(std::string_view bytes);

}  // namespace tsd
