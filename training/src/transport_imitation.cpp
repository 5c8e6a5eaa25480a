#include "tsd/training/transport_imitation.hpp"

#include <fmt/format.h>

#include <memory>
#include <mutex>
#include <random>

#include "tsd/core/error.hpp"
#include "tsd/core/parallel.hpp"
#include "tsd/learning/imitation.hpp"
#include "tsd/sim/rollout.hpp"
#include "tsd/transport/run_route.hpp"
#include "tsd/transport/transport.hpp"

namespace tsd::training {

namespace {

/// The runs' tasks: a route planned for the pallet's rectangle through each course, from its
/// first sub-goal to its goal (a course with no sub-goal between, or no such route, left out).
std::vector<transport::TransportTask> course_tasks(const std::vector<sim::Course>& courses,
                                                   const sim::EnvConfig& env, double lmax_m,
                                                   std::mutex& replan_lock) {
  planning::PlannerConfig plan;
  plan.method = planning::Method::kFootprint;
  plan.lmax_m = lmax_m;
  plan.object_length_m = env.sim.pallet_length_m;
  plan.object_width_m = env.sim.pallet_width_m;
  std::vector<transport::TransportTask> out;
  for (const sim::Course& c : courses) {
    if (c.route.size() < 3) continue;
    geometry::Map map;
    map.parts.push_back({c.walls.front(), {c.walls.begin() + 1, c.walls.end()}});
    map.start = c.route[1];
    map.goal = c.route.back();
    const transport::RunRoute run = transport::plan_run_route(map, plan, {}, false);
    if (!run.plan.ok()) continue;
    transport::TransportTask task = transport::task_along(map, run, env.sim, false);
    // As tsdtransport runs a model: its world and observation, the rest the defaults (one goal
    // at a time, the route's headings, none drawn).
    task.env = sim::EnvConfig{};
    task.env.sim = env.sim;
    task.env.mdp = env.mdp;
    // Footprint plans run one at a time (OMPL's seed is the process's), as tsdtransport's
    // re-planner runs under a lock.
    task.replan = [&replan_lock, plan = task.replan](Vec2 p) {
      const std::lock_guard<std::mutex> hold(replan_lock);
      return plan(p);
    };
    // Left out too where the robot and the pallet cannot be placed (a first sub-goal right by
    // the start, or no room for the robot behind the pallet).
    try {
      transport::trial_env(task)->reset(1);
    } catch (const Error& e) {
      if (e.kind() != ErrorKind::kUsage) throw;
      continue;
    }
    out.push_back(std::move(task));
  }
  if (out.empty()) {
    throw Error(ErrorKind::kUsage, "--in-transport", "no course has a route for the pallet");
  }
  return out;
}

/// Courses tried for a run before giving up (one where a start cannot be placed is passed over).
constexpr int kRunDraws = 100;

/// One run of `policy` from `seed`, on a course drawn by it (the next drawn where the robot and
/// the pallet cannot be placed at that run's start): whether it took the pallet to the goal.
bool run(const std::vector<transport::TransportTask>& tasks, std::uint64_t seed,
         const sim::PolicyFactory& policy) {
  std::mt19937_64 rng(sim::episode_seed(seed, 0xC0'75E));
  for (int draw = 0; draw < kRunDraws; ++draw) {
    const transport::TransportTask& task = tasks[static_cast<std::size_t>(rng() % tasks.size())];
    const std::uint64_t trial_seed = rng();
    const std::unique_ptr<sim::PushEnv> env = transport::trial_env(task);
    try {
      env->reset(trial_seed);  // (run_trial resets it again, to the same start)
    } catch (const Error& e) {
      if (e.kind() != ErrorKind::kUsage) throw;
      continue;  // no room for this start
    }
    return transport::run_trial(*env, task, policy, transport::TransportConfig{}, trial_seed, 0,
                                false)
        .success;
  }
  throw Error(
      ErrorKind::kUsage, "--in-transport",
      fmt::format("no room to place the robot and the pallet on {} courses drawn", kRunDraws));
}

}  // namespace

learning::TrainResult imitate_in_transport(
    const std::vector<sim::Course>& courses, const sim::EnvConfig& env, double lmax_m,
    const learning::TrainConfig& config, std::uint64_t seed, int threads,
    const std::function<void(const learning::TrainProgress&)>& on_progress) {
  std::mutex replan_lock;
  const std::vector<transport::TransportTask> tasks =
      course_tasks(courses, env, lmax_m, replan_lock);
  const std::size_t obs_size = sim::frame_size(env.mdp) * static_cast<std::size_t>(env.mdp.frames);
  const sim::PolicyFactory expert = sim::scripted_policy(true);
  // An episode: a run with every state the policy acts in labelled by the expert (a fresh
  // expert after each recovery, as transport makes a fresh policy; the recovery's own steps are
  // transport's, unlabelled), the expert driving with chance β, else the network.
  auto labelled = [&](int, std::uint64_t s, const learning::Mlp& net, double beta) {
    auto ep = std::make_shared<learning::LabelledEpisode>();
    auto mix = std::make_shared<std::mt19937_64>(s ^ 0xDA66E2DA66E2ULL);
    const double noise = config.dagger_noise;
    const sim::PolicyFactory recorded = [&, ep, mix, beta, noise](std::size_t index,
                                                                  std::uint64_t policy_seed) {
      sim::Policy by_expert = expert(index, policy_seed);
      return sim::Policy([by_expert, ep, mix, beta, noise, &net](const sim::PushEnv& e,
                                                                 const std::vector<float>& obs) {
        const std::size_t label = by_expert(e, obs);
        ep->obs.insert(ep->obs.end(), obs.begin(), obs.end());
        ep->labels.push_back(static_cast<int>(label));
        return learning::imitation_action(label, net, obs, beta, noise, sim::kActionCount, *mix);
      });
    };
    ep->success = run(tasks, s, recorded);
    return std::move(*ep);
  };
  auto measure = [&](const learning::Mlp& net, int n, std::uint64_t seed_base) {
    const sim::PolicyFactory greedy = sim::with_random_actions(
        [&net](std::size_t, std::uint64_t) -> sim::Policy {
          return [&net](const sim::PushEnv&, const std::vector<float>& obs) {
            return static_cast<std::size_t>(net.greedy_action(obs));
          };
        },
        config.eval_epsilon);
    std::vector<char> ok(static_cast<std::size_t>(n), 0);
    parallel_for(ok.size(), threads,
                 [&](int, std::size_t i) { ok[i] = run(tasks, seed_base + i, greedy) ? 1 : 0; });
    int successes = 0;
    for (const char k : ok) successes += k;
    return n > 0 ? successes / static_cast<double>(n) : 0.0;
  };
  return learning::imitate_episodes(labelled, measure, obs_size, sim::kActionCount, config, seed,
                                    threads, on_progress);
}

}  // namespace tsd::training
