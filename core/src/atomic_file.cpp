#include "tsd/core/atomic_file.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "tsd/core/error.hpp"

namespace tsd {

namespace {

/// The start of the temporary file's name for an output named `filename`: ".NAME.tmp" (then the
/// writing process's id).
std::string temp_lead(const std::string& filename) {
  return "." + filename + ".tmp";
}

std::filesystem::path temp_beside(const std::string& path) {
  const std::filesystem::path target(path);
  return target.parent_path() /
         (temp_lead(target.filename().string()) + std::to_string(::getpid()));
}

/// Fault injection, for the test that kills tsdtrain mid-write (tests/apps/kill_resume.sh):
/// with TSD_TEST_KILL=stage:N in the environment the process sends itself SIGKILL half-way
/// through writing its N-th temporary file, with rename:N just before its N-th rename into
/// place (counted over all of the process's writes). Unset, as always outside that test: false.
bool kill_point(const char* where) {
  static const std::pair<std::string, long> at = [] {
    const char* v = std::getenv("TSD_TEST_KILL");
    const std::string s = v != nullptr ? v : "";
    const auto colon = s.find(':');
    if (colon == std::string::npos) return std::pair<std::string, long>{"", 0};
    return std::pair<std::string, long>{s.substr(0, colon), std::atol(s.c_str() + colon + 1)};
  }();
  if (at.second <= 0 || at.first != where) return false;
  static std::atomic<long> count{0};
  return ++count == at.second;
}

void die_now() {
  std::fflush(nullptr);
  ::kill(::getpid(), SIGKILL);
}

/// Writes `content` to `tmp`; returns an error message, empty on success.
std::string stage(const std::filesystem::path& tmp, std::string_view content) {
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (f == nullptr) return std::string("cannot write: ") + std::strerror(errno);
  if (kill_point("stage")) {
    std::fwrite(content.data(), 1, content.size() / 2, f);
    die_now();
  }
  const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  const bool closed = std::fclose(f) == 0;
  return ok && closed ? "" : "cannot write: short write (disk full?)";
}

/// `path` with symbolic links followed (so /dev/stdout becomes what fd 1 is), or `path` itself
/// when it names nothing yet. A rename then replaces the link's target, never the link.
std::string resolved(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_symlink(std::filesystem::symlink_status(path, ec))) return path;
  const auto target = std::filesystem::canonical(path, ec);
  return ec ? path : target.string();
}

/// True when `path` names something that is there and is not a regular file (a device such as
/// /dev/null, a FIFO): it is written in place, never replaced by a rename.
bool special(const std::string& path) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  return !ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st) &&
         !std::filesystem::is_directory(st);
}

/// Writes `content` straight into `path`, or throws Error(kCantCreate) with the reason.
void write_in_place(const std::string& path, std::string_view content) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) {
    throw Error(ErrorKind::kCantCreate, path, std::string("cannot write: ") + std::strerror(errno));
  }
  const bool ok = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  const int write_errno = errno;
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    throw Error(ErrorKind::kCantCreate, path,
                std::string("cannot write: ") + std::strerror(ok ? errno : write_errno));
  }
}

}  // namespace

void write_files_atomic(const std::vector<OutputFile>& files) {
  std::vector<std::filesystem::path> staged;
  auto discard = [&staged] {
    std::error_code ec;
    for (const auto& t : staged) std::filesystem::remove(t, ec);
  };
  for (const auto& [given, content] : files) {
    if (given == "-") continue;
    const std::string path = resolved(given);
    if (special(path)) continue;
    const auto tmp = temp_beside(path);
    const std::string why = stage(tmp, content);
    staged.push_back(tmp);
    if (!why.empty()) {
      discard();
      throw Error(ErrorKind::kCantCreate, given, why);
    }
  }
  std::size_t next = 0;
  // The temporaries not yet renamed go when an output fails half-way.
  auto fail_after = [&](const Error& e) {
    staged.erase(staged.begin(), staged.begin() + static_cast<std::ptrdiff_t>(next));
    discard();
    throw e;
  };
  // Stdout first: it cannot be taken back, so a failure there leaves no file either.
  for (const auto& [given, content] : files) {
    if (given != "-") continue;
    errno = 0;
    std::cout << content << std::flush;
    if (!std::cout) {
      fail_after(Error(ErrorKind::kCantCreate, "stdout",
                       std::string("cannot write: ") + std::strerror(errno != 0 ? errno : EIO)));
    }
  }
  for (const auto& [given, content] : files) {
    if (given == "-") continue;
    const std::string path = resolved(given);
    if (special(path)) {
      try {
        write_in_place(path, content);
      } catch (const Error& e) {
        fail_after(e);
      }
      continue;
    }
    std::error_code ec;
    if (kill_point("rename")) die_now();
    std::filesystem::rename(staged[next], path, ec);
    if (ec) {
      staged.erase(staged.begin(), staged.begin() + static_cast<std::ptrdiff_t>(next));
      discard();
      throw Error(ErrorKind::kCantCreate, given, "cannot write: " + ec.message());
    }
    ++next;
  }
}

void write_file_atomic(const std::string& path, std::string_view content) {
  write_files_atomic({{path, std::string(content)}});
}

int remove_stale_temporaries(const std::string& dir, const std::vector<std::string>& names) {
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string file = entry.path().filename().string();
    for (const std::string& name : names) {
      const std::string lead = temp_lead(name);
      if (file.size() <= lead.size() || file.compare(0, lead.size(), lead) != 0 ||
          file.find_first_not_of("0123456789", lead.size()) != std::string::npos ||
          !entry.is_regular_file(ec)) {
        continue;
      }
      const long pid = std::atol(file.c_str() + lead.size());
      if (pid <= 0 || pid == ::getpid() ||
          (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH)) {
        continue;  // its process is running (or may be: not ours to judge)
      }
      if (std::filesystem::remove(entry.path(), ec)) ++removed;
    }
  }
  return removed;
}

std::string read_file(const std::string& path, std::uint64_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw Error(ErrorKind::kNoInput, path, "cannot read: is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw Error(ErrorKind::kNoInput, path, std::string("cannot read: ") + std::strerror(errno));
  }
  // A regular file is read at its size in one go; the rest (a device, a pipe, a file that
  // grows meanwhile) in chunks, up to the limit.
  std::string out;
  std::uint64_t size = 0;
  if (std::filesystem::is_regular_file(path, ec)) size = std::filesystem::file_size(path, ec);
  if (!ec && size > 0 && size <= max_bytes) {
    out.resize(static_cast<std::size_t>(size));
    in.read(out.data(), static_cast<std::streamsize>(size));
    out.resize(static_cast<std::size_t>(in.gcount()));
  }
  char chunk[1 << 16];
  while (in) {
    in.read(chunk, sizeof chunk);
    out.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (out.size() > max_bytes) {
      throw Error(ErrorKind::kInvalidData, path,
                  fmt::format("too large: more than the {} bytes tsd reads from it", max_bytes));
    }
  }
  if (in.bad()) {
    throw Error(ErrorKind::kNoInput, path, std::string("cannot read: ") + std::strerror(errno));
  }
  return out;
}

}  // namespace tsd
