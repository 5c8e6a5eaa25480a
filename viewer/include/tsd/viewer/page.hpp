#pragma once
// One self-contained HTML page that shows a map, its route and recorded runs: the map and
// numbered sub-goals (pan, zoom, hover), and for runs a replay of chosen trials with the
// pallet's and robot's footprints. No network: the script (viewer/web/replay.js) and the data
// are inline, so the page opens from file://.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tsd/core/ending.hpp"
#include "tsd/core/pose.hpp"
#include "tsd/geometry/map.hpp"

namespace tsd::viewer {

/// One recorded trial (transport) or episode (sim), its poses decimated.
struct Track {
  std::size_t index = 0;  ///< in its run
  std::uint64_t seed = 0;
  bool success = false;
  Ending ending = Ending::kNone;
  int steps = 0;                    ///< control steps in all
  int legs_done = 0;                ///< sub-goals reached
  std::vector<int> recovery_steps;  ///< control steps at which a recovery began
  std::vector<Vec2> subgoals;       ///< the sub-goals it ended with, m
  std::vector<int> step;            ///< each kept pose's control step: 0 first, `steps` last
  std::vector<Pose> pallet;         ///< kept poses, m and rad
  std::vector<Pose> robot;
  std::vector<int> leg;  ///< the sub-goal in force at each kept pose (index into subgoals)
};

/// What a page shows.
struct Scene {
  enum class Kind { kPlan, kTransport, kSim };
  Kind kind = Kind::kPlan;
  std::string title;
  std::string command;               ///< the command that made it
  std::vector<std::string> summary;  ///< lines
  std::vector<geometry::PolygonData> map;
  Vec2 start;                  ///< m, the pallet's start
  std::vector<Vec2> subgoals;  ///< the planned route after the start (plan pages), m
  /// The pallet's heading at each sub-goal, rad, when the route plans it (--method footprint);
  /// the page draws the rectangle there. Empty otherwise.
  std::vector<double> subgoal_headings;
  std::optional<Vec2> goal;  ///< m
  double pallet_length_m = 1.2;
  double pallet_width_m = 0.8;
  double robot_length_m = 0.281;
  double robot_width_m = 0.306;
  double control_period_s = 0.2;  ///< s
  int every = 1;                  ///< tracks keep one pose every this many control steps
  std::vector<Track> tracks;
};

/// Most poses a page keeps over all its tracks, about 2.5 MB of page (decimation(); each track
/// also keeps its last pose).
inline constexpr std::size_t kMaxPagePoses = 50'000;

/// The decimation that keeps `poses` (over every track) within kMaxPagePoses: ≥ 1.
int decimation(std::size_t poses);

/// `t` with one pose kept every `every` control steps, and always the last.
Track decimated(Track t, int every);

/// The page. Deterministic: the same scene gives the same bytes.
std::string page_html(const Scene& scene);

}  // namespace tsd::viewer
