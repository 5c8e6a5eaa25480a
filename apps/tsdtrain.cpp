// tsdtrain: trains the pushing primitive in the SLE (Algorithm 1) and writes a model directory,
// or evaluates one (CONTRACTS.md).

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <iostream>

#include "app_common.hpp"
#include "train_progress.hpp"
#include "tsd/core/error.hpp"
#include "tsd/core/rate.hpp"
#include "tsd/geometry/map_io.hpp"
#include "tsd/sim/rollout.hpp"
#include "tsd/sim/world_file.hpp"
#include "tsd/training/sle_training.hpp"

int main(int argc, char** argv) {
  using namespace tsd;
  const std::string program = "tsdtrain";
  CLI::App app{
      "Trains the DQN pushing primitive in the standard learning environment, or evaluates a "
      "model."};
  tsd::apps::add_version_flag(app, program);
  double sle = 0;
  std::string out_dir;
  std::string preset = "fast";
  std::uint64_t seed = 1;
  int threads = 1;
  std::string resume;
  std::string eval_dir;
  std::size_t trials = 100;
  bool json = false;
  bool quiet = false;
  std::string map_path;
  bool end_to_end = false;
  int max_units = 0;
  app.add_option("--sle", sle, "side of the square SLE, m (with --eval: the model's own)")
      ->check(CLI::Range(3.0, 100.0));
  app.add_option("--out", out_dir, "the model directory to write");
  auto* preset_opt =
      app.add_option("--preset", preset,
                     "paper (Table 2), fast (ours, learns from the scripted pusher's "
                     "demonstrations) or rl (ours, reinforcement learning alone)")
          ->check(CLI::IsMember({"paper", "fast", "rl"}))
          ->capture_default_str();
  int goal_chain = 1;
  app.add_option("--goal-chain", goal_chain,
                 "goals per SLE episode: each reached goal is followed by another 1-2 m on, "
                 "turned by up to 90 degrees, as sub-goals follow in transport (1: the paper)")
      ->check(CLI::Range(1, 100));
  double start_gap = sim::EnvConfig{}.pallet_wall_gap_m;
  auto* start_gap_opt =
      app.add_option("--start-gap", start_gap,
                     "least gap between the pallet and the walls at an episode's start, m "
                     "(0.05: every start, as tsdsim --start-gap)")
          ->default_val(start_gap)
          ->check(CLI::Range(0.05, 10.0));
  int courses = 0;
  double course_fraction = sim::EnvConfig{}.course_fraction;
  CLI::Option* fraction_opt = tsd::apps::add_course_flags(app, courses, course_fraction);
  std::string init_model;
  app.add_option("--init", init_model,
                 "ours: start from this model directory's network instead of at random (its "
                 "layers must be the preset's)");
  std::vector<std::string> overrides;
  app.add_option("--set", overrides,
                 "NAME=VALUE: change one training field of the preset (names as model.json's "
                 "\"config\"); repeatable");
  tsd::apps::add_seed_flag(app, seed);
  app.add_option("--threads", threads,
                 "threads for the learner, demonstrations and measurements, or for --eval's "
                 "episodes (results never depend on it)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  app.add_option("--resume", resume, "continue from a checkpoint directory");
  app.add_option("--eval", eval_dir, "evaluate this model directory instead of training");
  app.add_option("--trials", trials, "episodes for --eval")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  app.add_flag("--json", json, "print the summary JSON on stdout");
  app.add_flag("--quiet", quiet, "no progress output");
  app.add_option("--map", map_path, "a map, for --end-to-end");
  app.add_option("--max-units", max_units, "train at most this many units (default: the preset's)")
      ->check(CLI::Range(1, 100000));
  app.add_flag("--end-to-end", end_to_end,
               "train directly in a map towards its goal (the paper's Table 4)");
  double act_epsilon = -1;
  tsd::apps::add_act_epsilon_flag(app, act_epsilon);
  std::string world_path;
  app.add_option("--world", world_path,
                 "the robot and the object, a JSON world file (docs/world.md; default: the "
                 "TurtleBot3 waffle and the 1.2 x 0.8 m pallet), recorded in model.json");

  return tsd::apps::run_main(program, app, argc, argv, [&]() {
    std::string command;
    for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
    if (!resume.empty() &&
        (sle > 0 || !out_dir.empty() || !map_path.empty() || end_to_end || !eval_dir.empty() ||
         !world_path.empty() || !overrides.empty() || goal_chain != 1 || courses != 0 ||
         fraction_opt->count() > 0 || start_gap_opt->count() > 0 || !init_model.empty() ||
         preset_opt->count() > 0 || max_units > 0)) {
      throw Error(ErrorKind::kUsage, "--resume",
                  "continues the run recorded in DIR/checkpoint.json: give no --sle, --out, "
                  "--map, --world, --preset, --max-units, --set, --goal-chain, --start-gap, "
                  "--courses, --init or --eval with it");
    }
    const sim::SimConfig world =
        world_path.empty() ? sim::SimConfig{} : sim::read_world_file(world_path);
    if (resume.empty() && end_to_end != !map_path.empty()) {
      throw Error(ErrorKind::kUsage, "--end-to-end", "goes with --map MAP, and --map with it");
    }
    if (end_to_end && goal_chain != 1) {
      throw Error(ErrorKind::kUsage, "--goal-chain", "is for the SLE, not --end-to-end");
    }
    if (end_to_end && start_gap_opt->count() > 0) {
      throw Error(ErrorKind::kUsage, "--start-gap", "is for the SLE, not --end-to-end");
    }
    if (end_to_end && courses != 0) {
      throw Error(ErrorKind::kUsage, "--courses", "trains beside the SLE, not --end-to-end");
    }
    if (fraction_opt->count() > 0 && courses == 0) {
      throw Error(ErrorKind::kUsage, "--course-fraction", "goes with --courses N");
    }
    if (end_to_end && (sle > 0 || !eval_dir.empty())) {
      throw Error(ErrorKind::kUsage, "--end-to-end",
                  "trains in a map: no --sle; evaluate with tsdtransport --end-to-end");
    }
    if (!eval_dir.empty()) {
      // The model's own SLE unless --sle says otherwise; a larger one than it learned in is
      // refused (it never saw such distances), a smaller one is allowed.
      const double learned = training::model_sle(eval_dir);
      if (sle <= 0) sle = learned;
      if (learned > 0 && sle > learned + 1e-9) {
        throw Error(ErrorKind::kUsage, "--sle",
                    fmt::format("{:g} m is larger than the {:g} m SLE {} was trained in", sle,
                                learned, eval_dir));
      }
    }
    if (sle <= 0 && !end_to_end && resume.empty()) {
      throw Error(ErrorKind::kUsage, "--sle", "give the SLE side in metres");
    }
    if (!eval_dir.empty() &&
        (!overrides.empty() || preset_opt->count() > 0 || !init_model.empty())) {
      throw Error(ErrorKind::kUsage, "--eval",
                  "evaluates a model as it is: --set, --preset and --init are for training");
    }
    if (act_epsilon >= 0 && eval_dir.empty()) {
      throw Error(ErrorKind::kUsage, "--act-epsilon",
                  "goes with --eval (training acts as its preset says)");
    }
    if (!eval_dir.empty()) {
      sim::EnvConfig env_config;
      env_config.sim = world;
      // Episodes as a course run trains on: chains of goals, and courses of their own (drawn
      // from --seed, so not those of training unless the seed is the same).
      env_config.goal_chain = goal_chain;
      env_config.course_fraction = course_fraction;
      env_config.pallet_wall_gap_m = start_gap;
      auto env = sim::PushEnv::sle(sle, env_config);
      env->set_courses(training::default_courses(courses, seed));
      if (auto w = training::world_warning(eval_dir, world))
        std::cerr << program << ": " << *w << '\n';
      const sim::RolloutSummary s = sim::run_episodes(
          *env, training::model_policy(eval_dir, tsd::apps::act_epsilon_override(act_epsilon)),
          trials, seed, false, threads, tsd::apps::progress_line("episodes", quiet));
      if (json) std::cout << sim::summary_json(s) << '\n';
      if (!quiet && !json) {
        std::cerr << fmt::format("{}: {} successes in the {:g} m SLE{}\n", eval_dir,
                                 format_successes(s.successes, s.trials), sle,
                                 courses > 0 ? fmt::format(" and {} courses", courses) : "");
      }
      return 0;
    }
    if (out_dir.empty() && resume.empty()) {
      throw Error(ErrorKind::kUsage, "--out", "give the model directory to write");
    }
    training::SleTrainingRequest req;
    req.sle_m = sle;
    req.preset = preset;
    req.seed = seed;
    req.out_dir = out_dir;
    req.max_units = max_units;
    req.overrides = overrides;
    req.goal_chain = goal_chain;
    req.start_gap_m = start_gap;
    req.courses.count = courses;
    req.course_fraction = course_fraction;
    req.init_model = init_model;
    req.command = command;
    req.threads = threads;
    req.world = world;
    const auto progress = tsd::apps::train_progress(quiet);
    if (!quiet && resume.empty()) {
      const std::vector<std::string> changes = training::config_changes(req);
      std::cerr << fmt::format("tsdtrain: preset {}{}{}; every field in model.json's \"config\"\n",
                               preset,
                               changes.empty() ? "" : ", changed: ", fmt::join(changes, ", "));
    }
    training::SleTrainingOutcome out;
    if (!resume.empty()) {
      out = training::resume_training(resume, command, threads, progress);
      out_dir = resume;
    } else if (end_to_end) {
      const geometry::Map map = geometry::read_map_file(map_path);
      out = training::train_end_to_end(
          req,
          training::EndToEndTask{map_path, geometry::start_part(map, map_path), *map.start,
                                 *map.goal},
          progress);
    } else {
      out = training::train_in_sle(req, progress);
    }
    if (!quiet && ::isatty(2)) std::cerr << "\r\x1b[K";  // the progress line goes
    if (!quiet) {
      // A course run measures, and evaluates, on the SLE and its courses together.
      std::cerr << fmt::format("{}: best unit {} ({:.2f}); fresh evaluation {}/{}{}; {:.0f} s\n",
                               out_dir, out.result.best_unit, out.result.best_success,
                               out.evaluation.successes, out.evaluation.trials,
                               courses > 0 ? " (SLE and courses)" : "", out.train_s);
    }
    if (json) std::cout << sim::summary_json(out.evaluation) << '\n';
    return 0;
  });
}
