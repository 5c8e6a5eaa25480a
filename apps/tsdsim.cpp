// tsdsim: runs seeded episodes of the pushing simulation with a policy (CONTRACTS.md).

#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "app_common.hpp"
#include "tsd/core/atomic_file.hpp"
#include "tsd/core/error.hpp"
#include "tsd/core/rate.hpp"
#include "tsd/geometry/map_io.hpp"
#include "tsd/sim/rollout.hpp"
#include "tsd/sim/world_file.hpp"
#include "tsd/training/sle_training.hpp"
#include "tsd/viewer/run_scenes.hpp"

int main(int argc, char** argv) {
  using namespace tsd;
  const std::string program = "tsdsim";
  CLI::App app{"Runs pushing episodes in the Box2D simulator and summarises them."};
  tsd::apps::add_version_flag(app, program);
  double sle = 0;
  std::string map_path;
  std::string policy_name;
  std::size_t episodes = 0;
  std::uint64_t seed = 1;
  bool json = false;
  bool quiet = false;
  std::string svg_path, html_path, html_trials = "auto";
  auto* sle_opt = app.add_option("--sle", sle, "side of the square SLE, m (goal at its centre)")
                      ->check(CLI::Range(3.0, 100.0));
  auto* map_opt = app.add_option(
      "--map", map_path,
      "a map (WKT, or a map_server map.yaml): the pallet starts at its start, the goal is its "
      "goal");
  sle_opt->excludes(map_opt);
  app.add_option("--policy", policy_name, "random, scripted, or a model directory")->required();
  app.add_option("--trials,--episodes", episodes, "number of episodes (--episodes: the same)")
      ->required()
      ->check(CLI::Range(1, 1000000));
  tsd::apps::add_seed_flag(app, seed);
  app.add_flag("--json", json, "print the summary JSON on stdout");
  app.add_option("--svg", svg_path, "draw the trajectories here");
  tsd::apps::add_html_flags(app, html_path, &html_trials);
  app.add_flag("--quiet", quiet, "no progress output");
  int threads = 1;
  app.add_option("--threads", threads, "episodes on this many threads (results never depend on it)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  std::string world_path;
  app.add_option("--world", world_path,
                 "the robot and the object, a JSON world file (docs/world.md; default: the "
                 "TurtleBot3 waffle and the 1.2 x 0.8 m pallet)");
  double act_epsilon = -1;
  tsd::apps::add_act_epsilon_flag(app, act_epsilon);
  sim::EnvConfig config;
  app.add_option("--start-gap", config.pallet_wall_gap_m,
                 "least gap between the pallet and the walls at the start, m (0.05: every start)")
      ->default_val(config.pallet_wall_gap_m)
      ->check(CLI::Range(0.0, 10.0));

  app.add_option("--goal-chain", config.goal_chain,
                 "goals per SLE episode, as tsdtrain --goal-chain (1: the paper)")
      ->check(CLI::Range(1, 100));
  int courses = 0;
  CLI::Option* fraction_opt = tsd::apps::add_course_flags(app, courses, config.course_fraction);

  return tsd::apps::run_main(program, app, argc, argv, [&]() {
    if (sle_opt->count() == 0 && map_opt->count() == 0) {
      throw Error(ErrorKind::kUsage, "", "give --sle L or --map MAP");
    }
    if ((courses > 0 || config.goal_chain != 1) && sle_opt->count() == 0) {
      throw Error(ErrorKind::kUsage, courses > 0 ? "--courses" : "--goal-chain",
                  "goes with --sle (a map has its own goal)");
    }
    if (fraction_opt->count() > 0 && courses == 0) {
      throw Error(ErrorKind::kUsage, "--course-fraction", "goes with --courses N");
    }
    if (courses > 0 && !svg_path.empty()) {
      throw Error(ErrorKind::kUsage, "--svg", "draws one arena: not with --courses");
    }
    if ((courses > 0 || config.goal_chain != 1) && !html_path.empty()) {
      throw Error(ErrorKind::kUsage, "--html",
                  "shows one arena and one goal: not with --courses or --goal-chain");
    }
    if (!world_path.empty()) config.sim = sim::read_world_file(world_path);
    sim::PolicyFactory policy;
    if (act_epsilon >= 0 && (policy_name == "random" || policy_name == "scripted")) {
      throw Error(ErrorKind::kUsage, "--act-epsilon", "goes with a model policy");
    }
    if (policy_name == "random") {
      policy = sim::random_policy();
    } else if (policy_name == "scripted") {
      policy = sim::scripted_policy();
    } else if (!std::filesystem::exists(policy_name)) {
      throw Error(ErrorKind::kNoInput, policy_name,
                  "no such model directory (policies: random, scripted, or a model)");
    } else {
      policy = training::model_policy(policy_name, tsd::apps::act_epsilon_override(act_epsilon));
      // A model of goal headings observes them, on the share of goals it was trained with.
      const training::GoalHeadings headed = training::model_goal_headings(policy_name);
      headed.apply(config, headed.fraction);
      if (auto w = training::world_warning(policy_name, config.sim)) {
        std::cerr << program << ": " << *w << '\n';
      }
    }
    std::unique_ptr<sim::PushEnv> env;
    std::string where;
    if (sle_opt->count() > 0) {
      env = sim::PushEnv::sle(sle, config);
      where = fmt::format("{:g} m SLE", sle);
      env->set_courses(training::default_courses(courses, seed));
      if (courses > 0) where += fmt::format(" and {} courses", courses);
    } else {
      const geometry::Map map = geometry::read_map_file(map_path);
      env =
          sim::PushEnv::on_map(geometry::start_part(map, map_path), *map.start, *map.goal, config);
      where = map_path;
    }
    const viewer::TrialPick pick = viewer::parse_trial_pick(html_trials);
    viewer::check_listed(pick, episodes);
    const sim::RolloutSummary summary =
        sim::run_episodes(*env, policy, episodes, seed, !svg_path.empty(), threads,
                          tsd::apps::progress_line("episodes", quiet));
    std::vector<OutputFile> outputs;
    if (!svg_path.empty()) {
      const std::string title =
          fmt::format("{}: {} policy, {} episodes, {}/{} successes", where, policy_name, episodes,
                      summary.successes, summary.trials);
      outputs.emplace_back(svg_path, sim::trajectories_svg(*env, summary, title));
    }
    if (!html_path.empty()) {
      std::vector<std::string> lines = viewer::tally_lines(summary);
      lines.insert(lines.begin(), fmt::format("{}, {} policy", where, policy_name));
      outputs.emplace_back(html_path, viewer::page_html(viewer::sim_scene(
                                          *env, policy, summary, pick,
                                          {fmt::format("{}: {} policy", where, policy_name),
                                           tsd::apps::command_line(program, argc, argv), lines})));
    }
    if (json) outputs.emplace_back("-", sim::summary_json(summary) + "\n");
    write_files_atomic(outputs);
    if (!quiet && !json) {
      std::cerr << fmt::format("{}: {} policy: {} successes, {} control steps in {:.2f} s\n", where,
                               policy_name, format_successes(summary.successes, summary.trials),
                               summary.control_steps, summary.wall_s);
    }
    return 0;
  });
}
