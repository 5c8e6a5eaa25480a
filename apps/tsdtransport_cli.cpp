#include "tsdtransport_cli.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <thread>

#include "app_common.hpp"
#include "tsd/core/atomic_file.hpp"
#include "tsd/transport/report.hpp"

namespace tsd::apps {

void add_transport_flags(CLI::App& app, TransportArgs& a) {
  // Defaults chosen by measurement (docs/results.md, Table 5): the paper's midpoints, 4 m legs
  // (tsdplan's), turn room, recovery, pursuit.
  a.plan_config.lmax_m = 4.0;
  a.plan_config.turn_room_m = 0.5;
  app.add_option("MAP", a.map_path,
                 "map file (WKT in metres, or a ROS map_server map.yaml) with start and goal")
      ->required();
  a.model_opt = app.add_option("--model", a.model_dir, "model directory (tsdtrain --out)");
  a.policy_opt = app.add_option("--policy", a.policy_name, "scripted: the scripted pusher")
                     ->check(CLI::Validator(
                         [](const std::string& v) {
                           return v == "scripted"
                                      ? std::string()
                                      : "'" + v +
                                            "' is not a policy: --policy takes 'scripted'; "
                                            "a model directory goes with --model";
                         },
                         "scripted"));
  a.model_opt->excludes(a.policy_opt);
  tsd::apps::add_act_epsilon_flag(app, a.act_epsilon);
  app.add_option("--lmax", a.plan_config.lmax_m, "L_max^w: longest leg between sub-goals, m")
      ->default_val(a.plan_config.lmax_m);
  a.method_opt =
      app.add_option("--method", a.method,
                     "paper: Algorithms 2-4 (default; auto when its midpoint graph does not "
                     "connect); auto: shortest path with clearance; footprint: auto, or the "
                     "pallet's rectangle in SE(2) where the disc does not fit")
          ->check(CLI::IsMember({"paper", "auto", "footprint"}))
          ->default_val(a.method);
  app.add_option("--clearance", a.plan_config.clearance_m, "object centre to walls, m")
      ->default_val(a.plan_config.clearance_m);
  app.add_option("--turn-room", a.plan_config.turn_room_m,
                 "move each turn of the route (up to 1.5 m) so the pallet has this much more "
                 "room than the clearance there, and keep that room along every leg where the "
                 "map allows (a route at most 1.1 x as long), m (0: off)")
      ->default_val(a.plan_config.turn_room_m);
  tsd::apps::add_grid_flags(app, a.read.grid);
  app.add_option("--start", a.start_text, "start X,Y, m (overrides the map's)");
  app.add_option("--goal", a.goal_text, "goal X,Y, m (overrides the map's)");
  app.add_option("--trials", a.trials, "number of trials")
      ->default_val(a.trials)
      ->check(CLI::Range(std::size_t{1}, transport::kMaxTrials));
  tsd::apps::add_seed_flag(app, a.seed);
  app.add_option("--threads", a.threads,
                 "worker threads (results do not depend on it; default: the cores)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  app.add_option("--shard", a.shard_text, "run only the trials t with t mod N == I")
      ->default_val(a.shard_text);
  // As the other programs' --json (the JSON on stdout) when given alone; or into F.
  app.add_option("--json", a.json_path,
                 "print the summary JSON on stdout instead of the table, or write it to F")
      ->expected(0, 1)
      ->default_str("-");
  app.add_option("--svg", a.svg_path, "draw ten trials' trajectories here");
  app.add_option("--trajectories", a.trajectories_path, "write every pose of every trial (CSV)");
  add_html_flags(app, a.html_path, &a.html_trials);
  app.add_option("--plan-only", a.plan_only,
                 "write the route these flags would push (GeoJSON, as tsdplan's; '-' for stdout) "
                 "and stop: no trial runs, no model is needed")
      ->excludes("--json")
      ->excludes("--svg")
      ->excludes("--trajectories")
      ->excludes("--html");
  a.leg_steps_opt =
      app.add_option("--leg-steps", a.config.leg_step_limit,
                     "control steps one leg may take (default 1000; 3000 with --end-to-end)")
          ->check(CLI::Range(1, 10000000));
  app.add_flag("--end-to-end", a.end_to_end,
               "no sub-goals: push straight for the goal, one leg (the paper's Table 4 baseline)");
  app.add_flag(
      "--no-recovery", a.no_recovery,
      "give up when a leg fails, each leg running to its step limit (the paper's behaviour)");
  app.add_option("--pass-radius", a.config.pass_radius_m,
                 "a sub-goal before the last also counts as reached when the pallet is within "
                 "this many metres of it and already past it (0: only eps_success, the paper)")
      ->default_val(a.config.pass_radius_m);
  // Ours by default (measured in docs/results.md, "Pursuing the route"); 0 is the paper.
  a.config.pursuit.lookahead_m = 1.5;
  app.add_option("--lookahead", a.config.pursuit.lookahead_m,
                 "show the policy a goal this far ahead of the pallet along the route instead of "
                 "the sub-goal itself, m (0: the sub-goal, the paper; off with --end-to-end)")
      ->default_val(a.config.pursuit.lookahead_m);
  app.add_option("--lookahead-gain", a.config.pursuit.gain,
                 "move that goal towards the route by this many times the pallet's distance "
                 "from it")
      ->default_val(a.config.pursuit.gain);
  app.add_option("--robot-start", a.robot_start,
                 "where the robot starts: near (anywhere free within 1.5 m of the pallet's edge, "
                 "on any side) or behind (only on its side away from the first sub-goal)")
      ->check(CLI::IsMember({"near", "behind"}))
      ->default_val(a.robot_start);
  app.add_flag("--quiet", a.quiet, "no progress output");
  app.add_option("--world", a.world_path,
                 "the robot and the object, a JSON world file (docs/world.md; default: the "
                 "TurtleBot3 waffle and the 1.2 x 0.8 m pallet)");
}

int transport_merge_main(int argc, char** argv) {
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

}  // namespace tsd::apps
