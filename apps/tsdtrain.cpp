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
#include "tsdtrain_cli.hpp"

int main(int argc, char** argv) {
  using namespace tsd;
  const std::string program = "tsdtrain";
  CLI::App app{
      "Trains the DQN pushing primitive in the standard learning environment, or evaluates a "
      "model."};
  tsd::apps::add_version_flag(app, program);
  tsd::apps::TrainArgs a;
  tsd::apps::add_train_flags(app, a);

  return tsd::apps::run_main(program, app, argc, argv, [&]() {
    std::string command;
    for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
    tsd::apps::check_train_flags(a);
    const sim::SimConfig world =
        a.world_path.empty() ? sim::SimConfig{} : sim::read_world_file(a.world_path);
    if (!a.eval_dir.empty()) {
      // The model's own SLE unless --sle says otherwise; a larger one than it learned in is
      // refused (it never saw such distances), a smaller one is allowed.
      const double learned = training::model_sle(a.eval_dir);
      if (a.sle <= 0) a.sle = learned;
      if (learned > 0 && a.sle > learned + 1e-9) {
        throw Error(ErrorKind::kUsage, "--sle",
                    fmt::format("{:g} m is larger than the {:g} m SLE {} was trained in", a.sle,
                                learned, a.eval_dir));
      }
    }
    if (a.sle <= 0 && !a.end_to_end && a.resume.empty()) {
      throw Error(ErrorKind::kUsage, "--sle", "give the SLE side in metres");
    }
    if (!a.eval_dir.empty()) {
      sim::EnvConfig env_config;
      env_config.sim = world;
      // Episodes as a course run trains on: chains of goals, and courses of their own (drawn
      // from --seed, so not those of training unless the seed is the same).
      env_config.goal_chain = a.goal_chain;
      env_config.course_fraction = a.course_fraction;
      env_config.pallet_wall_gap_m = a.start_gap;
      // A model of goal headings observes them, on the share of goals it was trained with
      // unless --goal-heading says otherwise.
      const training::GoalHeadings headed = training::model_goal_headings(a.eval_dir);
      if (headed.fraction == 0 && a.goal_heading > 0) {
        throw Error(ErrorKind::kUsage, "--goal-heading",
                    a.eval_dir + " observes no goal heading (trained without --goal-heading)");
      }
      headed.apply(env_config, a.goal_heading == 0 ? headed.fraction : a.goal_heading);
      auto env = sim::PushEnv::sle(a.sle, env_config);
      env->set_courses(training::default_courses(a.courses, a.seed));
      if (auto w = training::world_warning(a.eval_dir, world))
        std::cerr << program << ": " << *w << '\n';
      const sim::RolloutSummary s = sim::run_episodes(
          *env, training::model_policy(a.eval_dir, tsd::apps::act_epsilon_override(a.act_epsilon)),
          a.trials, a.seed, false, a.threads, tsd::apps::progress_line("episodes", a.quiet));
      if (a.json) std::cout << sim::summary_json(s) << '\n';
      if (!a.quiet && !a.json) {
        std::cerr << fmt::format("{}: {} successes in the {:g} m SLE{}\n", a.eval_dir,
                                 format_successes(s.successes, s.trials), a.sle,
                                 a.courses > 0 ? fmt::format(" and {} courses", a.courses) : "");
      }
      return 0;
    }
    if (a.out_dir.empty() && a.resume.empty()) {
      throw Error(ErrorKind::kUsage, "--out", "give the model directory to write");
    }
    training::SleTrainingRequest req;
    req.sle_m = a.sle;
    req.preset = a.preset;
    req.seed = a.seed;
    req.out_dir = a.out_dir;
    req.max_units = a.max_units;
    req.overrides = a.overrides;
    req.goal_chain = a.goal_chain;
    req.goal_heading = a.goal_heading;
    req.goal_heading_spread_rad = a.heading_spread;
    req.axis_always = a.axis_always;
    req.start_gap_m = a.start_gap;
    req.courses.count = a.courses;
    req.course_fraction = a.course_fraction;
    req.observe_route = a.observe_route;
    req.course_chain = a.course_chain;
    req.in_transport = a.in_transport;
    req.courses.right_angles = a.course_right_angles;
    req.courses.rooms_fraction = a.course_rooms;
    if (a.course_turn >= 0) req.courses.max_turn_deg = a.course_turn;
    if (a.course_method == "footprint") {
      req.courses.footprint = true;
      req.courses.lmax_m = 4.0;  // tsdtransport's --lmax
    }
    if (!a.course_width.empty()) {
      const Vec2 w = tsd::apps::parse_point(a.course_width, "--course-width");
      req.courses.min_width_m = w.x;
      req.courses.max_width_m = w.y;
    }
    req.init_model = a.init_model;
    req.command = command;
    req.threads = a.threads;
    req.world = world;
    const auto progress = tsd::apps::train_progress(a.quiet);
    if (!a.quiet && a.resume.empty()) {
      const std::vector<std::string> changes = training::config_changes(req);
      std::cerr << fmt::format("tsdtrain: preset {}{}{}; every field in model.json's \"config\"\n",
                               a.preset,
                               changes.empty() ? "" : ", changed: ", fmt::join(changes, ", "));
    }
    training::SleTrainingOutcome out;
    if (!a.resume.empty()) {
      out = training::resume_training(a.resume, command, a.threads, progress);
      a.out_dir = a.resume;
    } else if (a.end_to_end) {
      const geometry::Map map = geometry::read_map_file(a.map_path);
      out = training::train_end_to_end(
          req,
          training::EndToEndTask{a.map_path, geometry::start_part(map, a.map_path), *map.start,
                                 *map.goal},
          progress);
    } else {
      out = training::train_in_sle(req, progress);
    }
    if (!a.quiet && ::isatty(2)) std::cerr << "\r\x1b[K";  // the progress line goes
    if (!a.quiet) {
      // A course run measures, and evaluates, on the SLE and its courses together.
      std::cerr << fmt::format("{}: best unit {} ({:.2f}); fresh evaluation {}/{}{}; {:.0f} s\n",
                               a.out_dir, out.result.best_unit, out.result.best_success,
                               out.evaluation.successes, out.evaluation.trials,
                               a.courses > 0 ? " (SLE and courses)" : "", out.train_s);
    }
    if (a.json) std::cout << sim::summary_json(out.evaluation) << '\n';
    return 0;
  });
}
