#pragma once
// Training and evaluating the pushing primitive in the SLE: the simulator, the learner and the
// model directory put together (what tsdtrain runs).

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tsd/geometry/map.hpp"
#include "tsd/learning/trainer.hpp"
#include "tsd/sim/rollout.hpp"
#include "tsd/sim/sim_config.hpp"
#include "tsd/training/courses.hpp"

namespace tsd::training {

/// One training run.
struct SleTrainingRequest {
  double sle_m = 6.0;           ///< m
  std::string preset = "fast";  ///< "paper", "fast", "rl" or "imitate"
  std::uint64_t seed = 1;
  std::string out_dir;            ///< the model directory to write
  std::string command;            ///< the command line, recorded in model.json
  int final_eval_episodes = 100;  ///< fresh episodes for the recorded evaluation
  int max_units = 0;              ///< units at most (0: the preset's)
  /// Goals per SLE episode (`tsdtrain --goal-chain`, sim::EnvConfig::goal_chain; 1: the paper).
  int goal_chain = 1;
  /// Ours (`tsdtrain --goal-heading`, sim::EnvConfig::goal_heading_fraction): the share of goals
  /// with a heading; above 0 the model observes headings (sim::MdpConfig::observe_heading).
  double goal_heading = 0.0;
  /// rad, sim::EnvConfig::goal_heading_spread_rad (`tsdtrain --heading-spread`).
  double goal_heading_spread_rad = sim::EnvConfig{}.goal_heading_spread_rad;
  /// Ours (`tsdtrain --axis-always`, with goal_heading above 0): the pallet's axis observed for
  /// goals without a heading too (sim::MdpConfig::observe_axis_always).
  bool axis_always = false;
  /// Ours (`tsdtrain --observe-route`, with --preset imitate): the model also observes the route
  /// ahead and range readings to the walls (sim::MdpConfig::observe_route).
  bool observe_route = false;
  /// m, least gap between the pallet's footprint and the walls at an episode's start
  /// (`tsdtrain --start-gap`, sim::EnvConfig::pallet_wall_gap_m; 0.05 lets the pallet start
  /// against a wall, docs/paper-mapping.md).
  double start_gap_m = sim::EnvConfig{}.pallet_wall_gap_m;
  /// Ours (`tsdtrain --courses N`): training courses beside the SLE, course_fraction of the
  /// episodes run on one (sim::EnvConfig::course_fraction); count 0: the SLE alone (the paper).
  /// The spec's seed is the run's seed.
  CourseSpec courses;
  double course_fraction = 0.5;
  /// Goals per course episode (`tsdtrain --course-chain`, sim::EnvConfig::course_chain; 0: as
  /// goal_chain).
  int course_chain = 0;
  /// Ours (`tsdtrain --in-transport`, with --preset imitate and --courses): the imitation's
  /// episodes are whole transport runs through the courses (imitate_in_transport), not SLE or
  /// course episodes; the final evaluation is a course run's (SLE and course episodes).
  bool in_transport = false;
  /// Ours (`tsdtrain --init DIR`): start from this model's network instead of at random (a
  /// curriculum: the SLE's skill carried on into the courses). Empty: at random (the paper).
  std::string init_model;
  /// Where init_model came from (its command, commit and training, JSON), as model.json's
  /// `init` records it: made from init_model by a fresh run, read from the checkpoint by a
  /// resumed one.
  std::string init_record;
  /// Changes to the preset's fields, "name=value" each (`tsdtrain --set`), applied in order.
  std::vector<std::string> overrides;
  /// Continue from out_dir's checkpoint (written after every unit, removed at the end).
  bool resume = false;
  /// Threads for the learner, the demonstrations and the measurements; the model is the same
  /// for any count.
  int threads = 1;
  /// The robot and the object (`--world`), recorded in model.json.
  sim::SimConfig world;
};

/// Makes a fresh pushing environment at each call (one per thread).
using PushEnvMaker = std::function<std::unique_ptr<sim::PushEnv>()>;
/// The trainer's environments: `make_env`'s, each with the scripted pusher as its demonstrator.
learning::TrainingEnvMaker with_scripted_pusher(PushEnvMaker make_env);

/// The checkpoint files in a model directory being trained.
inline constexpr const char* kCheckpointFile = "checkpoint.tsd";
inline constexpr const char* kCheckpointInfo = "checkpoint.json";

/// The end-to-end baseline (the paper's Table 4): training directly in a map, from its start
/// towards its final goal, with no sub-goals.
struct EndToEndTask {
  std::string map_name;  ///< recorded in model.json
  geometry::PolygonData workspace;
  Vec2 start;
  Vec2 goal;
};
/// Control steps of one end-to-end episode (training and evaluation): a whole map, not an SLE
/// leg, so three times T_step.
inline constexpr int kEndToEndSteps = 3000;

/// The training configuration a request runs with: its preset, with its unit limit applied.
learning::TrainConfig resolved_config(const SleTrainingRequest& request);
/// Every field of `config`, as one JSON object (model.json's "config").
std::string config_json(const learning::TrainConfig& config);
/// The fields of the request's resolved config that differ from its preset's (its --max-units
/// and --set), as "name=value" in field order: what tsdtrain logs at the start of a run.
std::vector<std::string> config_changes(const SleTrainingRequest& request);

/// What happened, for the caller's summary.
struct SleTrainingOutcome {
  learning::TrainResult result;
  double train_s = 0.0;            ///< wall time of training, s
  sim::RolloutSummary evaluation;  ///< the best unit's network on fresh seeds
};

/// Trains (Algorithm 1 with the preset; the scripted pusher demonstrates when the preset asks),
/// keeps the network of the best unit, evaluates it on fresh seeds and writes the model
/// directory (weights.safetensors, model.json, training.csv). `on_episode` reports progress.
SleTrainingOutcome train_in_sle(
    const SleTrainingRequest& request,
    const std::function<void(const learning::TrainProgress&)>& on_episode = {});

/// Trains the end-to-end baseline in `task` with the request's preset, seed and budget, and
/// writes the model directory (sle_m 0, "end_to_end" in model.json). request.sle_m is unused.
SleTrainingOutcome train_end_to_end(
    const SleTrainingRequest& request, const EndToEndTask& task,
    const std::function<void(const learning::TrainProgress&)>& on_episode = {});

/// The most a checkpoint.json may record (tsdtrain's own flag limits).
inline constexpr long kMaxEvalEpisodes = 1'000'000;
inline constexpr long kMaxUnits = 100'000;
inline constexpr long kMaxGoalChain = 100;

/// What checkpoint.json records: the interrupted run's request, and its end-to-end task if any.
struct CheckpointRecord {
  SleTrainingRequest request;
  std::optional<EndToEndTask> task;
};
/// Parses checkpoint.json's text; `source` names it in errors. Error(kInvalidData) when it is
/// corrupt (numbers are range-checked before any cast); an end-to-end run's map is read.
CheckpointRecord parse_checkpoint_record(const std::string& text, const std::string& source);

/// Continues an interrupted `tsdtrain` run from the checkpoint in `dir` (its request is read
/// from dir/checkpoint.json; `command` is appended to the recorded one). Error(kNoInput) when
/// there is no checkpoint, Error(kInvalidData) when it is corrupt.
SleTrainingOutcome resume_training(
    const std::string& dir, const std::string& command, int threads = 1,
    const std::function<void(const learning::TrainProgress&)>& on_episode = {});

/// The policy of a model directory, for rollouts: greedy, with the chance of a random action its
/// model.json records (act_epsilon) unless `act_epsilon` is given (0: greedy). Loads and checks
/// it: Error(kInvalidData) for a bad model, Error(kNoInput) for a missing one.
sim::PolicyFactory model_policy(const std::string& model_dir,
                                std::optional<double> act_epsilon = std::nullopt);

/// The SLE side a model directory was trained in, m (0 for an end-to-end model).
double model_sle(const std::string& model_dir);
/// The goal headings a model was trained on (model.json "goal_heading", "goal_heading_spread_rad",
/// "eps_heading_rad", "w_heading"): a share of 0 for a model of the paper's observation; above 0
/// the model needs sim::MdpConfig::observe_heading.
struct GoalHeadings {
  double fraction = 0.0;
  double spread_rad = sim::EnvConfig{}.goal_heading_spread_rad;  ///< rad
  double eps_rad = sim::MdpConfig{}.eps_heading_rad;             ///< rad
  double weight = sim::MdpConfig{}.w_heading;                    ///< per rad
  bool axis_always = false;  ///< model.json "observe_axis_always": sim::MdpConfig's
  /// model.json "observe_route" (with "wall_rays", "wall_range_m", "route_range_m"):
  /// sim::MdpConfig's
  bool route = false;
  int wall_rays = sim::MdpConfig{}.wall_rays;
  double wall_range_m = sim::MdpConfig{}.wall_range_m;    ///< m
  double route_range_m = sim::MdpConfig{}.route_range_m;  ///< m
  /// Gives `env` these headings: observed (when the share is above 0), reached within eps_rad,
  /// and drawn for `fraction` of the goals (transport gives 0: its route's headings).
  void apply(sim::EnvConfig& env, double fraction_drawn) const;
};
GoalHeadings model_goal_headings(const std::string& model_dir);
/// The world a model directory was trained in (model.json "world", read by
/// sim::recorded_world_from_json; for a model that records none, made before world files, the
/// defaults of then: the friction joint). Error(kInvalidData) when the recorded world is
/// malformed.
sim::SimConfig model_world(const std::string& model_dir);
/// When `world` is not the one the model was trained in, the warning the programs print:
/// "MODEL: warning: trained in another world (object.mass_kg 15 → 30, …); …". None when they
/// agree.
std::optional<std::string> world_warning(const std::string& model_dir, const sim::SimConfig& world);
/// The chance of a random action a model directory acts with (model.json act_epsilon).
double model_act_epsilon(const std::string& model_dir);

/// Seeds of evaluation episodes never used in training (a separate stream from `seed`).
std::uint64_t evaluation_seed(std::uint64_t seed);

}  // namespace tsd::training
