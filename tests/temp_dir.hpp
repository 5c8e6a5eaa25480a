#pragma once
// A fresh, uniquely named directory for one test (mkdtemp), removed with everything in it when
// it goes out of scope: suites running at once (ctest -j, two checkouts) never share a folder.

#include <stdlib.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace tsd::test {

class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    std::string pattern = (std::filesystem::temp_directory_path() / ("tsd_" + tag + "_XXXXXX"));
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp " + pattern);
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// The path of `name` inside it.
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace tsd::test
