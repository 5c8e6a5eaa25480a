#include "tsdtrain_cli.hpp"

#include "app_common.hpp"
#include "tsd/core/error.hpp"
#include "tsd/sim/sim_config.hpp"

namespace tsd::apps {

void add_train_flags(CLI::App& app, TrainArgs& a) {
  app.add_option("--sle", a.sle, "side of the square SLE, m (with --eval: the model's own)")
      ->check(CLI::Range(3.0, 100.0));
  app.add_option("--out", a.out_dir, "the model directory to write");
  a.preset_opt = app.add_option("--preset", a.preset,
                                "paper (Table 2), fast (ours, learns from the scripted pusher's "
                                "demonstrations), rl (ours, reinforcement learning alone) or "
                                "imitate (ours: imitates the scripted pusher, no reward; needs "
                                "--goal-heading F --axis-always)")
                     ->check(CLI::IsMember({"paper", "fast", "rl", "imitate"}))
                     ->capture_default_str();
  app.add_option("--goal-chain", a.goal_chain,
                 "goals per SLE episode: each reached goal is followed by another 1-2 m on, "
                 "turned by up to 90 degrees, as sub-goals follow in transport (1: the paper)")
      ->check(CLI::Range(1, 100));
  app.add_option("--goal-heading", a.goal_heading,
                 "ours: the share of goals given a heading the pallet's long axis must reach; "
                 "the model also observes the pallet's axis and the goal's heading (a model "
                 "beside the paper's, for routes through doors; 0: the paper's observation). "
                 "With --eval: the share of episodes with a heading (default: the model's)")
      ->check(CLI::Range(0.0, 1.0));
  a.spread_opt = app.add_option("--heading-spread", a.heading_spread,
                                "ours, with --goal-heading: a goal's heading is its leg's "
                                "direction turned by up to this either way, rad (1.5708: any)")
                     ->check(CLI::Range(0.0, 1.5708))
                     ->capture_default_str();
  app.add_flag("--axis-always", a.axis_always,
               "ours, with --goal-heading: the model observes the pallet's axis for a goal "
               "without a heading too (as the imitate preset's expert reads it)");
  app.add_flag("--observe-route", a.observe_route,
               "ours, with --preset imitate: the model also observes the sub-goal after the "
               "goal, the route's next turn and 8 range readings to the walls from the "
               "pallet's centre (what the scripted pusher is told in transport)");
  a.start_gap_opt =
      app.add_option("--start-gap", a.start_gap,
                     "least gap between the pallet and the walls at an episode's start, m "
                     "(0.05: every start, as tsdsim --start-gap)")
          ->default_val(a.start_gap)
          ->check(CLI::Range(0.05, 10.0));
  a.fraction_opt = tsd::apps::add_course_flags(app, a.courses, a.course_fraction);
  app.add_option("--course-method", a.course_method,
                 "ours, with --courses: the courses' routes by the paper's method (2 m legs), or "
                 "planned for the pallet's rectangle with headings (footprint: tsdtransport "
                 "--method footprint's 4 m legs)")
      ->check(CLI::IsMember({"paper", "footprint"}))
      ->capture_default_str();
  app.add_option("--course-width", a.course_width,
                 "ours, with --courses: MIN,MAX, the corridors' width drawn between, m "
                 "(default 2.5,4)");
  app.add_option("--course-turn", a.course_turn,
                 "ours, with --courses: the most a corridor's leg turns from the one before, "
                 "either way, degrees (default 110)")
      ->check(CLI::Range(0.0, 180.0));
  app.add_flag("--course-right-angles", a.course_right_angles,
               "ours, with --courses: every turn of a corridor a right angle, as in a building");
  app.add_option("--course-rooms", a.course_rooms,
                 "ours, with --courses: the share of courses that are rows of 2-3 rooms of 4-8 m "
                 "joined by doors of 1.0-1.3 m instead of corridors")
      ->check(CLI::Range(0.0, 1.0));
  app.add_flag("--in-transport", a.in_transport,
               "ours, with --preset imitate --courses N: the expert's episodes are whole "
               "tsdtransport runs through the courses along routes planned for the pallet's "
               "rectangle, recoveries included (not SLE or course episodes)");
  app.add_option("--course-chain", a.course_chain,
                 "ours, with --courses: sub-goals of a course's route per episode (default: "
                 "--goal-chain's)")
      ->check(CLI::Range(1, 100));
  app.add_option("--init", a.init_model,
                 "ours: start from this model directory's network instead of at random (its "
                 "layers must be the preset's)");
  app.add_option("--set", a.overrides,
                 "NAME=VALUE: change one training field of the preset (names as model.json's "
                 "\"config\"); repeatable");
  tsd::apps::add_seed_flag(app, a.seed);
  app.add_option("--threads", a.threads,
                 "threads for the learner, demonstrations and measurements, or for --eval's "
                 "episodes (results never depend on it)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  app.add_option("--resume", a.resume, "continue from a checkpoint directory");
  app.add_option("--eval", a.eval_dir, "evaluate this model directory instead of training");
  app.add_option("--trials", a.trials, "episodes for --eval")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  app.add_flag("--json", a.json, "print the summary JSON on stdout");
  app.add_flag("--quiet", a.quiet, "no progress output");
  app.add_option("--map", a.map_path, "a map, for --end-to-end");
  app.add_option("--max-units", a.max_units,
                 "train at most this many units (default: the preset's)")
      ->check(CLI::Range(1, 100000));
  app.add_flag("--end-to-end", a.end_to_end,
               "train directly in a map towards its goal (the paper's Table 4)");
  tsd::apps::add_act_epsilon_flag(app, a.act_epsilon);
  app.add_option("--world", a.world_path,
                 "the robot and the object, a JSON world file (docs/world.md; default: the "
                 "TurtleBot3 waffle and the 1.2 x 0.8 m pallet), recorded in model.json");
}

void check_train_flags(const TrainArgs& a) {
  if (!a.resume.empty() &&
      (a.sle > 0 || !a.out_dir.empty() || !a.map_path.empty() || a.end_to_end ||
       !a.eval_dir.empty() || !a.world_path.empty() || !a.overrides.empty() || a.goal_chain != 1 ||
       a.goal_heading != 0 || a.axis_always || a.observe_route || a.spread_opt->count() > 0 ||
       a.courses != 0 || a.course_method != "paper" || !a.course_width.empty() ||
       a.course_chain > 0 || a.course_turn >= 0 || a.in_transport || a.course_right_angles ||
       a.course_rooms > 0 || a.fraction_opt->count() > 0 || a.start_gap_opt->count() > 0 ||
       !a.init_model.empty() || a.preset_opt->count() > 0 || a.max_units > 0)) {
    throw Error(ErrorKind::kUsage, "--resume",
                "continues the run recorded in DIR/checkpoint.json: give no --sle, --out, "
                "--map, --world, --preset, --max-units, --set, --goal-chain, --goal-heading, "
                "--axis-always, --observe-route, --heading-spread, --start-gap, --courses, "
                "--course-method, --course-width, --course-turn, --course-right-angles, "
                "--course-rooms, --course-chain, --in-transport, --init or --eval with it");
  }
  if (a.resume.empty() && a.end_to_end != !a.map_path.empty()) {
    throw Error(ErrorKind::kUsage, "--end-to-end", "goes with --map MAP, and --map with it");
  }
  if (a.end_to_end && a.goal_chain != 1) {
    throw Error(ErrorKind::kUsage, "--goal-chain", "is for the SLE, not --end-to-end");
  }
  if (a.preset == "imitate" && !a.init_model.empty()) {
    throw Error(ErrorKind::kUsage, "--init",
                "training by imitation (dagger) runs in one go from a random network");
  }
  if (a.axis_always && (a.goal_heading == 0 || !a.eval_dir.empty())) {
    throw Error(ErrorKind::kUsage, "--axis-always", "goes with --goal-heading, in training");
  }
  if (a.preset == "imitate" && a.resume.empty() && !a.axis_always) {
    throw Error(ErrorKind::kUsage, "--preset imitate",
                "needs --goal-heading F --axis-always: the pusher it imitates reads the "
                "pallet's axis for every goal");
  }
  if (a.spread_opt->count() > 0 && (a.goal_heading == 0 || !a.eval_dir.empty())) {
    throw Error(ErrorKind::kUsage, "--heading-spread", "goes with --goal-heading, in training");
  }
  if (a.end_to_end && a.goal_heading != 0) {
    throw Error(ErrorKind::kUsage, "--goal-heading", "is for the SLE, not --end-to-end");
  }
  if (a.end_to_end && a.start_gap_opt->count() > 0) {
    throw Error(ErrorKind::kUsage, "--start-gap", "is for the SLE, not --end-to-end");
  }
  if (a.end_to_end && a.courses != 0) {
    throw Error(ErrorKind::kUsage, "--courses", "trains beside the SLE, not --end-to-end");
  }
  if (a.fraction_opt->count() > 0 && a.courses == 0) {
    throw Error(ErrorKind::kUsage, "--course-fraction", "goes with --courses N");
  }
  if ((a.course_method != "paper" || !a.course_width.empty() || a.course_chain > 0 ||
       a.course_turn >= 0 || a.course_right_angles || a.course_rooms > 0) &&
      (a.courses == 0 || !a.eval_dir.empty())) {
    throw Error(ErrorKind::kUsage,
                a.course_method != "paper" ? "--course-method"
                : !a.course_width.empty()  ? "--course-width"
                : a.course_chain > 0       ? "--course-chain"
                : a.course_turn >= 0       ? "--course-turn"
                : a.course_right_angles    ? "--course-right-angles"
                                           : "--course-rooms",
                "goes with --courses N, in training");
  }
  if (a.in_transport && (a.preset != "imitate" || a.courses == 0 ||
                         a.course_method != "footprint" || !a.eval_dir.empty())) {
    throw Error(ErrorKind::kUsage, "--in-transport",
                "goes with --preset imitate --courses N --course-method footprint, in training "
                "(its runs are along the routes planned for the pallet through the courses)");
  }
  if (a.in_transport && (a.fraction_opt->count() > 0 || a.course_chain > 0 || a.goal_chain != 1 ||
                         a.start_gap_opt->count() > 0)) {
    throw Error(ErrorKind::kUsage, "--in-transport",
                "runs whole routes as tsdtransport does: no --course-fraction, --course-chain, "
                "--goal-chain or --start-gap with it");
  }
  if (a.course_right_angles && a.course_turn >= 0) {
    throw Error(ErrorKind::kUsage, "--course-turn",
                "every turn is a right angle with --course-right-angles: not both");
  }
  if (a.observe_route && (a.preset != "imitate" || !a.eval_dir.empty())) {
    throw Error(ErrorKind::kUsage, "--observe-route",
                "goes with --preset imitate --goal-heading F --axis-always, in training (the "
                "route ahead is what the pusher it imitates is told)");
  }
  if (a.end_to_end && (a.sle > 0 || !a.eval_dir.empty())) {
    throw Error(ErrorKind::kUsage, "--end-to-end",
                "trains in a map: no --sle; evaluate with tsdtransport --end-to-end");
  }
  if (!a.eval_dir.empty() &&
      (!a.overrides.empty() || a.preset_opt->count() > 0 || !a.init_model.empty())) {
    throw Error(ErrorKind::kUsage, "--eval",
                "evaluates a model as it is: --set, --preset and --init are for training");
  }
  if (a.act_epsilon >= 0 && a.eval_dir.empty()) {
    throw Error(ErrorKind::kUsage, "--act-epsilon",
                "goes with --eval (training acts as its preset says)");
  }
}

}  // namespace tsd::apps
