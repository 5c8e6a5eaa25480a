#include "app_common.hpp"

#include <fmt/format.h>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string_view>

#include "tsd/core/error.hpp"
#include "tsd/core/version.hpp"
#include "tsd/geometry/map_io.hpp"
#include "tsd/geometry/occupancy_grid.hpp"
#include "tsd/geometry/units_check.hpp"

namespace tsd::apps {

void print_error(const std::string& program, const std::string& subject,
                 const std::string& message) {
  std::cerr << format_error_line(program, subject, message) << '\n';
}

void add_version_flag(CLI::App& app, const std::string& program) {
  app.set_version_flag("--version", program + " " + version() + " (" + git_commit() + ")");
}

void add_act_epsilon_flag(CLI::App& app, double& value) {
  value = -1.0;
  app.add_option("--act-epsilon", value,
                 "chance of a random action at each step when a model acts (default: the "
                 "model's own act_epsilon; 0: greedy)")
      ->check(CLI::Range(0.0, 1.0));
}

CLI::Option* add_course_flags(CLI::App& app, int& courses, double& fraction) {
  app.add_option("--courses", courses,
                 "ours: also run episodes on N random corridors (2-5 legs, 2.5-4 m wide) along "
                 "the paper's sub-goals through each (2 m legs, 0.5 m turn room; 0: the SLE "
                 "alone, the paper)")
      ->check(CLI::Range(0, 100000));
  return app
      .add_option("--course-fraction", fraction,
                  "share of the episodes on a course, with --courses")
      ->check(CLI::Range(0.0, 1.0))
      ->default_val(fraction);
}

Vec2 parse_point(const std::string& text, const std::string& flag) {
  const auto comma = text.find(',');
  auto number = [&](const std::string& s) {
    char* end = nullptr;
    const double v = std::strtod(s.c_str(), &end);
    // Floor plans are metres within 1000 km of their origin (as the map reader demands).
    if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(v) || std::abs(v) > 1e6) {
      throw Error(ErrorKind::kUsage, flag,
                  "expected X,Y in metres (|X|, |Y| ≤ 1e6), got '" + text.substr(0, 40) + "'");
    }
    return v;
  };
  if (comma == std::string::npos) {
    throw Error(ErrorKind::kUsage, flag,
                "expected X,Y in metres, got '" + text.substr(0, 40) + "'");
  }
  return {number(text.substr(0, comma)), number(text.substr(comma + 1))};
}

std::function<void(std::size_t, std::size_t)> progress_line(const std::string& what, bool quiet) {
  if (quiet || ::isatty(STDERR_FILENO) == 0) return [](std::size_t, std::size_t) {};
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last = std::make_shared<Clock::time_point>(start - std::chrono::seconds(1));
  return [what, start, last](std::size_t done, std::size_t total) {
    const auto now = Clock::now();
    if (done < total && now - *last < std::chrono::milliseconds(250)) return;
    *last = now;
    const double s = std::chrono::duration<double>(now - start).count();
    const double rate = s > 0 ? static_cast<double>(done) / s : 0.0;
    const double left = rate > 0 ? static_cast<double>(total - done) / rate : 0.0;
    std::cerr << fmt::format("\r{} {}/{} | {:.1f}/s | {:.0f} s, {:.0f} s left   ", what, done,
                             total, rate, s, left)
              << (done == total ? "\n" : "") << std::flush;
  };
}

void add_seed_flag(CLI::App& app, std::uint64_t& seed) {
  app.add_option("--seed", seed, "seed of every random choice")
      ->default_val(seed)
      ->check(CLI::Validator(
          [](const std::string& text) {
            return text.find('-') == std::string::npos ? std::string()
                                                       : "a seed is a non-negative integer";
          },
          "SEED"));
}

void add_grid_flags(CLI::App& app, geometry::GridVectoriseConfig& grid) {
  const char* group = "Occupancy grids (map.yaml)";
  app.add_option("--min-obstacle", grid.min_obstacle_m,
                 "drop obstacles that fit in a square this wide (sensor specks), m")
      ->default_val(grid.min_obstacle_m)
      ->check(CLI::NonNegativeNumber)
      ->group(group);
  app.add_option("--min-gap", grid.min_gap_m, "close free space narrower than this, m")
      ->default_val(grid.min_gap_m)
      ->check(CLI::NonNegativeNumber)
      ->group(group);
  app.add_option("--grid-tolerance", grid.tolerance_m,
                 "straighten traced walls, moving none by more than this, m")
      ->default_val(grid.tolerance_m)
      ->check(CLI::NonNegativeNumber)
      ->group(group);
}

std::string command_line(const std::string& program, int argc, char** argv) {
  std::string out = program;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool plain = !a.empty() && std::all_of(a.begin(), a.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) != 0 ||
             std::string_view("-_./,:=+@%").find(c) != std::string_view::npos;
    });
    out += ' ';
    if (plain) {
      out += a;
    } else {
      out += '\'';
      for (const char c : a) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
      out += '\'';
    }
  }
  return out;
}

void add_html_flags(CLI::App& app, std::string& path, std::string* trials) {
  app.add_option("--html", path,
                 "write a self-contained HTML page here (opens from disk: docs/viewer.md)");
  if (trials != nullptr) {
    app.add_option("--html-trials", *trials,
                   "trials the page replays: auto (the first 3 successes and every failure or "
                   "recovered trial), all (the first 40), or a list 0,5,137 (at most 40)")
        ->default_val(*trials)
        ->needs("--html");
  }
}

void warn_about_map(const std::string& program, const std::string& path, const geometry::Map& map) {
  if (geometry::is_grid_map(path)) {
    if (const auto w = geometry::unknown_grey_warning(geometry::read_map_yaml(path))) {
      std::cerr << format_error_line(program, path, "warning: " + *w) << '\n';
    }
  }
  if (const auto w = geometry::units_warning(map)) {
    std::cerr << format_error_line(program, path, "warning: " + *w) << '\n';
  }
}

geometry::Map read_map(const std::string& program, const std::string& path,
                       const geometry::MapReadOptions& read, bool quiet) {
  geometry::Map map = geometry::read_map_file(path, read);
  if (!quiet) warn_about_map(program, path, map);
  return map;
}

void print_warning(const std::string& program, const std::optional<std::string>& warning) {
  if (warning) std::cerr << program << ": warning: " << *warning << '\n';
}

int run_main(const std::string& program, CLI::App& app, int argc, char** argv,
             const std::function<int()>& body) {
  try {
    try {
      app.name(program);  // the usage line names the program, not the path it was run by
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
      std::cout << app.help();
      return 0;
    } catch (const CLI::CallForVersion&) {
      std::cout << app.version() << '\n';
      return 0;
    } catch (const CLI::ParseError& e) {
      print_error(program, "", std::string(e.what()) + " (see --help)");
      return static_cast<int>(ErrorKind::kUsage);
    }
    return body();
  } catch (const Error& e) {
    print_error(program, e.subject(), e.what());
    return e.exit_code();
  } catch (const std::bad_alloc&) {
    print_error(program, "", "internal error: out of memory");
    return static_cast<int>(ErrorKind::kInternal);
  } catch (const std::exception& e) {
    print_error(program, "", std::string("internal error: ") + e.what());
    return static_cast<int>(ErrorKind::kInternal);
  }
}

}  // namespace tsd::apps
