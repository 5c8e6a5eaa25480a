// tsdtransport: plans a map's sub-goal route and pushes the pallet along it in simulation, over
// many seeded trials (Algorithm 5, CONTRACTS.md). `tsdtransport merge F...` joins shards.

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <thread>

#include "app_common.hpp"
#include "tsd/core/atomic_file.hpp"
#include "tsd/core/error.hpp"
#include "tsd/core/rate.hpp"
#include "tsd/geometry/map_io.hpp"
#include "tsd/planning/planner.hpp"
#include "tsd/planning/writers.hpp"
#include "tsd/sim/world_file.hpp"
#include "tsd/training/sle_training.hpp"
#include "tsd/transport/report.hpp"
#include "tsd/transport/run_route.hpp"

namespace {

using namespace tsd;

int merge_main(int argc, char** argv) {
  const std::string program = "tsdtransport merge";
  CLI::App app{"Joins the --json outputs of the shards of one tsdtransport run."};
  tsd::apps::add_version_flag(app, "tsdtransport");
  std::vector<std::string> files;
  std::string json_path = "-";
  app.add_option("FILES", files, "shard outputs (tsdtransport --shard I/N --json F)")->required();
  app.add_option("--json", json_path,
                 "write the merged summary to F instead of stdout (alone or '-': stdout)")
      ->expected(0, 1)
      ->default_val(json_path);
  return tsd::apps::run_main(program, app, argc, argv, [&]() {
    const auto [summary, info] = transport::merge_summaries(files);
    std::vector<OutputFile> outputs;
    outputs.emplace_back(json_path, transport::summary_json(summary, info) + "\n");
    write_files_atomic(outputs);
    if (json_path != "-") std::cout << transport::table_row(summary, info);
    return 0;
  });
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "merge") return merge_main(argc - 1, argv + 1);
  const std::string program = "tsdtransport";
  CLI::App app{
      "Pushes the pallet through a map via its planned sub-goals (Algorithm 5), over seeded "
      "trials.\n'tsdtransport merge F... [--json F]' joins the --json outputs of --shard runs "
      "into the summary one run gives."};
  tsd::apps::add_version_flag(app, program);
  std::string map_path;
  std::string model_dir;
  std::string policy_name;
  planning::PlannerConfig plan_config;
  transport::TransportConfig config;
  // Defaults chosen by measurement (docs/results.md, Table 5): the paper's midpoints, 4 m legs
  // (tsdplan's), turn room, recovery, pursuit.
  std::string method = "paper";
  plan_config.lmax_m = 4.0;
  plan_config.turn_room_m = 0.5;
  std::size_t trials = 200;
  std::uint64_t seed = 1;
  int threads = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  std::string shard_text = "0/1";
  std::string json_path;
  std::string svg_path;
  std::string trajectories_path;
  std::string start_text;
  std::string goal_text;
  bool no_recovery = false;
  bool end_to_end = false;
  bool quiet = false;
  app.add_option("MAP", map_path,
                 "map file (WKT in metres, or a ROS map_server map.yaml) with start and goal")
      ->required();
  auto* model_opt = app.add_option("--model", model_dir, "model directory (tsdtrain --out)");
  auto* policy_opt = app.add_option("--policy", policy_name, "scripted: the scripted pusher")
                         ->check(CLI::Validator(
                             [](const std::string& v) {
                               return v == "scripted"
                                          ? std::string()
                                          : "'" + v +
                                                "' is not a policy: --policy takes 'scripted'; "
                                                "a model directory goes with --model";
                             },
                             "scripted"));
  model_opt->excludes(policy_opt);
  double act_epsilon = -1;
  tsd::apps::add_act_epsilon_flag(app, act_epsilon);
  app.add_option("--lmax", plan_config.lmax_m, "L_max^w: longest leg between sub-goals, m")
      ->default_val(plan_config.lmax_m);
  auto* method_opt =
      app.add_option("--method", method,
                     "paper: Algorithms 2-4 (default; auto when its midpoint graph does not "
                     "connect); auto: shortest path with clearance")
          ->check(CLI::IsMember({"paper", "auto"}))
          ->default_val(method);
  app.add_option("--clearance", plan_config.clearance_m, "object centre to walls, m")
      ->default_val(plan_config.clearance_m);
  app.add_option("--turn-room", plan_config.turn_room_m,
                 "move each turn of the route (up to 1.5 m) so the pallet has this much more "
                 "room than the clearance there, m (0: off)")
      ->default_val(plan_config.turn_room_m);
  geometry::MapReadOptions read;
  tsd::apps::add_grid_flags(app, read.grid);
  app.add_option("--start", start_text, "start X,Y, m (overrides the map's)");
  app.add_option("--goal", goal_text, "goal X,Y, m (overrides the map's)");
  app.add_option("--trials", trials, "number of trials")
      ->default_val(trials)
      ->check(CLI::Range(std::size_t{1}, transport::kMaxTrials));
  tsd::apps::add_seed_flag(app, seed);
  app.add_option("--threads", threads,
                 "worker threads (results do not depend on it; default: the cores)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  app.add_option("--shard", shard_text, "run only the trials t with t mod N == I")
      ->default_val(shard_text);
  // As the other programs' --json (the JSON on stdout) when given alone; or into F.
  app.add_option("--json", json_path,
                 "print the summary JSON on stdout instead of the table, or write it to F")
      ->expected(0, 1)
      ->default_str("-");
  app.add_option("--svg", svg_path, "draw ten trials' trajectories here");
  app.add_option("--trajectories", trajectories_path, "write every pose of every trial (CSV)");
  std::string plan_only;
  app.add_option("--plan-only", plan_only,
                 "write the route these flags would push (GeoJSON, as tsdplan's; '-' for stdout) "
                 "and stop: no trial runs, no model is needed")
      ->excludes("--json")
      ->excludes("--svg")
      ->excludes("--trajectories");
  auto* leg_steps_opt =
      app.add_option("--leg-steps", config.leg_step_limit,
                     "control steps one leg may take (default 1000; 3000 with --end-to-end)")
          ->check(CLI::Range(1, 10000000));
  app.add_flag("--end-to-end", end_to_end,
               "no sub-goals: push straight for the goal, one leg (the paper's Table 4 baseline)");
  app.add_flag(
      "--no-recovery", no_recovery,
      "give up when a leg fails, each leg running to its step limit (the paper's behaviour)");
  app.add_option("--pass-radius", config.pass_radius_m,
                 "a sub-goal before the last also counts as reached when the pallet is within "
                 "this many metres of it and already past it (0: only eps_success, the paper)")
      ->default_val(config.pass_radius_m);
  // Ours by default (measured in docs/results.md, "Pursuing the route"); 0 is the paper.
  config.pursuit.lookahead_m = 1.5;
  app.add_option("--lookahead", config.pursuit.lookahead_m,
                 "show the policy a goal this far ahead of the pallet along the route instead of "
                 "the sub-goal itself, m (0: the sub-goal, the paper; off with --end-to-end)")
      ->default_val(config.pursuit.lookahead_m);
  app.add_option("--lookahead-gain", config.pursuit.gain,
                 "move that goal towards the route by this many times the pallet's distance "
                 "from it")
      ->default_val(config.pursuit.gain);
  app.add_flag("--quiet", quiet, "no progress output");
  std::string world_path;
  app.add_option("--world", world_path,
                 "the robot and the object, a JSON world file (docs/world.md; default: the "
                 "TurtleBot3 waffle and the 1.2 x 0.8 m pallet)");

  return tsd::apps::run_main(program, app, argc, argv, [&]() {
    if (model_opt->count() == 0 && policy_opt->count() == 0 && plan_only.empty()) {
      throw Error(ErrorKind::kUsage, "", "give --model DIR or --policy scripted");
    }
    if (act_epsilon >= 0 && model_opt->count() == 0) {
      throw Error(ErrorKind::kUsage, "--act-epsilon", "goes with --model");
    }
    const transport::Shard shard = transport::parse_shard(shard_text);
    const bool leg_steps_given = leg_steps_opt->count() > 0;
    config.recovery = !no_recovery;
    config.validate();  // before the model is read and the route planned
    plan_config.method = method == "paper" ? planning::Method::kPaper : planning::Method::kAuto;
    plan_config.validate();
    planning::Endpoints ends;
    if (!start_text.empty()) ends.start = tsd::apps::parse_point(start_text, "--start");
    if (!goal_text.empty()) ends.goal = tsd::apps::parse_point(goal_text, "--goal");

    const sim::SimConfig world =
        world_path.empty() ? sim::SimConfig{} : sim::read_world_file(world_path);
    // The policy first: a bad model is reported before any planning.
    sim::PolicyFactory policy;
    transport::RunInfo info;
    if (model_opt->count() > 0) {
      if (!std::filesystem::exists(model_dir)) {
        throw Error(ErrorKind::kNoInput, model_dir, "no such model directory");
      }
      policy = training::model_policy(model_dir, tsd::apps::act_epsilon_override(act_epsilon));
      if (auto w = training::world_warning(model_dir, world))
        std::cerr << program << ": " << *w << '\n';
      info.act_epsilon = act_epsilon >= 0 ? act_epsilon : training::model_act_epsilon(model_dir);
      info.sle_m = training::model_sle(model_dir);
      info.policy = model_dir;
      if (info.sle_m == 0 && !end_to_end) {
        throw Error(ErrorKind::kUsage, "--model",
                    model_dir +
                        " was trained end to end in a map, not in an SLE: run it with "
                        "--end-to-end");
      }
      if (!end_to_end)
        transport::check_model_reach(model_dir, info.sle_m, config, plan_config.lmax_m);
    } else {
      policy = sim::scripted_policy();
      info.policy = "scripted";
    }

    read.start = ends.start;
    read.goal = ends.goal;
    const geometry::Map map = tsd::apps::read_map(program, map_path, read, quiet);
    if (!quiet) {
      tsd::apps::print_warning(
          program, planning::clearance_warning(plan_config.clearance_m, world.pallet_length_m,
                                               world.pallet_width_m));
    }
    if (end_to_end) {
      // One leg from the start straight to the goal: the planner only checks the endpoints.
      plan_config.lmax_m = 1e6;
      plan_config.method = planning::Method::kAuto;
      plan_config.turn_room_m = 0.0;
      config.pursuit.lookahead_m = 0.0;  // no route to pursue
      if (!leg_steps_given) {
        config.leg_step_limit = training::kEndToEndSteps;
      }
    }
    transport::RunRoute run = tsd::apps::naming_file(map_path, [&] {
      return transport::plan_run_route(
          map, plan_config, ends,
          plan_config.method == planning::Method::kPaper && method_opt->count() == 0);
    });
    if (run.fell_back && !quiet) {  // a note, not an error: the default falls back by design
      std::cerr << program << ": " << map_path << ": note: the paper's method has no route ("
                << *run.fell_back << "); planning with --method auto\n";
    }
    if (!run.plan.ok()) {
      tsd::apps::print_error(program, map_path, run.plan.error_line());
      return 1;
    }
    if (run.fell_back) method = "auto";
    const planning::PlannerConfig& used = run.config;
    const planning::Route& route = run.plan.route;
    if (!plan_only.empty()) {
      write_files_atomic({{plan_only, planning::route_to_geojson(route)}});
      return 0;
    }
    transport::TransportTask task;
    task.env.sim = world;
    task.workspace = route.workspace;
    task.start = route.start;
    task.subgoals = end_to_end ? std::vector<Vec2>{route.goal} : route.subgoals;
    if (!end_to_end) task.replan = transport::replanner(map, used, route.goal);

    info.map = map_path;
    info.lmax_m = end_to_end ? 0.0 : used.lmax_m;
    info.method = end_to_end ? "end-to-end" : method;
    info.recovery = config.recovery;
    info.pass_radius_m = config.pass_radius_m;
    info.lookahead_m = config.pursuit.lookahead_m;
    info.lookahead_gain = config.pursuit.on() ? config.pursuit.gain : 0.0;
    info.trials_total = trials;
    info.shard = shard;
    info.subgoals = route.subgoals.size();
    info.route_length_m = route.length_m;
    const bool draw = !svg_path.empty();
    const bool every_pose = !trajectories_path.empty();
    // The drawing shows the first ten trials of this shard.
    const std::size_t draw_limit = shard.index + 10 * shard.count;
    const transport::TransportSummary summary = transport::run_trials(
        task, policy, config, trials, seed, threads, shard,
        [&](std::size_t t) { return every_pose || (draw && t < draw_limit); },
        tsd::apps::progress_line("trials", quiet));

    std::vector<OutputFile> outputs;
    if (draw) {
      const std::string title =
          fmt::format("{}: {}, L_max {:g} m, {} method: {}/{} successes", map_path, info.policy,
                      info.lmax_m, method, summary.successes, summary.trials);
      outputs.emplace_back(svg_path, transport::trajectories_svg(task, summary, title));
    }
    if (every_pose) {
      outputs.emplace_back(trajectories_path,
                           transport::trajectories_csv(summary, task.env.sim.control_period_s));
    }
    if (!json_path.empty()) {
      outputs.emplace_back(json_path, transport::summary_json(summary, info) + "\n");
    }
    if (json_path != "-") {
      outputs.emplace_back("-", transport::table_header() + transport::table_row(summary, info));
    }
    write_files_atomic(outputs);
    if (!quiet) {
      std::cerr << fmt::format("{}: {} successes, {} recoveries, {} control steps in {:.2f} s\n",
                               map_path, format_successes(summary.successes, summary.trials),
                               summary.recoveries, summary.control_steps, summary.wall_s);
    }
    return 0;
  });
}
