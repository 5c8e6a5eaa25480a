#pragma once

#include <string>
#include <string_view>

namespace tsd {

/// Writes `content` to `path` through a temporary file in the same folder and a rename, so a
/// reader never sees a half-written file. Throws Error(kCantCreate) naming the path on failure;
/// on failure nothing is left at `path` or beside it. "-" writes to stdout.
void write_file_atomic(const std::string& path, std::string_view content);

/// Reads a whole file. Throws Error(kNoInput) when it is missing or unreadable.
std::string read_file(const std::string& path);

}  // namespace tsd
