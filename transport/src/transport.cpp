#include "tsd/transport/transport.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <random>

#include "tsd/core/error.hpp"
#include "tsd/core/parallel.hpp"

namespace tsd::transport {

void TransportConfig::validate() const {
  auto at_least = [](const char* name, int v, int min) {
    if (v < min) {
      throw Error(ErrorKind::kUsage, name, fmt::format("must be ≥ {}, got {}", min, v));
    }
  };
  at_least("leg_step_limit", leg_step_limit, 1);
  at_least("stall_steps", stall_steps, 1);
  at_least("max_recoveries", max_recoveries, 0);
  at_least("backoff_steps", backoff_steps, 0);
  at_least("max_turn_steps", max_turn_steps, 0);
  require_positive("progress_m", progress_m);
  pursuit.validate();
  if (!std::isfinite(pass_radius_m) || pass_radius_m < 0) {
    throw Error(ErrorKind::kUsage, "--pass-radius",
                fmt::format("must be ≥ 0 m, got {}", pass_radius_m));
  }
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  std::size_t used_i = 0;
  std::size_t used_n = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    const std::string i = text.substr(0, slash);
    const std::string n = text.substr(slash + 1);
    if (i.empty() || n.empty() || i[0] == '-' || n[0] == '-') throw std::invalid_argument("sign");
    s.index = std::stoul(i, &used_i);
    s.count = std::stoul(n, &used_n);
    if (used_i != i.size() || used_n != n.size()) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw Error(ErrorKind::kUsage, "--shard", fmt::format("must be I/N, got '{}'", text));
  }
  if (s.count == 0 || s.index >= s.count) {
    throw Error(ErrorKind::kUsage, "--shard", fmt::format("needs 0 ≤ I < N, got '{}'", text));
  }
  return s;
}

std::uint64_t trial_seed(std::uint64_t seed, std::size_t index) {
  return sim::episode_seed(seed, index);
}

namespace {

/// m, a recovery step that moves the robot less than this did not get it out.
constexpr double kStuckStep = 0.01;
/// Tells the policies that read it (the scripted pusher, a model that observes the route) the
/// heading wanted at sub-goal k, the sub-goal after it, and the route's next turn
/// (sim::route_ahead); with no headings, none of them.
void show_route_ahead(sim::PushEnv& env, const std::vector<Vec2>& subgoals,
                      const std::vector<double>& headings, std::size_t k) {
  const sim::RouteAhead ahead = sim::route_ahead(subgoals, headings, k);
  env.set_goal_heading(ahead.heading);
  env.set_goal_after(ahead.after);
  env.set_turn_ahead(ahead.turn);
}

/// For a model of goal headings, a sub-goal with a heading is reached only with the pallet's axis
/// as its MDP counts it reached (PushEnv::heading_to_reach, MdpConfig::eps_heading_rad); for
/// any other policy, or without a heading, this holds.
bool lined_up(const sim::PushEnv& env) {
  return !(sim::axis_error(env.world().pallet().theta, env.heading_to_reach()) >=
           env.config().mdp.eps_heading_rad);
}

/// Where the pallet is in the current leg, and whether it is stalled.
struct LegWatch {
  int steps = 0;
  int since_progress = 0;
  double best = 0.0;
  void start(double d) {
    steps = 0;
    since_progress = 0;
    best = d;
  }
  /// One step; returns how the leg failed, or kNone while it may go on.
  Ending step(double d, const TransportConfig& c) {
    ++steps;
    if (d < best - c.progress_m) {
      best = d;
      since_progress = 0;
    } else {
      ++since_progress;
    }
    if (steps >= c.leg_step_limit) return Ending::kStepLimit;
    // Ours: a stall only decides when to recover. The paper gives no such rule, so without
    // recovery a leg runs to its step limit.
    if (c.recovery && since_progress >= c.stall_steps) return Ending::kNoProgress;
    return Ending::kNone;
  }
};

}  // namespace

bool subgoal_passed(const std::vector<Vec2>& subgoals, std::size_t k, Vec2 from, Vec2 pallet,
                    double pass_radius_m) {
  if (pass_radius_m <= 0 || k + 1 >= subgoals.size()) return false;
  const Vec2 g = subgoals[k];
  if (distance(pallet, g) >= pass_radius_m) return false;
  const Vec2 off = pallet - g;
  // Beyond the way-point along the leg that led to it, and on the next leg's side of it (at a
  // turn sharper than 90° the second alone would cut the corner).
  return dot(g - from, off) > 0 && dot(subgoals[k + 1] - g, off) > 0;
}

TrialRecord run_trial(sim::PushEnv& env, const TransportTask& task,
                      const sim::PolicyFactory& make_policy, const TransportConfig& config,
                      std::uint64_t seed, std::size_t index, bool keep_paths) {
  TrialRecord rec;
  rec.index = index;
  rec.seed = seed;
  rec.subgoals = task.subgoals;
  rec.subgoal_headings = task.subgoal_headings;
  if (!rec.subgoal_headings.empty() && rec.subgoal_headings.size() != rec.subgoals.size()) {
    throw Error(ErrorKind::kInternal, "",
                fmt::format("transport: {} sub-goal headings for {} sub-goals",
                            rec.subgoal_headings.size(), rec.subgoals.size()));
  }
  std::size_t k = 0;       // the sub-goal in force
  Vec2 from = task.start;  // where the leg to it began
  int leg_recoveries = 0;
  // The goal the policy is shown: the sub-goal, or the moving goal when pursuing the route. A
  // route with headings is not pursued: the policy is shown each sub-goal and its heading (the
  // line through it is what the scripted pusher follows).
  const bool pursuing = config.pursuit.on() && task.subgoal_headings.empty();
  auto shown = [&](Vec2 pallet) {
    return pursuing ? pursuit_goal(rec.subgoals, k, from, pallet, config.pursuit) : rec.subgoals[k];
  };
  auto show_ahead = [&] { show_route_ahead(env, rec.subgoals, rec.subgoal_headings, k); };
  env.set_goal(rec.subgoals[k]);
  show_ahead();
  std::vector<float> obs = env.reset(seed);
  if (pursuing) obs = env.set_goal(shown(env.world().pallet().p));
  sim::Policy policy = make_policy(index, seed);
  auto keep_pose = [&] {
    if (!keep_paths) return;
    rec.robot_path.push_back(env.world().robot());
    rec.pallet_path.push_back(env.world().pallet());
    rec.leg_of_step.push_back(static_cast<int>(k));
  };
  // After every control step: where the robot's travel went, and the pose when kept.
  Vec2 last_pallet = env.world().pallet().p;
  double last_robot_travel = env.robot_travel_m();
  double last_robot_heading = env.world().robot().theta;
  bool pallet_moved = false;
  auto after_step = [&] {
    const Vec2 now = env.world().pallet().p;
    const double moved = env.robot_travel_m() - last_robot_travel;
    const bool still = distance(now, last_pallet) < kStillStep;
    const double heading = env.world().robot().theta;
    const bool turned = std::abs(wrap_angle(heading - last_robot_heading)) >= kStillTurn;
    rec.motionless_end_steps =
        still && moved < kStillStep && !turned ? rec.motionless_end_steps + 1 : 0;
    last_robot_heading = heading;
    pallet_moved = pallet_moved || !still;
    if (!pallet_moved) {
      rec.robot_approach_m += moved;
    } else if (still) {
      rec.robot_still_m += moved;
    }
    last_pallet = now;
    last_robot_travel = env.robot_travel_m();
    keep_pose();
  };
  keep_pose();
  LegWatch leg;
  leg.start(distance(env.world().pallet().p, rec.subgoals[k]));
  for (;;) {
    StepOutcome out = env.step(policy(env, obs));
    after_step();
    const Vec2 pallet = env.world().pallet().p;
    const double d = distance(pallet, rec.subgoals[k]);
    if ((d < env.config().mdp.eps_success_m && lined_up(env)) ||
        subgoal_passed(rec.subgoals, k, from, pallet, config.pass_radius_m) ||
        (pursuing && on_next_leg(rec.subgoals, k, from, pallet))) {
      // Algorithm 5, lines 7–10: the next sub-goal, or done.
      ++rec.legs_done;
      if (++k == rec.subgoals.size()) {
        rec.success = true;
        rec.ending = Ending::kSuccess;
        break;
      }
      from = rec.subgoals[k - 1];
      show_ahead();
      obs = env.set_goal(shown(pallet));
      leg.start(distance(pallet, rec.subgoals[k]));
      leg_recoveries = 0;
      continue;
    }
    obs = pursuing ? env.set_goal(shown(pallet)) : std::move(out.observation);
    const Ending failure = leg.step(d, config);
    if (failure == Ending::kNone) continue;
    // Per leg, and in all: a re-planned route whose first sub-goal is reached at once starts a
    // leg afresh each time, and would otherwise recover for ever.
    const auto trial_recoveries =
        static_cast<std::size_t>(config.max_recoveries) * task.subgoals.size();
    if (!config.recovery || leg_recoveries >= config.max_recoveries ||
        static_cast<std::size_t>(rec.recoveries) >= trial_recoveries) {
      rec.ending = failure;
      break;
    }
    // Recovery: reverse out of whatever holds the robot, turn a random amount, re-plan from
    // the pallet.
    ++rec.recoveries;
    rec.recovery_steps.push_back(env.steps());
    ++leg_recoveries;
    std::mt19937_64 rng(
        sim::episode_seed(seed ^ 0x5EC0'7E5ULL, static_cast<std::uint64_t>(rec.recoveries)));
    const int turn =
        config.max_turn_steps > 0
            ? static_cast<int>(rng() % static_cast<std::uint64_t>(2 * config.max_turn_steps + 1)) -
                  config.max_turn_steps
            : 0;
    // A robot whose back is at a wall cannot reverse out: it drives forward out instead.
    std::size_t out_of = sim::kB;
    for (int i = 0; i < config.backoff_steps + std::abs(turn); ++i) {
      const bool backing = i < config.backoff_steps;
      const Vec2 before = env.world().robot().p;
      obs = env.step(backing ? out_of : (turn > 0 ? sim::kLT : sim::kRT)).observation;
      after_step();
      if (backing && out_of == sim::kB && distance(before, env.world().robot().p) < kStuckStep) {
        out_of = sim::kF;
      }
    }
    if (task.replan) {
      if (auto fresh = task.replan(env.world().pallet().p); fresh && !fresh->points.empty()) {
        rec.subgoals.resize(k);
        rec.subgoals.insert(rec.subgoals.end(), fresh->points.begin(), fresh->points.end());
        // Headings go on only where both routes have them, one per sub-goal.
        const bool headed =
            !rec.subgoal_headings.empty() && fresh->headings_rad.size() == fresh->points.size();
        rec.subgoal_headings.resize(headed ? k : 0);
        if (headed) {
          rec.subgoal_headings.insert(rec.subgoal_headings.end(), fresh->headings_rad.begin(),
                                      fresh->headings_rad.end());
        }
        from = env.world().pallet().p;  // the new route starts at the pallet
      }
    }
    show_ahead();
    obs = env.set_goal(shown(env.world().pallet().p));
    // A fresh policy (the scripted pusher keeps state), seeded apart from the first.
    policy =
        make_policy(index, sim::episode_seed(seed, static_cast<std::uint64_t>(rec.recoveries)));
    leg.start(distance(env.world().pallet().p, rec.subgoals[k]));
  }
  rec.steps = env.steps();
  rec.object_distance_m = env.object_travel_m();
  rec.robot_distance_m = env.robot_travel_m();
  rec.time_s = env.steps() * env.config().sim.control_period_s;
  return rec;
}

void summarise(TransportSummary& s) {
  std::vector<TrialRecord> records = std::move(s.records);
  TransportSummary fresh;
  fresh.seed = s.seed;
  fresh.wall_s = s.wall_s;
  s = std::move(fresh);
  for (const TrialRecord& r : records) {
    s.add(r.success, r.ending, r.steps, r.object_distance_m, r.robot_distance_m, r.time_s);
    s.recoveries += static_cast<std::size_t>(r.recoveries);
    if (!r.success && r.motionless_end_steps >= kMotionlessSteps) ++s.motionless_failures;
    if (r.success) {
      s.mean_robot_approach_m += r.robot_approach_m;
      s.mean_robot_still_m += r.robot_still_m;
    }
  }
  s.finish();
  if (s.successes > 0) {
    const auto n = static_cast<double>(s.successes);
    s.mean_robot_approach_m /= n;
    s.mean_robot_still_m /= n;
  }
  s.records = std::move(records);
}

std::unique_ptr<sim::PushEnv> trial_env(const TransportTask& task) {
  sim::EnvConfig env_config = task.env;
  env_config.mdp.max_steps = INT_MAX;  // legs have their own limits
  return sim::PushEnv::on_map(task.workspace, task.start, task.subgoals.front(), env_config);
}

std::vector<TrialRecord> rerun_trials(const TransportTask& task, const sim::PolicyFactory& policy,
                                      const TransportConfig& config, std::uint64_t seed,
                                      const std::vector<std::size_t>& indices) {
  config.validate();
  if (task.subgoals.empty()) throw Error(ErrorKind::kUsage, "", "a transport needs a sub-goal");
  std::vector<TrialRecord> out;
  if (indices.empty()) return out;
  const std::unique_ptr<sim::PushEnv> env = trial_env(task);
  for (const std::size_t t : indices) {
    out.push_back(run_trial(*env, task, policy, config, trial_seed(seed, t), t, true));
  }
  return out;
}

TransportSummary run_trials(const TransportTask& task, const sim::PolicyFactory& policy,
                            const TransportConfig& config, std::size_t trials, std::uint64_t seed,
                            int threads, Shard shard,
                            const std::function<bool(std::size_t)>& keep_paths,
                            const TrialProgress& on_trial) {
  config.validate();
  if (task.subgoals.empty()) throw Error(ErrorKind::kUsage, "", "a transport needs a sub-goal");
  if (threads < 1) {
    throw Error(ErrorKind::kUsage, "--threads", fmt::format("must be ≥ 1, got {}", threads));
  }
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::size_t> mine;
  for (std::size_t t = shard.index; t < trials; t += shard.count) mine.push_back(t);
  TransportSummary s;
  s.seed = seed;
  s.records.resize(mine.size());

  // Each trial is seeded by its index alone and writes its own slot: the thread count cannot
  // change a result. The re-planner runs under a lock (it is rare and may not be reentrant).
  std::mutex replan_lock;
  TransportTask shared = task;
  if (task.replan) {
    shared.replan = [&replan_lock, &task](Vec2 p) {
      const std::lock_guard<std::mutex> hold(replan_lock);
      return task.replan(p);
    };
  }
  std::vector<std::unique_ptr<sim::PushEnv>> envs(static_cast<std::size_t>(threads));
  std::mutex progress_lock;
  std::size_t done = 0;
  parallel_for(mine.size(), threads, [&](int worker, std::size_t j) {
    auto& env = envs[static_cast<std::size_t>(worker)];
    if (!env) env = trial_env(task);
    const std::size_t t = mine[j];
    s.records[j] = run_trial(*env, shared, policy, config, trial_seed(seed, t), t,
                             keep_paths && keep_paths(t));
    if (on_trial) {
      const std::lock_guard<std::mutex> hold(progress_lock);
      on_trial(++done, mine.size());
    }
  });
  summarise(s);
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

}  // namespace tsd::transport
