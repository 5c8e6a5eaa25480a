#include "fuzz_input.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>

#include "tsd/core/error.hpp"

namespace tsd::fuzz {

std::vector<std::string> split_parts(const std::uint8_t* data, std::size_t size,
                                     std::size_t max_parts) {
  const std::string_view in(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> parts;
  std::size_t from = 0;
  while (parts.size() + 1 < max_parts) {
    const std::size_t at = in.find(kSeparator, from);
    if (at == std::string_view::npos) break;
    parts.emplace_back(in.substr(from, at - from));
    from = at + kSeparator.size();
  }
  parts.emplace_back(in.substr(from));
  parts.resize(max_parts);
  return parts;
}

namespace {

struct Scratch {
  std::string dir;
  Scratch() {
    std::string pattern = (std::filesystem::temp_directory_path() / "tsd-fuzz-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) {
      std::perror("tsd fuzz: cannot make a scratch directory");
      std::abort();
    }
    dir = pattern;
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

}  // namespace

const std::string& scratch_dir() {
  static const Scratch scratch;
  return scratch.dir;
}

std::string scratch_file(const std::string& name, std::string_view content) {
  const std::string path = scratch_dir() + "/" + name;
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(content.data(), static_cast<std::streamsize>(content.size()));
  if (!out.flush()) {
    std::fprintf(stderr, "tsd fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
  return path;
}

void expect_answer(void (*body)(const std::vector<std::string>&),
                   const std::vector<std::string>& parts) {
  try {
    body(parts);
  } catch (const Error& e) {
    if (std::getenv("TSD_FUZZ_VERBOSE") != nullptr) {
      std::fprintf(stderr, "answered %d: %s: %s\n", e.exit_code(), e.subject().c_str(), e.what());
    }
    if (e.kind() == ErrorKind::kInternal) {
      std::fprintf(stderr, "tsd fuzz: internal error: %s: %s\n", e.subject().c_str(), e.what());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tsd fuzz: not a tsd::Error: %s\n", e.what());
    std::abort();
  }
}

}  // namespace tsd::fuzz
