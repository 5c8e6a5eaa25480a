#include "tsd/training/sle_training.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>
#include <filesystem>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "tsd/core/atomic_file.hpp"
#include "tsd/core/error.hpp"
#include "tsd/core/json_int.hpp"
#include "tsd/core/version.hpp"
#include "tsd/geometry/map_io.hpp"
#include "tsd/learning/config_fields.hpp"
#include "tsd/learning/imitation.hpp"
#include "tsd/learning/presets.hpp"
#include "tsd/modelio/model_dir.hpp"
#include "tsd/sim/scripted_pusher.hpp"
#include "tsd/sim/world_file.hpp"
#include "tsd/training/transport_imitation.hpp"

namespace tsd::training {

namespace {

/// The greedy policy of a network: argmax_a Q(s, a), ties to the lowest action.
sim::PolicyFactory greedy_policy(const std::shared_ptr<const learning::Mlp>& net) {
  return [net](std::size_t, std::uint64_t) -> sim::Policy {
    return [net](const sim::PushEnv&, const std::vector<float>& obs) {
      return static_cast<std::size_t>(net->greedy_action(obs));
    };
  };
}

}  // namespace

learning::TrainingEnvMaker with_scripted_pusher(PushEnvMaker make_env) {
  return [make_env = std::move(make_env)] {
    std::unique_ptr<sim::PushEnv> env = make_env();
    const sim::PushEnv* e = env.get();  // owned beside the demonstrator that reads it
    auto pusher = std::make_shared<sim::ScriptedPusher>(e->config().sim);
    // Told the goal's heading where the episode has one (NaN, none, for the paper's MDP); for a
    // model that observes the route and the walls, the pusher is told them too, as in transport
    // (sim::scripted_policy), the walls of each episode's course.
    const bool route = e->config().mdp.observe_route;
    auto walls = std::make_shared<std::vector<Ring>>();
    auto act = [pusher, e, route, walls] {
      if (!route) {
        return pusher->act(e->world().robot(), e->world().pallet(), e->goal(), e->goal_heading());
      }
      if (*walls != e->walls()) {
        *walls = e->walls();
        pusher->set_walls(*walls);
      }
      return pusher->act(e->world().robot(), e->world().pallet(), e->goal(), e->goal_heading(),
                         e->goal_after(), e->turn_ahead());
    };
    learning::Demonstrator expert{[pusher] { pusher->reset(); }, act,
                                  [pusher](bool stalled) {
                                    if (stalled) pusher->back_off();
                                  }};
    return learning::TrainingEnv{std::move(env), std::move(expert)};
  };
}

std::uint64_t evaluation_seed(std::uint64_t seed) {
  return sim::episode_seed(seed ^ 0xE7A1E7A1ULL, 0xFFFF);
}

namespace {

/// The courses of a request, as model.json and the checkpoint record them.
nlohmann::json courses_json(const SleTrainingRequest& r) {
  const CourseSpec& c = r.courses;
  nlohmann::json j = {
      {"count", c.count},       {"fraction", r.course_fraction}, {"min_legs", c.min_legs},
      {"max_legs", c.max_legs}, {"min_width_m", c.min_width_m},  {"max_width_m", c.max_width_m},
      {"lmax_m", c.lmax_m},     {"turn_room_m", c.turn_room_m}};
  // Only when set, so the models made before it keep their records.
  if (c.footprint) j["method"] = "footprint";
  if (r.in_transport) j["in_transport"] = true;
  if (c.max_turn_deg != CourseSpec{}.max_turn_deg) j["max_turn_deg"] = c.max_turn_deg;
  if (c.right_angles) j["right_angles"] = true;
  if (c.rooms_fraction > 0) j["rooms_fraction"] = c.rooms_fraction;
  if (r.course_chain > 0) j["chain"] = r.course_chain;
  return j;
}

void courses_from_json(const nlohmann::json& j, SleTrainingRequest& r, const std::string& source) {
  r.courses.count =
      static_cast<int>(json_int<long>(j.at("count"), "courses.count", 0, 1'000'000, source));
  r.course_fraction = j.at("fraction").get<double>();
  r.courses.min_legs =
      static_cast<int>(json_int<long>(j.at("min_legs"), "courses.min_legs", 0, 1'000'000, source));
  r.courses.max_legs =
      static_cast<int>(json_int<long>(j.at("max_legs"), "courses.max_legs", 0, 1'000'000, source));
  r.courses.min_width_m = j.at("min_width_m").get<double>();
  r.courses.max_width_m = j.at("max_width_m").get<double>();
  r.courses.lmax_m = j.at("lmax_m").get<double>();
  r.courses.turn_room_m = j.at("turn_room_m").get<double>();
  if (j.contains("method")) {
    const std::string m = j.at("method").get<std::string>();
    if (m != "footprint") {
      throw Error(ErrorKind::kInvalidData, source, "corrupt: courses.method '" + m + "'");
    }
    r.courses.footprint = true;
  }
  if (j.contains("max_turn_deg")) r.courses.max_turn_deg = j.at("max_turn_deg").get<double>();
  if (j.contains("right_angles")) r.courses.right_angles = j.at("right_angles").get<bool>();
  if (j.contains("rooms_fraction")) {
    r.courses.rooms_fraction = j.at("rooms_fraction").get<double>();
  }
  if (j.contains("in_transport")) r.in_transport = j.at("in_transport").get<bool>();
  if (j.contains("chain")) {
    r.course_chain =
        static_cast<int>(json_int<long>(j.at("chain"), "courses.chain", 1, kMaxGoalChain, source));
  }
}

nlohmann::json request_to_json(const SleTrainingRequest& r, const EndToEndTask* task) {
  nlohmann::json j;
  j["sle_m"] = r.sle_m;
  j["preset"] = r.preset;
  j["seed"] = r.seed;
  j["command"] = r.command;
  j["final_eval_episodes"] = r.final_eval_episodes;
  j["max_units"] = r.max_units;
  j["overrides"] = r.overrides;
  j["goal_chain"] = r.goal_chain;
  if (r.goal_heading > 0) {
    j["goal_heading"] = r.goal_heading;
    j["goal_heading_spread_rad"] = r.goal_heading_spread_rad;
    if (r.axis_always) j["observe_axis_always"] = true;
    if (r.observe_route) j["observe_route"] = true;
  }
  // Only when changed, so the models made before it keep their records.
  if (r.start_gap_m != sim::EnvConfig{}.pallet_wall_gap_m) j["start_gap_m"] = r.start_gap_m;
  if (r.courses.count > 0) j["courses"] = courses_json(r);
  if (!r.init_model.empty()) j["init_model"] = r.init_model;
  j["world"] = nlohmann::json::parse(sim::world_json(r.world));
  if (task != nullptr) {
    j["end_to_end"] = {{"map", task->map_name},
                       {"start", {task->start.x, task->start.y}},
                       {"goal", {task->goal.x, task->goal.y}}};
  }
  return j;
}

}  // namespace

learning::TrainConfig resolved_config(const SleTrainingRequest& request) {
  learning::TrainConfig config = learning::preset_named(request.preset);
  if (request.max_units > 0) config.max_units = request.max_units;
  if (request.goal_heading > 0) {
    sim::MdpConfig mdp;
    mdp.observe_heading = true;
    mdp.observe_route = request.observe_route;
    config.dqn.network.inputs = static_cast<int>(sim::frame_size(mdp)) * mdp.frames;
  }
  for (const std::string& o : request.overrides) learning::set_field(config, o);
  config.validate();
  return config;
}

std::string config_json(const learning::TrainConfig& c) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  learning::for_each_field(c, [&j](const char* name, const auto& v) {
    using T = std::decay_t<decltype(v)>;
    if constexpr (std::is_same_v<T, float>) {
      j[name] =
          std::stod(fmt::format("{}", v));  // 5e-4 as the presets write it, not 0.000500000024
    } else {
      j[name] = v;
    }
  });
  return j.dump();
}

std::vector<std::string> config_changes(const SleTrainingRequest& request) {
  const nlohmann::ordered_json preset =
      nlohmann::ordered_json::parse(config_json(learning::preset_named(request.preset)));
  const nlohmann::ordered_json resolved =
      nlohmann::ordered_json::parse(config_json(resolved_config(request)));
  std::vector<std::string> out;
  for (const auto& [name, value] : resolved.items()) {
    if (preset.at(name) != value) out.push_back(name + "=" + value.dump());
  }
  return out;
}

namespace {

SleTrainingOutcome write_trained(
    SleTrainingOutcome out, const PushEnvMaker& make_env, const SleTrainingRequest& request,
    const learning::TrainConfig& config, double sle_m, const std::string& extra_json,
    const std::function<void(const learning::TrainProgress&)>& on_episode);

/// Makes the model directory, without the temporaries of a run killed while writing its
/// checkpoint or the model.
void prepare_model_dir(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  remove_stale_temporaries(dir.string(), {kCheckpointFile, kCheckpointInfo, "weights.safetensors",
                                          "model.json", "training.csv"});
}

/// Removes the directory's checkpoint (once its model is written).
void remove_checkpoint(const std::filesystem::path& dir) {
  std::filesystem::remove(dir / kCheckpointFile);
  std::filesystem::remove(dir / kCheckpointInfo);
}

/// Error(kUsage) for an observation the request cannot train: the axis always shown without
/// goal headings, or imitation without it (the scripted pusher reads the pallet's axis for
/// every goal: hidden, it is not learned, docs/results.md "Imitation through doors").
void check_observation(const SleTrainingRequest& request) {
  if (request.axis_always && !(request.goal_heading > 0)) {
    throw Error(ErrorKind::kUsage, "--axis-always", "goes with --goal-heading, in training");
  }
  if (request.observe_route && !(resolved_config(request).dagger && request.axis_always)) {
    throw Error(ErrorKind::kUsage, "--observe-route",
                "goes with --preset imitate --goal-heading F --axis-always (the route ahead is "
                "what the pusher it imitates is told)");
  }
  if (resolved_config(request).dagger && !request.axis_always) {
    throw Error(ErrorKind::kUsage, "--preset imitate",
                "needs --goal-heading F --axis-always: the pusher it imitates reads the "
                "pallet's axis for every goal");
  }
}

/// Trains in `make_env`'s environments, keeps the best unit, evaluates it on fresh seeds and
/// writes the model.
/// `imitation`, when given, gathers an imitation's episodes elsewhere than in `make_env`'s
/// (whole transport runs), which then only makes the final evaluation's environment.
SleTrainingOutcome train_in(
    const PushEnvMaker& make_env, const SleTrainingRequest& request, double sle_m,
    const std::string& extra_json, const nlohmann::json& request_json,
    const std::function<void(const learning::TrainProgress&)>& on_episode,
    const std::function<learning::TrainResult(const learning::TrainConfig&)>& imitation = {}) {
  const learning::TrainConfig config = resolved_config(request);
  // A preset with no demonstrations and no take-over trains with no scripted pusher at all.
  const bool taught = config.demo_episodes > 0 || config.stuck_window > 0 || config.dagger;
  const learning::TrainingEnvMaker envs =
      taught ? with_scripted_pusher(make_env) : learning::TrainingEnvMaker([make_env] {
        return learning::TrainingEnv{make_env(), {}};
      });
  const std::filesystem::path dir(request.out_dir);
  const std::string ckpt = (dir / kCheckpointFile).string();
  SleTrainingOutcome out;
  if (config.dagger) {
    // DAgger keeps no checkpoint and starts from nothing.
    if (request.resume || !request.init_model.empty()) {
      throw Error(ErrorKind::kUsage, request.resume ? "--resume" : "--init",
                  "training by imitation (dagger) runs in one go from a random network");
    }
    prepare_model_dir(dir);
    const auto t0 = std::chrono::steady_clock::now();
    out.result = imitation
                     ? imitation(config)
                     : learning::imitate(envs, config, request.seed, request.threads, on_episode);
    out.train_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out = write_trained(out, make_env, request, config, sle_m, extra_json, on_episode);
    // An interrupted Algorithm 1 run's checkpoint here must not resume over this model.
    remove_checkpoint(dir);
    return out;
  }
  learning::Trainer trainer(envs, config, request.seed, request.threads);
  // A warm start, and where it came from (a resumed run has the network in its checkpoint,
  // and the record in the checkpoint's json).
  nlohmann::json run_json = request_json;
  std::string init_record = request.init_record;
  if (!request.init_model.empty() && !request.resume) {
    const modelio::LoadedModel init = modelio::load_model(request.init_model);
    try {
      trainer.start_from(init.net.params());
    } catch (const Error& e) {
      if (e.kind() != ErrorKind::kUsage) throw;
      throw Error(ErrorKind::kUsage, request.init_model, e.what());
    }
    const nlohmann::json extra = nlohmann::json::parse(init.info.extra_json);
    nlohmann::json j;
    j["model"] = request.init_model;
    j["command"] = init.info.command;
    j["commit"] = init.info.commit;
    if (extra.contains("training")) j["training"] = extra.at("training");
    run_json["init"] = j;
    init_record = j.dump();
  }
  const std::string init_json =
      init_record.empty() ? std::string() : "\"init\":" + init_record + ",";
  if (request.resume) trainer.restore(read_file(ckpt));
  prepare_model_dir(dir);
  // After every unit: the checkpoint, and what run it belongs to.
  auto save_checkpoint = [&](const learning::Trainer& t) {
    write_files_atomic(
        {{ckpt, t.checkpoint()}, {(dir / kCheckpointInfo).string(), run_json.dump(2) + "\n"}});
  };
  out.result = trainer.run(on_episode, save_checkpoint);
  out.train_s = trainer.elapsed_s();
  out = write_trained(out, make_env, request, config, sle_m, extra_json + init_json, on_episode);
  remove_checkpoint(dir);
  return out;
}

/// Evaluates the kept network on fresh seeds and writes the model directory (weights,
/// model.json, training.csv).
SleTrainingOutcome write_trained(
    SleTrainingOutcome out, const PushEnvMaker& make_env, const SleTrainingRequest& request,
    const learning::TrainConfig& config, double sle_m, const std::string& extra_json,
    const std::function<void(const learning::TrainProgress&)>& on_episode) {
  const std::filesystem::path dir(request.out_dir);

  // The acting ε as a decimal (0.03, not the float's 0.029999999329447746).
  const double act_epsilon = std::stod(fmt::format("{}", config.eval_epsilon));
  learning::Mlp best(config.dqn.network, request.seed);
  best.params() = out.result.best_params;
  const std::unique_ptr<sim::PushEnv> env = make_env();
  out.evaluation = sim::run_episodes(
      *env,
      sim::with_random_actions(greedy_policy(std::make_shared<const learning::Mlp>(best)),
                               act_epsilon),
      static_cast<std::size_t>(request.final_eval_episodes), evaluation_seed(request.seed), false,
      request.threads, [&](std::size_t done, std::size_t total) {
        if (!on_episode) return;
        learning::TrainProgress p;
        p.phase = learning::TrainPhase::kEvaluation;
        p.phase_done = static_cast<long>(done);
        p.phase_total = static_cast<long>(total);
        p.elapsed_s = out.train_s;
        on_episode(p);
      });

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
  info.act_epsilon = act_epsilon;
  if (env->config().mdp.observe_heading) {
    const sim::MdpConfig& m = env->config().mdp;
    info.observation = fmt::format(
        "ours: 3 stacked frames of eq. (2) [d(r,o), d(r,g), cos/sin bearing(r,o), cos/sin "
        "bearing(r,g)] followed by [cos/sin 2(pallet axis - robot heading), 1, cos/sin 2(goal "
        "heading - pallet axis)] for a goal with a heading, {} without{}",
        m.observe_axis_always ? "[cos/sin 2(pallet axis - robot heading), 0, 0, 0]"
                              : "all 5 of them 0",
        m.observe_route
            ? fmt::format("; then [1, d(r,n), cos/sin bearing(r,n), cos/sin 2(heading of n - "
                          "pallet axis)] for the sub-goal after the goal and for the route's "
                          "next turn (6 zeros for none; distances capped at {} m), and {} wall "
                          "ranges from the pallet's centre capped at {} m, the first straight "
                          "ahead of the robot",
                          m.route_range_m, m.wall_rays, m.wall_range_m)
            : std::string());
  }
  info.extra_json = fmt::format(
      R"({{"preset":"{}","config":{},"world":{},{}"training":{{"episodes":{},"units":{},"wall_s":{:.1f},"reached_threshold":{},"best_unit":{},"best_success":{:.4f},"demo_transitions":{},"takeovers":{}{}}},"evaluation":{}}})",
      request.preset, config_json(config), sim::world_json(request.world), extra_json, episodes,
      out.result.units.size(), out.train_s, out.result.reached_threshold ? "true" : "false",
      out.result.best_unit, out.result.best_success, out.result.demo_transitions,
      out.result.takeovers,
      out.result.expert_success < 0
          ? std::string()
          : fmt::format(R"(,"expert_success":{:.4f})", out.result.expert_success),
      sim::summary_json(out.evaluation));
  modelio::save_model(request.out_dir, best, info);
  write_file_atomic((dir / "training.csv").string(), csv);
  return out;
}

}  // namespace

SleTrainingOutcome train_in_sle(
    const SleTrainingRequest& request,
    const std::function<void(const learning::TrainProgress&)>& on_episode) {
  check_observation(request);
  const double side = request.sle_m;
  sim::EnvConfig env;
  env.sim = request.world;
  env.goal_chain = request.goal_chain;
  env.course_fraction = request.course_fraction;
  env.course_chain = request.course_chain;
  env.pallet_wall_gap_m = request.start_gap_m;
  env.goal_heading_fraction = request.goal_heading;
  env.goal_heading_spread_rad = request.goal_heading_spread_rad;
  env.mdp.observe_heading = request.goal_heading > 0;
  env.mdp.observe_axis_always = request.goal_heading > 0 && request.axis_always;
  env.mdp.observe_route = request.goal_heading > 0 && request.observe_route;
  std::string extra = fmt::format(R"("goal_chain":{},)", request.goal_chain);
  if (request.goal_heading > 0) {
    extra += fmt::format(
        R"("goal_heading":{},"goal_heading_spread_rad":{},"eps_heading_rad":{},"w_heading":{},)",
        request.goal_heading, request.goal_heading_spread_rad, env.mdp.eps_heading_rad,
        env.mdp.w_heading);
    if (env.mdp.observe_axis_always) extra += R"("observe_axis_always":true,)";
    if (env.mdp.observe_route) {
      extra += fmt::format(
          R"("observe_route":true,"wall_rays":{},"wall_range_m":{},"route_range_m":{},)",
          env.mdp.wall_rays, env.mdp.wall_range_m, env.mdp.route_range_m);
    }
  }
  if (request.start_gap_m != sim::EnvConfig{}.pallet_wall_gap_m) {
    extra += fmt::format(R"("start_gap_m":{},)", request.start_gap_m);
  }
  std::shared_ptr<const std::vector<sim::Course>> courses;
  if (request.courses.count > 0) {
    CourseSpec spec = request.courses;
    spec.seed = request.seed;
    courses = std::make_shared<const std::vector<sim::Course>>(make_courses(spec));
    extra += "\"courses\":" + courses_json(request).dump() + ",";
  }
  std::function<learning::TrainResult(const learning::TrainConfig&)> imitation;
  if (request.in_transport) {
    if (!courses || !resolved_config(request).dagger) {
      throw Error(ErrorKind::kUsage, "--in-transport",
                  "goes with --preset imitate and --courses N (its runs are through the courses)");
    }
    imitation = [&request, env, courses, &on_episode](const learning::TrainConfig& config) {
      return imitate_in_transport(*courses, env, request.courses.lmax_m, config, request.seed,
                                  request.threads, on_episode);
    };
  }
  return train_in(
      [side, env, courses] {
        auto e = sim::PushEnv::sle(side, env);
        e->set_courses(courses);
        return e;
      },
      request, side, extra, request_to_json(request, nullptr), on_episode, imitation);
}

SleTrainingOutcome train_end_to_end(
    const SleTrainingRequest& request, const EndToEndTask& task,
    const std::function<void(const learning::TrainProgress&)>& on_episode) {
  sim::EnvConfig config;
  config.sim = request.world;
  config.mdp.max_steps = kEndToEndSteps;
  auto make_env = [&task, config] {
    return sim::PushEnv::on_map(task.workspace, task.start, task.goal, config);
  };
  nlohmann::json e2e;
  e2e["map"] = task.map_name;
  e2e["start"] = {task.start.x, task.start.y};
  e2e["goal"] = {task.goal.x, task.goal.y};
  e2e["episode_steps"] = kEndToEndSteps;
  return train_in(make_env, request, 0.0, "\"end_to_end\":" + e2e.dump() + ",",
                  request_to_json(request, &task), on_episode);
}

CheckpointRecord parse_checkpoint_record(const std::string& text, const std::string& source) {
  CheckpointRecord out;
  SleTrainingRequest& req = out.request;
  auto integer = [&source](const nlohmann::json& v, const char* what, long lo, long hi) {
    return static_cast<int>(json_int<long>(v, what, lo, hi, source));
  };
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    req.sle_m = j.at("sle_m").get<double>();
    req.preset = j.at("preset").get<std::string>();
    req.seed = json_int<std::uint64_t>(j.at("seed"), "seed", 0,
                                       std::numeric_limits<std::uint64_t>::max(), source);
    req.command = j.at("command").get<std::string>();
    req.final_eval_episodes =
        integer(j.at("final_eval_episodes"), "final_eval_episodes", 0, kMaxEvalEpisodes);
    req.max_units = integer(j.at("max_units"), "max_units", 0, kMaxUnits);
    if (j.contains("overrides")) req.overrides = j.at("overrides").get<std::vector<std::string>>();
    if (j.contains("goal_chain")) {
      req.goal_chain = integer(j.at("goal_chain"), "goal_chain", 1, kMaxGoalChain);
    }
    if (j.contains("goal_heading")) {
      req.goal_heading = j.at("goal_heading").get<double>();
      req.goal_heading_spread_rad = j.at("goal_heading_spread_rad").get<double>();
      req.axis_always =
          j.contains("observe_axis_always") && j.at("observe_axis_always").get<bool>();
    } else if (j.contains("observe_axis_always")) {
      throw Error(ErrorKind::kInvalidData, source,
                  "corrupt: observe_axis_always without goal_heading");
    }
    if (j.contains("start_gap_m")) req.start_gap_m = j.at("start_gap_m").get<double>();
    if (j.contains("courses")) courses_from_json(j.at("courses"), req, source);
    if (j.contains("init_model")) {
      req.init_model = j.at("init_model").get<std::string>();
      if (j.contains("init")) req.init_record = j.at("init").dump();
    }
    // (None: made before world files, in the defaults of then.)
    req.world =
        sim::recorded_world_from_json(j.contains("world") ? j.at("world").dump() : "{}", source);
    if (j.contains("end_to_end")) {
      const auto& e = j.at("end_to_end");
      const std::string map_path = e.at("map").get<std::string>();
      geometry::Map map = geometry::read_map_file(map_path);
      const Vec2 start{e.at("start").at(0).get<double>(), e.at("start").at(1).get<double>()};
      map.start = start;
      map.goal = Vec2{e.at("goal").at(0).get<double>(), e.at("goal").at(1).get<double>()};
      out.task = EndToEndTask{map_path, geometry::start_part(map, map_path), start, *map.goal};
    }
  } catch (const nlohmann::json::exception& e) {
    throw Error(ErrorKind::kInvalidData, source, std::string("corrupt: ") + e.what());
  }
  // What a run checks of its flags, checked here as the record's: a bad value is corrupt data.
  try {
    if (req.courses.count > 0) req.courses.validate();
    sim::validate_goal_headings(req.goal_heading, req.goal_heading_spread_rad);
    // (Imitation keeps no checkpoint.)
    if (resolved_config(req).dagger) {
      throw Error(ErrorKind::kUsage, "preset", "a run by imitation keeps no checkpoint");
    }
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::kUsage) throw;
    throw Error(
        ErrorKind::kInvalidData, source,
        fmt::format("corrupt: {}{}{}", e.subject(), e.subject().empty() ? "" : ": ", e.what()));
  }
  return out;
}

SleTrainingOutcome resume_training(
    const std::string& dir, const std::string& command, int threads,
    const std::function<void(const learning::TrainProgress&)>& on_episode) {
  const std::string info_path = (std::filesystem::path(dir) / kCheckpointInfo).string();
  if (!std::filesystem::exists(info_path)) {
    throw Error(ErrorKind::kNoInput, dir,
                "no checkpoint to resume (checkpoint.json is written after each unit)");
  }
  CheckpointRecord record =
      parse_checkpoint_record(read_file(info_path, std::uint64_t{64} << 20), info_path);
  SleTrainingRequest& req = record.request;
  const std::optional<EndToEndTask>& task = record.task;
  req.command += " && " + command;
  req.out_dir = dir;
  req.resume = true;
  req.threads = threads;
  try {
    return task ? train_end_to_end(req, *task, on_episode) : train_in_sle(req, on_episode);
  } catch (const Error& e) {
    if (e.subject().empty()) throw Error(e.kind(), dir, e.what());
    throw;
  }
}

namespace {

/// The model's goal headings; Error(kInvalidData, naming model.json) when they are mistyped or
/// out of range.
GoalHeadings goal_headings_of(const modelio::LoadedModel& model, const std::string& model_dir) {
  const nlohmann::json extra = nlohmann::json::parse(model.info.extra_json);
  GoalHeadings out;
  const std::string source = (std::filesystem::path(model_dir) / "model.json").string();
  if (!extra.contains("goal_heading")) {
    for (const char* key : {"observe_axis_always", "observe_route"}) {
      if (extra.contains(key)) {
        throw Error(ErrorKind::kInvalidData, source,
                    fmt::format("invalid model: {} without goal_heading", key));
      }
    }
    return out;
  }
  try {
    out.fraction = extra.at("goal_heading").get<double>();
    out.spread_rad = extra.value("goal_heading_spread_rad", out.spread_rad);
    out.eps_rad = extra.value("eps_heading_rad", out.eps_rad);
    out.weight = extra.value("w_heading", out.weight);
    out.axis_always =
        extra.contains("observe_axis_always") && extra.at("observe_axis_always").get<bool>();
    out.route = extra.contains("observe_route") && extra.at("observe_route").get<bool>();
    if (out.route) {
      for (const char* key : {"wall_rays", "wall_range_m", "route_range_m"}) {
        if (!extra.contains(key) || !extra.at(key).is_number()) {
          throw Error(ErrorKind::kInvalidData, source,
                      fmt::format("invalid model: observe_route needs a number {}", key));
        }
      }
      out.wall_rays =
          static_cast<int>(json_int<long>(extra.at("wall_rays"), "wall_rays", 1, 64, source));
      out.wall_range_m = extra.at("wall_range_m").get<double>();
      out.route_range_m = extra.at("route_range_m").get<double>();
    }
    sim::validate_goal_headings(out.fraction, out.spread_rad);
    sim::MdpConfig mdp;  // its own checks of the tolerance, the weight and the readings
    mdp.observe_heading = true;
    mdp.eps_heading_rad = out.eps_rad;
    mdp.w_heading = out.weight;
    mdp.observe_route = out.route;
    mdp.wall_rays = out.wall_rays;
    mdp.wall_range_m = out.wall_range_m;
    mdp.route_range_m = out.route_range_m;
    mdp.validate();
  } catch (const nlohmann::json::exception& e) {
    throw Error(ErrorKind::kInvalidData, source, std::string("mistyped goal heading: ") + e.what());
  } catch (const Error& e) {
    if (e.kind() == ErrorKind::kInvalidData) throw;  // already naming model.json
    throw Error(ErrorKind::kInvalidData, source,
                fmt::format("invalid model: {} {}", e.subject(), e.what()));
  }
  return out;
}

/// Throws Error(kInvalidData, naming the model) unless its network reads the simulator's
/// observation (eq. 3: 6 values per stacked frame, 11 for a model of goal headings, 31 with the
/// route) and answers its eight actions (eq. 4).
void check_fits_the_mdp(const modelio::LoadedModel& model, const std::string& model_dir) {
  sim::MdpConfig mdp;
  const GoalHeadings headings = goal_headings_of(model, model_dir);
  mdp.observe_heading = headings.fraction > 0;
  mdp.observe_route = headings.route;
  mdp.wall_rays = headings.wall_rays;
  const std::size_t frame = sim::frame_size(mdp);
  const auto inputs = static_cast<std::size_t>(model.net.shape().inputs);
  const auto outputs = static_cast<std::size_t>(model.net.shape().outputs);
  const std::size_t want = frame * static_cast<std::size_t>(mdp.frames);
  if (inputs != want || outputs != sim::kActionCount) {
    throw Error(ErrorKind::kInvalidData, model_dir,
                fmt::format("invalid model: its layout has {} inputs and {} outputs; the "
                            "observation (eq. 3, {} frames of {}) has {} and the actions (eq. 4) "
                            "are {}",
                            inputs, outputs, mdp.frames, frame, want, sim::kActionCount));
  }
}

}  // namespace

sim::PolicyFactory model_policy(const std::string& model_dir, std::optional<double> act_epsilon) {
  modelio::LoadedModel model = modelio::load_model(model_dir);
  check_fits_the_mdp(model, model_dir);
  return sim::with_random_actions(
      greedy_policy(std::make_shared<const learning::Mlp>(std::move(model.net))),
      act_epsilon.value_or(model.info.act_epsilon));
}

double model_sle(const std::string& model_dir) {
  return modelio::load_model(model_dir).info.sle_m;
}

void GoalHeadings::apply(sim::EnvConfig& env, double fraction_drawn) const {
  env.mdp.observe_heading = fraction > 0;
  env.mdp.observe_axis_always = fraction > 0 && axis_always;
  env.mdp.observe_route = fraction > 0 && route;
  env.mdp.wall_rays = wall_rays;
  env.mdp.wall_range_m = wall_range_m;
  env.mdp.route_range_m = route_range_m;
  if (fraction <= 0) return;
  env.mdp.eps_heading_rad = eps_rad;
  env.mdp.w_heading = weight;
  env.goal_heading_fraction = fraction_drawn;
  env.goal_heading_spread_rad = spread_rad;
}

GoalHeadings model_goal_headings(const std::string& model_dir) {
  return goal_headings_of(modelio::load_model(model_dir), model_dir);
}

double model_act_epsilon(const std::string& model_dir) {
  return modelio::load_model(model_dir).info.act_epsilon;
}

sim::SimConfig model_world(const std::string& model_dir) {
  const modelio::LoadedModel model = modelio::load_model(model_dir);
  const nlohmann::json extra = nlohmann::json::parse(model.info.extra_json);
  // (None: made before world files, in the defaults of then.)
  return sim::recorded_world_from_json(extra.contains("world") ? extra.at("world").dump() : "{}",
                                       (std::filesystem::path(model_dir) / "model.json").string());
}

std::optional<std::string> world_warning(const std::string& model_dir,
                                         const sim::SimConfig& world) {
  const std::vector<std::string> diff = sim::world_differences(model_world(model_dir), world);
  if (diff.empty()) return std::nullopt;
  return fmt::format(
      "{}: warning: trained in another world ({}); what it learned need not carry over", model_dir,
      fmt::join(diff, ", "));
}

}  // namespace tsd::training
