#include "tsd/viewer/run_scenes.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

#include "tsd/core/error.hpp"
#include "tsd/core/rate.hpp"

namespace tsd::viewer {
namespace {

void set_bodies(Scene& s, const sim::SimConfig& sim) {
  s.pallet_length_m = sim.pallet_length_m;
  s.pallet_width_m = sim.pallet_width_m;
  s.robot_length_m = sim.robot_length_m;
  s.robot_width_m = sim.robot_width_m;
  s.control_period_s = sim.control_period_s;
}

/// Decimates every track of `s` together so the page keeps at most kMaxPagePoses.
void fit(Scene& s) {
  const std::size_t poses =
      std::accumulate(s.tracks.begin(), s.tracks.end(), std::size_t{0},
                      [](std::size_t n, const Track& t) { return n + t.step.size(); });
  s.every = decimation(poses);
  for (Track& t : s.tracks) t = decimated(std::move(t), s.every);
}

/// A re-run is the run's own trial again, or something is not deterministic: never draw it.
void same_ending(std::size_t index, int steps_then, int steps_now, Ending then, Ending now) {
  if (steps_then != steps_now || then != now) {
    throw Error(ErrorKind::kInternal, "",
                fmt::format("trial {} run again for the page ended otherwise ({} after {} steps) "
                            "than in the run ({} after {} steps)",
                            index, ending_name(now), steps_now, ending_name(then), steps_then));
  }
}

std::vector<int> counting(std::size_t n) {
  std::vector<int> v(n);
  std::iota(v.begin(), v.end(), 0);
  return v;
}

}  // namespace

std::vector<std::string> tally_lines(const sim::RunTally& t) {
  std::vector<std::string> lines{format_successes(t.successes, t.trials) + " successes"};
  if (t.successes > 0) {
    lines.push_back(
        fmt::format("over the successes: the pallet moved {:.2f} m, the robot {:.2f} "
                    "m, in {:.1f} s simulated",
                    t.mean_object_distance_m, t.mean_robot_distance_m, t.mean_time_s));
  }
  std::string failures;
  for (const auto& [ending, n] : t.failures) {
    failures +=
        fmt::format("{}{} {}", failures.empty() ? "failures: " : ", ", n, ending_name(ending));
  }
  if (!failures.empty()) lines.push_back(failures);
  lines.push_back(fmt::format("seed {}", t.seed));
  return lines;
}

Scene transport_scene(const transport::TransportTask& task, const sim::PolicyFactory& policy,
                      const transport::TransportConfig& config,
                      const transport::TransportSummary& summary, const TrialPick& pick,
                      Caption caption) {
  Scene s = captioned(Scene::Kind::kTransport, std::move(caption));
  s.map = {task.workspace};
  s.start = task.start;
  s.subgoals = task.subgoals;
  s.goal = task.subgoals.back();
  set_bodies(s, task.env.sim);
  std::vector<Outcome> outcomes;
  for (const transport::TrialRecord& r : summary.records) {
    outcomes.push_back({r.index, r.success, r.recoveries});
  }
  const std::vector<std::size_t> picked = pick_trials(pick, outcomes);
  for (const transport::TrialRecord& r :
       transport::rerun_trials(task, policy, config, summary.seed, picked)) {
    const auto was =
        std::find_if(summary.records.begin(), summary.records.end(),
                     [&r](const transport::TrialRecord& o) { return o.index == r.index; });
    same_ending(r.index, was->steps, r.steps, was->ending, r.ending);
    Track t;
    t.index = r.index;
    t.seed = r.seed;
    t.success = r.success;
    t.ending = r.ending;
    t.steps = r.steps;
    t.legs_done = r.legs_done;
    t.recovery_steps = r.recovery_steps;
    t.subgoals = r.subgoals;
    t.step = counting(r.pallet_path.size());
    t.pallet = r.pallet_path;
    t.robot = r.robot_path;
    t.leg = r.leg_of_step;
    s.tracks.push_back(std::move(t));
  }
  fit(s);
  return s;
}

Scene sim_scene(sim::PushEnv& env, const sim::PolicyFactory& policy,
                const sim::RolloutSummary& summary, const TrialPick& pick, Caption caption) {
  Scene s = captioned(Scene::Kind::kSim, std::move(caption));
  const std::vector<Ring>& walls = env.walls();
  if (!walls.empty()) {
    s.map = {geometry::PolygonData{walls.front(), {walls.begin() + 1, walls.end()}}};
  }
  s.goal = env.goal();
  set_bodies(s, env.config().sim);
  std::vector<Outcome> outcomes;
  for (std::size_t i = 0; i < summary.episodes.size(); ++i) {
    outcomes.push_back({i, summary.episodes[i].success, 0});
  }
  for (const std::size_t i : pick_trials(pick, outcomes)) {
    const sim::EpisodeRecord& was = summary.episodes[i];
    const sim::EpisodeRecord e = sim::run_episode(env, policy, i, was.seed, true);
    same_ending(i, was.steps, e.steps, was.ending, e.ending);
    Track t;
    t.index = i;
    t.seed = e.seed;
    t.success = e.success;
    t.ending = e.ending;
    t.steps = e.steps;
    t.legs_done = e.success ? 1 : 0;
    t.subgoals = {env.goal()};
    t.step = counting(e.pallet_path.size());
    t.pallet = e.pallet_path;
    t.robot = e.robot_path;
    t.leg.assign(e.pallet_path.size(), 0);
    s.tracks.push_back(std::move(t));
  }
  if (!s.tracks.empty()) s.start = s.tracks.front().pallet.front().p;
  fit(s);
  return s;
}

}  // namespace tsd::viewer
