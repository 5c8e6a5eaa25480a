#pragma once
// Algorithm 1 of Eoh (2023): training in units of episodes until the greedy policy's success
// rate reaches the threshold.

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tsd/core/environment.hpp"
#include "tsd/learning/dqn.hpp"

namespace tsd::learning {

namespace detail {
class NStepWriter;
}  // namespace detail

/// Algorithm 1's parameters (the paper's Table 2 in brackets).
struct TrainConfig {
  DqnConfig dqn;
  int unit_episodes = 500;           ///< N_ep [500]
  int iterations_per_episode = 200;  ///< N_iter [200]: gradient steps after each episode
  int target_period_episodes = 32;   ///< T_K [32]: θ′ ← θ every T_K episodes
  int test_episodes = 30;            ///< N_test [30]: episodes per measurement, at eval_epsilon
  double success_threshold = 0.98;   ///< P_success [0.98]
  std::size_t batch = 512;           ///< mini-batch [512]
  std::size_t replay_capacity = 10'000'000;  ///< |D| [10⁷]
  float epsilon_start = 1.0f;                ///< [1.0]
  float epsilon_end = 0.1f;                  ///< [0.1]
  int epsilon_decay_episodes = 500;  ///< ε falls linearly to epsilon_end over this many episodes
  int max_units = 20;                ///< stop after this many units even below the threshold
  int min_units = 1;  ///< ours: train at least this many units, keeping the best (paper: 1)

  // Beyond the paper (the fast preset):
  int n_step = 1;               ///< n of the n-step return (1: the paper's one-step target)
  int demo_episodes = 0;        ///< demonstrated episodes collected before training
  double demo_fraction = 0.25;  ///< share of each mini-batch drawn from the demonstrations
  int pretrain_updates =
      0;  ///< updates on the demonstrations alone before the first episode (DQfD)
  std::size_t demo_capacity = 1'000'000;  ///< the demonstrations' own, permanent memory
  /// Expert take-over: when the agent's observation comes back to (within stuck_tolerance of)
  /// one it had 2 to stuck_window steps before — stalled, dithering or spinning on the spot —
  /// the demonstrator drives for takeover_steps and those steps become demonstrations.
  /// 0: never (the paper).
  int stuck_window = 0;
  float stuck_tolerance = 0.01f;  ///< largest |Δ| of any observation entry that counts as "same"
  int takeover_steps = 40;
  /// Hindsight experience replay (Andrychowicz et al. 2017, the "future" strategy): after each
  /// episode, this many more copies of it go into D, each aimed at where the object was at a
  /// random later step (one it had moved to from its start) and ending there with success.
  /// Needs a GoalEnvironment. 0: never (the paper).
  int her_goals = 0;
  /// τ of an exponential moving average of the active network's weights, updated after every
  /// gradient step; the units are then measured, and the best kept, on the average. 0: the
  /// active network itself (the paper).
  float weight_average = 0.0f;
  /// When a unit reaches the threshold, it is measured again on this many further fresh
  /// episodes, and training stops only if both together still reach it (a deterministic
  /// policy's rate over N_test episodes has a few per cent of noise). 0: stop at once (paper).
  int confirm_episodes = 0;
  /// The measurements act with this chance of a uniformly random action instead of the greedy
  /// one (the deterministic greedy policy can loop for ever on the spot or on an arc; DQN's
  /// evaluations have used ε = 0.05 since Mnih et al. 2015). The model is shipped with it.
  /// 0: greedy.
  float eval_epsilon = 0.0f;
  /// Ours (the imitate preset): train by DAgger (learning/imitation.hpp) instead of Algorithm 1,
  /// imitating the demonstrator; of the fields above it reads only the network, Adam,
  /// unit_episodes, iterations_per_episode, test_episodes, success_threshold, batch,
  /// replay_capacity, max_units, min_units, confirm_episodes and eval_epsilon (the rest, all
  /// Algorithm 1's, are recorded but unused). false: Algorithm 1.
  bool dagger = false;
  /// With dagger: the chance that the expert drives a step in round k is dagger_beta^(k−1).
  float dagger_beta = 0.5f;
  /// With dagger: the chance that a step, whoever drives it, is instead a uniformly random
  /// action (its label is still the expert's): noise that shows the network the expert's
  /// corrections (DART, Laskey et al. 2017). 0: none.
  float dagger_noise = 0.0f;
  /// With dagger: keep the labels of episodes that failed too (false: only those of successes,
  /// "filtered" behaviour cloning, for an expert that fails often where it is trained).
  bool dagger_keep_failures = true;

  /// Throws Error(kUsage) naming the field, its value and the rule.
  void validate() const;
};

/// One measurement after a unit (Algorithm 1, lines 27–29).
struct UnitRecord {
  int unit = 0;
  long episodes = 0;   ///< episodes trained so far
  long env_steps = 0;  ///< environment steps so far
  long updates = 0;    ///< gradient steps so far
  double success_rate = 0.0;
  double confirm_rate = -1.0;  ///< over confirm_episodes more, when measured (−1: not)
  double pooled_rate = 0.0;    ///< both measurements together: what selection and stopping use
  /// ε of the unit's episodes; with dagger (imitation), β: the chance the expert drove a step
  float epsilon = 0.0f;
  double mean_loss = 0.0;  ///< over this unit's updates
  bool imitation = false;  ///< made by imitate(): `epsilon` is β
};

/// What training did.
struct TrainResult {
  bool reached_threshold = false;
  std::vector<UnitRecord> units;
  MlpParams best_params;  ///< the active network after the unit with the best success rate
  double best_success = -1.0;
  int best_unit = 0;
  long demo_transitions = 0;
  long takeovers = 0;  ///< times the demonstrator took over a stuck agent
  /// DAgger (imitate): the share of round 1's episodes that succeeded, the expert driving every
  /// step (but for dagger_noise's random ones) (−1: not measured, Algorithm 1).
  double expert_success = -1.0;
};

/// What a training run is doing, in Algorithm 1's order (and the final evaluation after it).
enum class TrainPhase : std::uint8_t {
  kDemonstrations,  ///< the expert's episodes collected (DQfD; presets with demo_episodes)
  kPretraining,     ///< updates on the demonstrations alone
  kEpisodes,        ///< lines 13–26: training episodes
  kMeasuring,       ///< lines 27–29: the unit's test (and confirmation) episodes
  kEvaluation,      ///< after training: the kept network on fresh episodes (training module)
};
/// "demonstrations", "pre-training", "episodes", "measuring", "evaluation".
const char* train_phase_name(TrainPhase phase);

/// Where training is: after each episode, at the start of every other phase and through it
/// (for a progress line).
struct TrainProgress {
  TrainPhase phase = TrainPhase::kEpisodes;
  /// Outside kEpisodes: how far into the phase (demonstrated episodes, updates or test
  /// episodes) of how many; 0 of N at its start.
  long phase_done = 0;
  long phase_total = 0;
  int unit = 0;              ///< the unit being trained or measured (1-based; 0 before the first)
  int max_units = 0;         ///< the most it will run
  int unit_episodes = 0;     ///< episodes per unit
  long episode = 0;          ///< episodes trained so far
  long max_episodes = 0;     ///< unit_episodes × max_units: the most it will run
  float epsilon = 0.0f;      ///< ε, or with imitation β (UnitRecord::epsilon)
  bool imitation = false;    ///< reported by imitate()
  double last_success = -1;  ///< the last unit's measured success rate (−1 before the first)
  double recent_loss = 0.0;  ///< mean loss over this unit so far
  long env_steps = 0;
  double elapsed_s = 0.0;
  /// Set (only) on the extra call made once a unit has been measured: its record.
  const UnitRecord* unit_done = nullptr;
};

/// An expert that acts in the same environment (the scripted pusher), for demonstrations.
struct Demonstrator {
  std::function<void()> reset;       ///< called at the start of each demonstrated episode
  std::function<std::size_t()> act;  ///< the expert's action in the environment's current state
  /// Called when the expert takes over a stuck agent; `stalled`: the observation has stopped
  /// changing (rather than looping). May be empty.
  std::function<void(bool stalled)> take_over;
};

/// An environment to train or measure in, and the expert that acts in it (may be empty).
struct TrainingEnv {
  std::unique_ptr<Environment> env;
  Demonstrator demonstrator;
};
/// Makes an independent TrainingEnv at each call: the trainer takes one to train in and one
/// more for each further thread.
using TrainingEnvMaker = std::function<TrainingEnv()>;

/// Trains a DQN (Algorithm 1). Deterministic for a given seed: the episode seeds, the ε draws
/// and the mini-batches all come from `seed`. `on_episode(progress)` is called after every
/// training episode (for progress output) and may be empty.
class Trainer {
 public:
  /// `threads` share the learner's products, the demonstrations and the measurements (each
  /// thread in its own environment): the weights and every measurement are the same for any
  /// count. Training episodes themselves run one after another, as Algorithm 1 has them.
  Trainer(const TrainingEnvMaker& make_env, const TrainConfig& config, std::uint64_t seed,
          int threads = 1);
  /// Runs (or, after restore(), continues) Algorithm 1 to its end. `on_unit` is called after
  /// every unit, when checkpoint() would resume right there.
  TrainResult run(const std::function<void(const TrainProgress&)>& on_episode = {},
                  const std::function<void(const Trainer&)>& on_unit = {});
  /// Everything run() needs to go on exactly as if never stopped: networks, optimiser, replay
  /// and demonstration memories, random state, counters and the units so far. Valid between
  /// units (in on_unit) and after run().
  std::string checkpoint() const;
  /// Restores checkpoint() of a trainer built with the same environment, config and seed.
  /// Throws Error(kInvalidData) when `bytes` is not such a checkpoint.
  void restore(const std::string& bytes);
  /// Ours, a warm start (a curriculum: a skill learned in one task carried into another):
  /// the active network starts as `params` instead of at random; the target and the average
  /// start from it too, the optimiser and the memories from nothing. Before run() only.
  /// Throws Error(kUsage) when the layer shapes differ from the config's network.
  void start_from(const MlpParams& params);
  /// Wall time of training so far, s, across restores (updated after every unit).
  double elapsed_s() const { return elapsed_s_; }
  /// Units measured so far.
  const TrainResult& progress() const { return result_; }
  /// Success rate of the measured network (greedy but for eval_epsilon) over `episodes`
  /// episodes seeded seed_base, seed_base + 1, …, spread over the threads.
  double evaluate(int episodes, std::uint64_t seed_base);
  const DqnLearner& learner() const { return dqn_; }

 private:
  /// Running total of the losses of a unit's updates.
  struct LossSum {
    double sum = 0.0;
    long count = 0;
    double mean() const { return count > 0 ? sum / static_cast<double>(count) : 0.0; }
  };
  // Algorithm 1's phases, in its order.
  /// Lines 9–11, and DQfD's demonstrations and pre-training when the preset asks.
  void prepare();
  /// The progress fields the counters give (episode, limits, last success, steps, wall time).
  TrainProgress progress_now() const;
  /// Tells on_progress_ (when set) of a phase other than kEpisodes.
  void report_phase(TrainPhase phase, long done, long total, int unit) const;
  /// Lines 14–21: one episode, ε-greedy (the expert driving while it has taken over), every
  /// transition into D through `agent` (the expert's into the demonstrations through `expert`).
  void run_episode(float eps, detail::NStepWriter& agent, detail::NStepWriter& expert);
  /// Lines 23–25: N_iter mini-batch updates.
  void train_iterations(LossSum& loss);
  /// Lines 27–29: the unit's success rate (and confirmation), recorded; the best unit kept.
  const UnitRecord& measure_unit(int unit, double mean_loss);
  /// Lines 30–33: whether the threshold is reached.
  bool should_stop();
  /// The ε-greedy action (line 18).
  std::size_t explore(const std::vector<float>& obs, float eps);
  /// Hindsight: the episode's transitions again, with goals it reached on the way (her_goals).
  void replay_hindsight(const std::vector<std::vector<double>>& states,
                        const std::vector<int>& actions);
  /// When the agent is stuck, hands the episode to the demonstrator (ours, the fast preset).
  bool begin_takeover(const std::deque<std::vector<float>>& recent, const std::vector<float>& obs,
                      detail::NStepWriter& agent);
  float epsilon(long episode) const;
  long collect_demonstrations();
  void sample(Batch& batch);
  /// One gradient step (and the weight average's); returns the loss.
  double update(Batch& batch);
  /// The network that is measured and kept.
  const Mlp& measured() const;
  /// Whether the agent is stalled or looping: obs is within stuck_tolerance of one of the last
  /// stuck_window observations but the newest; `stalled` says whether it is also the newest's.
  bool stuck(const std::deque<std::vector<float>>& recent, const std::vector<float>& obs,
             bool* stalled) const;

  /// The environment of thread `worker` (0: the one training runs in).
  TrainingEnv& env_of(int worker);

  /// run()'s progress callback, for the phases it does not report itself.
  std::function<void(const TrainProgress&)> on_progress_;
  TrainingEnvMaker make_env_;
  std::vector<TrainingEnv> envs_;  ///< one per thread, made when first needed
  Environment& env_;               ///< envs_[0]'s (it lives on the heap): where training runs
  GoalEnvironment* goal_env_;      ///< env_'s goal side, when it has one (else null)
  Demonstrator demonstrator_;      ///< a copy of envs_[0]'s (it acts in env_)
  TrainConfig config_;
  std::uint64_t seed_;
  int threads_;
  DqnLearner dqn_;
  ReplayBuffer replay_;
  ReplayBuffer demos_;
  Mlp average_;  ///< the weight average (weight_average > 0)
  std::mt19937_64 rng_;
  Batch batch_;
  Batch demo_batch_;
  // Where run() is: restored by restore().
  bool started_ = false;  ///< demonstrations collected and pre-training done
  int next_unit_ = 1;
  long episode_ = 0;
  long env_steps_ = 0;
  double elapsed_before_s_ = 0.0;  ///< wall time of the runs before a restore
  double elapsed_s_ = 0.0;         ///< wall time up to the last unit
  TrainResult result_;
};

}  // namespace tsd::learning
