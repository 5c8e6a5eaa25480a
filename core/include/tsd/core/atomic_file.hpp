#pragma once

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

/// Reads a whole file. Throws Error(kNoInput) when it is missing or unreadable.
std::string read_file(const std::string& path);

}  // namespace tsd
