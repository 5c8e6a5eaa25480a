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
#include "tsd/viewer/run_scenes.hpp"
#include "tsdtransport_cli.hpp"

using namespace tsd;

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "merge")
    return tsd::apps::transport_merge_main(argc - 1, argv + 1);
  const std::string program = "tsdtransport";
  CLI::App app{
      "Pushes the pallet through a map via its planned sub-goals (Algorithm 5), over seeded "
      "trials.\n'tsdtransport merge F... [--json F]' joins the --json outputs of --shard runs "
      "into the summary one run gives."};
  tsd::apps::add_version_flag(app, program);
  tsd::apps::TransportArgs a;
  tsd::apps::add_transport_flags(app, a);

  return tsd::apps::run_main(program, app, argc, argv, [&]() {
    if (a.model_opt->count() == 0 && a.policy_opt->count() == 0 && a.plan_only.empty()) {
      throw Error(ErrorKind::kUsage, "", "give --model DIR or --policy scripted");
    }
    if (a.act_epsilon >= 0 && a.model_opt->count() == 0) {
      throw Error(ErrorKind::kUsage, "--act-epsilon", "goes with --model");
    }
    const transport::Shard shard = transport::parse_shard(a.shard_text);
    const viewer::TrialPick pick = viewer::parse_trial_pick(a.html_trials);
    viewer::check_listed(pick, a.trials, shard.index, shard.count);
    const bool leg_steps_given = a.leg_steps_opt->count() > 0;
    a.config.recovery = !a.no_recovery;
    a.config.validate();  // before the model is read and the route planned
    a.plan_config.method = planning::method_named(a.method);
    a.plan_config.validate();
    planning::Endpoints ends;
    if (!a.start_text.empty()) ends.start = tsd::apps::parse_point(a.start_text, "--start");
    if (!a.goal_text.empty()) ends.goal = tsd::apps::parse_point(a.goal_text, "--goal");

    const sim::SimConfig world =
        a.world_path.empty() ? sim::SimConfig{} : sim::read_world_file(a.world_path);
    // The policy first: a bad model is reported before any planning.
    sim::PolicyFactory policy;
    transport::RunInfo info;
    training::GoalHeadings headed;  // of a model of goal headings (tsdtrain --goal-heading)
    if (a.model_opt->count() > 0) {
      if (!std::filesystem::exists(a.model_dir)) {
        throw Error(ErrorKind::kNoInput, a.model_dir, "no such model directory");
      }
      policy = training::model_policy(a.model_dir, tsd::apps::act_epsilon_override(a.act_epsilon));
      if (auto w = training::world_warning(a.model_dir, world))
        std::cerr << program << ": " << *w << '\n';
      info.act_epsilon =
          a.act_epsilon >= 0 ? a.act_epsilon : training::model_act_epsilon(a.model_dir);
      info.sle_m = training::model_sle(a.model_dir);
      headed = training::model_goal_headings(a.model_dir);
      info.policy = a.model_dir;
      transport::check_model_reach(a.model_dir, info.sle_m, a.config, a.plan_config.lmax_m,
                                   a.end_to_end);
    } else {
      policy = sim::scripted_policy();
      info.policy = "scripted";
    }

    a.read.start = ends.start;
    a.read.goal = ends.goal;
    const geometry::Map map = tsd::apps::read_map(program, a.map_path, a.read, a.quiet);
    a.plan_config.object_length_m = world.pallet_length_m;  // --method footprint plans for it
    a.plan_config.object_width_m = world.pallet_width_m;
    if (!a.quiet) {
      tsd::apps::print_warning(
          program, planning::clearance_warning(a.plan_config.clearance_m, world.pallet_length_m,
                                               world.pallet_width_m));
    }
    if (a.end_to_end) {
      transport::make_end_to_end(a.plan_config, a.config, leg_steps_given,
                                 training::kEndToEndSteps);
    }
    transport::RunRoute run = tsd::apps::naming_file(a.map_path, [&] {
      return transport::plan_run_route(
          map, a.plan_config, ends,
          a.plan_config.method == planning::Method::kPaper && a.method_opt->count() == 0);
    });
    // A note, not an error: the default falls back by design.
    if (const auto note = transport::fallback_note(run); note && !a.quiet) {
      std::cerr << program << ": " << a.map_path << ": note: " << *note << '\n';
    }
    if (!run.plan.ok()) {
      tsd::apps::print_error(program, a.map_path, run.plan.error_line());
      return 1;
    }
    if (run.fell_back) a.method = "auto";
    const planning::Route& route = run.plan.route;
    if (!a.plan_only.empty()) {
      write_files_atomic({{a.plan_only, planning::route_to_geojson(route)}});
      return 0;
    }
    transport::TransportTask task = transport::task_along(map, run, world, a.end_to_end);
    headed.apply(task.env, 0.0);  // the route's headings, none drawn
    task.env.robot_behind = a.robot_start == "behind";

    transport::describe_run(info, a.map_path, run, a.method, a.config, a.trials, shard,
                            a.end_to_end);
    info.robot_start = a.robot_start;
    const bool draw = !a.svg_path.empty();
    const bool every_pose = !a.trajectories_path.empty();
    // The drawing shows the first ten trials of this shard.
    const std::size_t draw_limit = shard.index + 10 * shard.count;
    const transport::TransportSummary summary = transport::run_trials(
        task, policy, a.config, a.trials, a.seed, a.threads, shard,
        [&](std::size_t t) { return every_pose || (draw && t < draw_limit); },
        tsd::apps::progress_line("trials", a.quiet));

    const std::vector<OutputFile> outputs = tsd::apps::transport_outputs(
        a, task, policy, summary, info, pick, tsd::apps::command_line(program, argc, argv));
    write_files_atomic(outputs);
    if (!a.quiet) {
      std::cerr << fmt::format(
          "{}: {} successes, {} recoveries, {} control steps in {:.2f} s{}\n", a.map_path,
          format_successes(summary.successes, summary.trials), summary.recoveries,
          summary.control_steps, summary.wall_s,
          summary.motionless_failures > 0
              ? fmt::format("; {} failed trial{} ended motionless", summary.motionless_failures,
                            summary.motionless_failures == 1 ? "" : "s")
              : std::string());
    }
    return 0;
  });
}
