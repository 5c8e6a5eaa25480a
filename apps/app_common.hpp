#pragma once
// What every tsd program shares: error lines and exit codes (CONTRACTS.md), flag parsing.

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

#include "tsd/core/error.hpp"
#include "tsd/core/vec2.hpp"

namespace tsd::apps {

/// Runs `body` (which parses `app` itself and returns the exit code) and maps every failure to
/// one stderr line and its exit code: CLI11 usage errors 64, tsd::Error its own code, anything
/// else 70. --help and --version exit 0.
int run_main(const std::string& program, CLI::App& app, int argc, char** argv,
             const std::function<int()>& body);

/// Adds --version to `app` (prints "program version (commit)").
void add_version_flag(CLI::App& app, const std::string& program);

/// Parses "X,Y" (metres) for `flag`; throws Error(kUsage) naming the flag otherwise.
Vec2 parse_point(const std::string& text, const std::string& flag);

/// Runs `body`; an Error(kInvalidData) it throws without a subject (a problem with the map's own
/// data, found deep in the library) is rethrown naming `path`, so its line says which file.
template <typename Body>
auto naming_file(const std::string& path, Body&& body) {
  try {
    return body();
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::kInvalidData && e.subject().empty()) {
      throw Error(e.kind(), path, e.what());
    }
    throw;
  }
}

/// Prints one error line to stderr.
void print_error(const std::string& program, const std::string& subject,
                 const std::string& message);

}  // namespace tsd::apps
