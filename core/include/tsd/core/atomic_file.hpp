#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace tsd {

/// One output: path and whole content. Path "-" means stdout.
using OutputFile = std::pair<std::string, std::string>;

/// Writes every file through a temporary file in its folder and a rename, so a reader never
/// sees a half-written file. All temporaries are written first: when any cannot be, none of the
/// outputs is created, the temporaries are removed, and Error(kCantCreate) names the path.
void write_files_atomic(const std::vector<OutputFile>& files);

/// write_files_atomic for one file.
void write_file_atomic(const std::string& path, std::string_view content);

/// Removes from `dir` the temporary files write_files_atomic left beside the outputs `names`
/// (".NAME.tmpPID") in processes of this host that are no longer running (killed mid-write);
/// returns how many. Never touches another file, or a live process's temporaries.
int remove_stale_temporaries(const std::string& dir, const std::vector<std::string>& names);

/// The most read_file reads unless told otherwise: 1 GiB.
inline constexpr std::uint64_t kMaxReadBytes = std::uint64_t{1} << 30;

/// Reads a whole file of at most `max_bytes` bytes (a device such as /dev/zero, or a file
/// growing under it, is stopped there). Throws Error(kNoInput) when it is missing or
/// unreadable, Error(kInvalidData) naming the limit when it is longer.
std::string read_file(const std::string& path, std::uint64_t max_bytes = kMaxReadBytes);

}  // namespace tsd
