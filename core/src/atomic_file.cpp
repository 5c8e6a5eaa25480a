#include "tsd/core/atomic_file.hpp"

#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "tsd/core/error.hpp"

namespace tsd {

namespace {

std::filesystem::path temp_beside(const std::string& path) {
  const std::filesystem::path target(path);
  return target.parent_path() /
         ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()));
}

/// Writes `content` to `tmp`; returns an error message, empty on success.
std::string stage(const std::filesystem::path& tmp, std::string_view content) {
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) return std::string("cannot write: ") + std::strerror(errno);
  const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  const bool closed = std::fclose(f) == 0;
  return ok && closed ? "" : "cannot write: short write (disk full?)";
}

}  // namespace

void write_files_atomic(const std::vector<OutputFile>& files) {
  std::vector<std::filesystem::path> staged;
  auto discard = [&staged] {
    std::error_code ec;
    for (const auto& t : staged) std::filesystem::remove(t, ec);
  };
  for (const auto& [path, content] : files) {
    if (path == "-") continue;
    const auto tmp = temp_beside(path);
    const std::string why = stage(tmp, content);
    staged.push_back(tmp);
    if (!why.empty()) {
      discard();
      throw Error(ErrorKind::kCantCreate, path, why);
    }
  }
  std::size_t next = 0;
  for (const auto& [path, content] : files) {
    if (path == "-") {
      std::cout << content << std::flush;
      continue;
    }
    std::error_code ec;
    std::filesystem::rename(staged[next], path, ec);
    if (ec) {
      staged.erase(staged.begin(), staged.begin() + static_cast<std::ptrdiff_t>(next));
      discard();
      throw Error(ErrorKind::kCantCreate, path, "cannot write: " + ec.message());
    }
    ++next;
  }
}

void write_file_atomic(const std::string& path, std::string_view content) {
  write_files_atomic({{path, std::string(content)}});
}

std::string read_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw Error(ErrorKind::kNoInput, path, "cannot read: is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw Error(ErrorKind::kNoInput, path, std::string("cannot read: ") + std::strerror(errno));
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace tsd
