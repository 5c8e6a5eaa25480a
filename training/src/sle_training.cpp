#include "tsd/training/sle_training.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "tsd/core/atomic_file.hpp"
#include "tsd/core/version.hpp"
#include "tsd/learning/presets.hpp"
#include "tsd/modelio/model_dir.hpp"
#include "tsd/sim/scripted_pusher.hpp"

namespace tsd::training {

namespace {

/// The greedy policy of a network: argmax_a Q(s, a), ties to the lowest action.
sim::PolicyFactory greedy_policy(const std::shared_ptr<const learning::Mlp>& net) {
  return [net](std::size_t, std::uint64_t) -> sim::Policy {
    return [net](const sim::PushEnv&, const std::vector<float>& obs) {
      const Eigen::MatrixXf q = net->predict(
          Eigen::Map<const Eigen::VectorXf>(obs.data(), static_cast<Eigen::Index>(obs.size())));
      Eigen::Index a = 0;
      q.col(0).maxCoeff(&a);
      return static_cast<std::size_t>(a);
    };
  };
}

}  // namespace

std::uint64_t evaluation_seed(std::uint64_t seed) {
  return sim::episode_seed(seed ^ 0xE7A1E7A1ULL, 0xFFFF);
}

namespace {

/// Trains in `env`, keeps the best unit, evaluates it on fresh seeds and writes the model.
SleTrainingOutcome train_in(sim::PushEnv& env, const SleTrainingRequest& request, double sle_m,
                            const std::string& extra_json,
                            const std::function<void(const learning::TrainProgress&)>& on_episode) {
  learning::TrainConfig config = learning::preset_named(request.preset);
  if (request.max_units > 0) config.max_units = request.max_units;
  sim::ScriptedPusher pusher(env.config().sim);
  learning::Demonstrator expert{
      [&pusher] { pusher.reset(); },
      [&pusher, &env] { return pusher.act(env.world().robot(), env.world().pallet(), env.goal()); },
      [&pusher](bool stalled) {
        if (stalled) pusher.back_off();
      }};
  const auto t0 = std::chrono::steady_clock::now();
  learning::Trainer trainer(env, config, request.seed, expert);
  SleTrainingOutcome out;
  out.result = trainer.run(on_episode);
  out.train_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  learning::Mlp best(config.dqn.network, request.seed);
  best.params() = out.result.best_params;
  out.evaluation = sim::run_episodes(
      env, greedy_policy(std::make_shared<const learning::Mlp>(best)),
      static_cast<std::size_t>(request.final_eval_episodes), evaluation_seed(request.seed), false);

  std::string csv =
      "unit,episodes,env_steps,updates,success_rate,confirm_rate,pooled_rate,epsilon,mean_loss\n";
  for (const auto& u : out.result.units) {
    csv += fmt::format("{},{},{},{},{:.4f},{},{:.4f},{:.4f},{:.6f}\n", u.unit, u.episodes,
                       u.env_steps, u.updates, u.success_rate,
                       u.confirm_rate < 0 ? std::string() : fmt::format("{:.4f}", u.confirm_rate),
                       u.pooled_rate, u.epsilon, u.mean_loss);
  }
  const long episodes = out.result.units.empty() ? 0 : out.result.units.back().episodes;
  modelio::ModelInfo info;
  info.shape = config.dqn.network;
  info.sle_m = sle_m;
  info.command = request.command;
  info.seed = request.seed;
  info.commit = git_commit();
  info.extra_json = fmt::format(
      R"({{"preset":"{}",{}"training":{{"episodes":{},"units":{},"wall_s":{:.1f},"reached_threshold":{},"best_unit":{},"best_success":{:.4f},"demo_transitions":{},"takeovers":{}}},"evaluation":{}}})",
      request.preset, extra_json, episodes, out.result.units.size(), out.train_s,
      out.result.reached_threshold ? "true" : "false", out.result.best_unit,
      out.result.best_success, out.result.demo_transitions, out.result.takeovers,
      sim::summary_json(out.evaluation));
  modelio::save_model(request.out_dir, best, info);
  write_file_atomic((std::filesystem::path(request.out_dir) / "training.csv").string(), csv);
  return out;
}

}  // namespace

SleTrainingOutcome train_in_sle(
    const SleTrainingRequest& request,
    const std::function<void(const learning::TrainProgress&)>& on_episode) {
  auto env = sim::PushEnv::sle(request.sle_m, sim::EnvConfig{});
  return train_in(*env, request, request.sle_m, "", on_episode);
}

SleTrainingOutcome train_end_to_end(
    const SleTrainingRequest& request, const EndToEndTask& task,
    const std::function<void(const learning::TrainProgress&)>& on_episode) {
  sim::EnvConfig config;
  config.mdp.max_steps = kEndToEndSteps;
  auto env = sim::PushEnv::on_map(task.workspace, task.start, task.goal, config);
  nlohmann::json e2e;
  e2e["map"] = task.map_name;
  e2e["start"] = {task.start.x, task.start.y};
  e2e["goal"] = {task.goal.x, task.goal.y};
  e2e["episode_steps"] = kEndToEndSteps;
  return train_in(*env, request, 0.0, "\"end_to_end\":" + e2e.dump() + ",", on_episode);
}

sim::PolicyFactory model_policy(const std::string& model_dir) {
  return greedy_policy(std::make_shared<const learning::Mlp>(modelio::load_model(model_dir).net));
}

double model_sle(const std::string& model_dir) {
  return modelio::load_model(model_dir).info.sle_m;
}

}  // namespace tsd::training
