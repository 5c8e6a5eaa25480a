#pragma once
// What every tsd program shares: error lines and exit codes (CONTRACTS.md), flag parsing.

#include <CLI/CLI.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "tsd/core/error.hpp"
#include "tsd/core/vec2.hpp"
#include "tsd/geometry/grid_vectorise.hpp"
#include "tsd/geometry/map.hpp"
#include "tsd/geometry/map_io.hpp"

namespace tsd::apps {

/// Runs `body` (which parses `app` itself and returns the exit code) and maps every failure to
/// one stderr line and its exit code: CLI11 usage errors 64, tsd::Error its own code, anything
/// else 70. --help and --version exit 0.
int run_main(const std::string& program, CLI::App& app, int argc, char** argv,
             const std::function<int()>& body);

/// The command as typed: `program` then argv[1..], each argument quoted for a POSIX shell when
/// it needs it (what pages and logs record as "the run's command").
std::string command_line(const std::string& program, int argc, char** argv);

/// Adds --html FILE (storing into `path`) and, when `trials` is given, --html-trials
/// auto|all|LIST (viewer::parse_trial_pick) storing into it.
void add_html_flags(CLI::App& app, std::string& path, std::string* trials);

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

/// Adds --seed N (every random choice; 0 ≤ N < 2^64, a negative N is refused rather than
/// wrapped), stored in `seed`.
void add_seed_flag(CLI::App& app, std::uint64_t& seed);

/// Adds --act-epsilon (how a model acts) to `app`, stored in `value`; −1 (not given) means
/// the model's own (model.json act_epsilon).
void add_act_epsilon_flag(CLI::App& app, double& value);
/// The --act-epsilon value as the model loaders take it: none when the flag was not given.
inline std::optional<double> act_epsilon_override(double value) {
  return value < 0 ? std::nullopt : std::optional<double>(value);
}

/// Adds --courses N and --course-fraction F (training courses, ours: random corridors along
/// their routes; drawn from the program's --seed); returns --course-fraction's option.
CLI::Option* add_course_flags(CLI::App& app, int& courses, double& fraction);

/// Adds --min-obstacle, --min-gap and --grid-tolerance (how a map.yaml's grid is traced).
void add_grid_flags(CLI::App& app, geometry::GridVectoriseConfig& grid);

/// Prints "program: path: warning: …" to stderr when `path` is a map.yaml that reads
/// map_saver's unknown grey as free (geometry::unknown_grey_warning), and when `map`'s scale
/// suggests its coordinates are not metres (geometry::units_warning).
void warn_about_map(const std::string& program, const std::string& path, const geometry::Map& map);

/// Reads `path` with `read` (its start and goal those of the flags) and, unless `quiet`,
/// prints the map's warnings (warn_about_map).
geometry::Map read_map(const std::string& program, const std::string& path,
                       const geometry::MapReadOptions& read, bool quiet);

/// Prints "program: warning: …" to stderr when there is a warning.
void print_warning(const std::string& program, const std::optional<std::string>& warning);

/// A progress line for `what` ("trials", "episodes") on stderr — done/total, rate and time
/// left, redrawn at most four times a second — when stderr is a terminal and not `quiet`;
/// otherwise a function that prints nothing. Call it with (done, total) after each item.
std::function<void(std::size_t, std::size_t)> progress_line(const std::string& what, bool quiet);

/// Prints one error line to stderr.
void print_error(const std::string& program, const std::string& subject,
                 const std::string& message);

}  // namespace tsd::apps
