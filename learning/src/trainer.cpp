#include "tsd/learning/trainer.hpp"

#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>
#include <deque>
#include <sstream>
#include <string>

#include "greedy_success.hpp"
#include "kernels.hpp"
#include "n_step.hpp"
#include "state_io.hpp"
#include "tsd/core/error.hpp"
#include "tsd/core/parallel.hpp"

namespace tsd::learning {

void TrainConfig::validate() const {
  auto at_least = [](const char* name, long v, long min) {
    if (v < min) {
      throw Error(ErrorKind::kUsage, name,
                  "must be ≥ " + std::to_string(min) + ", got " + std::to_string(v));
    }
  };
  at_least("unit_episodes", unit_episodes, 1);
  at_least("iterations_per_episode", iterations_per_episode, 0);
  at_least("target_period_episodes", target_period_episodes, 1);
  at_least("test_episodes", test_episodes, 1);
  at_least("batch", static_cast<long>(batch), 1);
  at_least("replay_capacity", static_cast<long>(replay_capacity), 1);
  at_least("max_units", max_units, 1);
  at_least("min_units", min_units, 1);
  if (!(success_threshold >= 0 && success_threshold <= 1)) {
    throw Error(ErrorKind::kUsage, "success_threshold", "must be in [0, 1]");
  }
  at_least("n_step", n_step, 1);
  at_least("demo_episodes", demo_episodes, 0);
  at_least("pretrain_updates", pretrain_updates, 0);
  at_least("stuck_window", stuck_window, 0);
  at_least("takeover_steps", takeover_steps, 1);
  at_least("confirm_episodes", confirm_episodes, 0);
  at_least("her_goals", her_goals, 0);
  at_least("demo_capacity", static_cast<long>(std::min<std::size_t>(demo_capacity, LONG_MAX)), 1);
  auto within = [](const char* name, double v, double lo, double hi, bool hi_open) {
    if (!(v >= lo && (hi_open ? v < hi : v <= hi))) {
      throw Error(ErrorKind::kUsage, name,
                  "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                      (hi_open ? ")" : "]") + ", got " + std::to_string(v));
    }
  };
  within("gamma", dqn.gamma, 0.0, 1.0, false);
  within("adam.beta1", dqn.adam.beta1, 0.0, 1.0, true);
  within("adam.beta2", dqn.adam.beta2, 0.0, 1.0, true);
  require_positive("adam.learning_rate", dqn.adam.learning_rate);
  require_positive("adam.epsilon", dqn.adam.epsilon);
  dqn.network.validate();
  if (!(eval_epsilon >= 0.0f && eval_epsilon <= 1.0f)) {
    throw Error(ErrorKind::kUsage, "eval_epsilon", "must be in [0, 1]");
  }
  within("dagger_beta", dagger_beta, 0.0, 1.0, false);
  within("dagger_noise", dagger_noise, 0.0, 1.0, false);
  if (!(weight_average >= 0 && weight_average < 1)) {
    throw Error(ErrorKind::kUsage, "weight_average", "τ must be in [0, 1)");
  }
  if (!(demo_fraction >= 0 && demo_fraction <= 1)) {
    throw Error(ErrorKind::kUsage, "demo_fraction", "must be in [0, 1]");
  }
  if (!(epsilon_start >= 0 && epsilon_start <= 1 && epsilon_end >= 0 && epsilon_end <= 1)) {
    throw Error(ErrorKind::kUsage, "epsilon", "ε must be in [0, 1]");
  }
}

namespace {

std::vector<TrainingEnv> first_env(const TrainingEnvMaker& make_env, int threads) {
  if (threads < 1) {
    throw Error(ErrorKind::kUsage, "--threads", "must be ≥ 1, got " + std::to_string(threads));
  }
  std::vector<TrainingEnv> envs;
  envs.reserve(static_cast<std::size_t>(threads));
  envs.push_back(make_env());
  return envs;
}

}  // namespace

Trainer::Trainer(const TrainingEnvMaker& make_env, const TrainConfig& config, std::uint64_t seed,
                 int threads)
    : make_env_(make_env),
      envs_(first_env(make_env, threads)),
      env_(*envs_.front().env),
      goal_env_(dynamic_cast<GoalEnvironment*>(envs_.front().env.get())),
      demonstrator_(envs_.front().demonstrator),
      config_(config),
      seed_(seed),
      threads_(threads),
      dqn_(config.dqn, seed),
      replay_(config.replay_capacity, env_.observation_size()),
      demos_(config.demo_episodes > 0 ? config.demo_capacity : 1, env_.observation_size()),
      average_(dqn_.active()),
      rng_(seed ^ 0x5DEECE66DULL) {
  config_.validate();
  if (config_.her_goals > 0 && goal_env_ == nullptr) {
    throw Error(ErrorKind::kUsage, "her_goals",
                "hindsight replay needs an environment with a goal (GoalEnvironment)");
  }
  dqn_.set_threads(threads);
}

TrainingEnv& Trainer::env_of(int worker) {
  while (static_cast<int>(envs_.size()) <= worker) envs_.push_back(make_env_());
  return envs_[static_cast<std::size_t>(worker)];
}

float Trainer::epsilon(long episode) const {
  // Algorithm 1, line 16: linear from ε_start to ε_end, then held.
  const double f =
      std::min(1.0, static_cast<double>(episode) / std::max(1, config_.epsilon_decay_episodes));
  return static_cast<float>(config_.epsilon_start +
                            f * (config_.epsilon_end - config_.epsilon_start));
}

double Trainer::evaluate(int episodes, std::uint64_t seed_base) {
  // Every thread's environment exists before any runs (env_of grows a vector).
  for (int w = 0; w < threads_; ++w) env_of(w);
  return detail::greedy_success(envs_, threads_, measured(), config_.eval_epsilon, episodes,
                                seed_base);
}

long Trainer::collect_demonstrations() {
  if (config_.demo_episodes == 0 || !demonstrator_.act) return 0;
  // The episodes' seeds in the order one thread would draw them; the episodes on every thread;
  // their transitions into memory in episode order. So the memory is the same for any count.
  std::vector<std::uint64_t> seeds(static_cast<std::size_t>(config_.demo_episodes));
  for (auto& s : seeds) s = rng_();
  struct Step {
    std::vector<float> obs;
    int action;
    float reward;
    std::vector<float> next_obs;
    bool terminated;
    bool truncated;
  };
  std::vector<std::vector<Step>> episodes(seeds.size());
  for (int w = 0; w < threads_; ++w) env_of(w);
  parallel_for(seeds.size(), threads_, [&](int worker, std::size_t e) {
    TrainingEnv& slot = envs_[static_cast<std::size_t>(worker)];
    std::vector<float> obs = slot.env->reset(seeds[e]);
    if (slot.demonstrator.reset) slot.demonstrator.reset();
    for (;;) {
      const std::size_t a = slot.demonstrator.act();
      StepOutcome out = slot.env->step(a);
      const bool end = out.terminated || out.truncated;
      episodes[e].push_back({obs, static_cast<int>(a), static_cast<float>(out.reward),
                             out.observation, out.terminated, out.truncated});
      if (end) break;
      obs = std::move(out.observation);
    }
  });
  detail::NStepWriter writer(config_.n_step, config_.dqn.gamma);
  long n = 0;
  for (const auto& episode : episodes) {
    for (const Step& t : episode) {
      writer.push(t.obs, t.action, t.reward, t.next_obs, t.terminated, t.truncated, demos_);
      ++n;
    }
  }
  return n;
}

bool Trainer::stuck(const std::deque<std::vector<float>>& recent, const std::vector<float>& obs,
                    bool* stalled) const {
  if (config_.stuck_window == 0 || !demonstrator_.act || recent.size() < 2) return false;
  auto same = [&](const std::vector<float>& then) {
    for (std::size_t i = 0; i < obs.size(); ++i) {
      if (std::abs(obs[i] - then[i]) > config_.stuck_tolerance) return false;
    }
    return true;
  };
  // The newest is the previous step's: equal to it is a stall, but also the first step of a
  // slow push, so it counts only together with an older match.
  for (std::size_t k = 0; k + 1 < recent.size(); ++k) {
    if (same(recent[k])) {
      *stalled = same(recent.back());
      return true;
    }
  }
  return false;
}

const Mlp& Trainer::measured() const {
  return config_.weight_average > 0 ? average_ : dqn_.active();
}

double Trainer::update(Batch& batch) {
  sample(batch);
  const double loss = dqn_.update(batch);
  if (config_.weight_average > 0) {
    const float tau = config_.weight_average;
    MlpParams& avg = average_.params();
    const MlpParams& now = dqn_.active().params();
    auto blend = [this, tau](auto& x, const auto& y) {
      kernels::blend(static_cast<int>(x.size()), x.data(), y.data(), tau, threads_);
    };
    for (std::size_t l = 0; l < avg.weights.size(); ++l) {
      blend(avg.weights[l], now.weights[l]);
      blend(avg.biases[l], now.biases[l]);
    }
  }
  return loss;
}

void Trainer::sample(Batch& batch) {
  const auto from_demos = demos_.size() > 0
                              ? static_cast<std::size_t>(std::lround(
                                    config_.demo_fraction * static_cast<double>(config_.batch)))
                              : std::size_t{0};
  const std::size_t from_replay = replay_.size() > 0 ? config_.batch - from_demos : 0;
  if (from_replay > 0) {
    replay_.sample(from_replay, rng_, batch);
    if (from_demos > 0) {
      demos_.sample(from_demos, rng_, demo_batch_, true);
      batch.append(demo_batch_);
    }
  } else {
    demos_.sample(config_.batch, rng_, batch, true);
  }
}

void Trainer::start_from(const MlpParams& params) {
  if (started_) {
    throw Error(ErrorKind::kUsage, "start_from", "a warm start comes before training runs");
  }
  MlpParams& mine = dqn_.active().params();
  bool same = params.weights.size() == mine.weights.size();
  for (std::size_t l = 0; same && l < mine.weights.size(); ++l) {
    same = params.weights[l].rows() == mine.weights[l].rows() &&
           params.weights[l].cols() == mine.weights[l].cols() &&
           params.biases[l].size() == mine.biases[l].size();
  }
  if (!same) {
    throw Error(ErrorKind::kUsage, "start_from",
                "the starting network's layers differ from the config's network");
  }
  mine = params;
  dqn_.sync_target();
  average_.params() = params;
}

const char* train_phase_name(TrainPhase phase) {
  switch (phase) {
    case TrainPhase::kDemonstrations:
      return "demonstrations";
    case TrainPhase::kPretraining:
      return "pre-training";
    case TrainPhase::kEpisodes:
      return "episodes";
    case TrainPhase::kMeasuring:
      return "measuring";
    case TrainPhase::kEvaluation:
      return "evaluation";
  }
  return "";
}

TrainProgress Trainer::progress_now() const {
  TrainProgress p;
  p.max_units = config_.max_units;
  p.unit_episodes = config_.unit_episodes;
  p.episode = episode_;
  p.max_episodes = static_cast<long>(config_.unit_episodes) * config_.max_units;
  p.last_success = result_.units.empty() ? -1.0 : result_.units.back().success_rate;
  p.env_steps = env_steps_;
  p.elapsed_s = elapsed_s_;
  return p;
}

void Trainer::report_phase(TrainPhase phase, long done, long total, int unit) const {
  if (!on_progress_) return;
  TrainProgress p = progress_now();
  p.phase = phase;
  p.phase_done = done;
  p.phase_total = total;
  p.unit = unit;
  on_progress_(p);
}

void Trainer::prepare() {
  if (config_.demo_episodes > 0 && demonstrator_.act) {
    report_phase(TrainPhase::kDemonstrations, 0, config_.demo_episodes, 0);
  }
  result_.demo_transitions = collect_demonstrations();
  // DQfD's pre-training: learn from the demonstrations alone first.
  const long pretrain = demos_.size() > 0 ? config_.pretrain_updates : 0;
  for (long i = 0; i < pretrain; ++i) {
    if (i % 100 == 0) report_phase(TrainPhase::kPretraining, i, pretrain, 0);
    update(batch_);
    if ((i + 1) % 400 == 0) dqn_.sync_target();
  }
  dqn_.sync_target();  // lines 10–11: θ′ = θ
  average_.params() = dqn_.active().params();
  started_ = true;
}

std::size_t Trainer::explore(const std::vector<float>& obs, float eps) {
  // Line 18: ε-greedy.
  if (static_cast<double>(rng_() >> 11) * 0x1.0p-53 < eps) {
    return static_cast<std::size_t>(rng_() % env_.action_count());
  }
  return static_cast<std::size_t>(dqn_.active().greedy_action(obs));
}

bool Trainer::begin_takeover(const std::deque<std::vector<float>>& recent,
                             const std::vector<float>& obs, detail::NStepWriter& agent) {
  bool stalled = false;
  if (!stuck(recent, obs, &stalled)) return false;
  agent.cut(obs, replay_);  // the agent's returns end where the expert starts
  if (demonstrator_.reset) demonstrator_.reset();
  if (demonstrator_.take_over) demonstrator_.take_over(stalled);
  ++result_.takeovers;
  return true;
}

void Trainer::replay_hindsight(const std::vector<std::vector<double>>& states,
                               const std::vector<int>& actions) {
  // The steps the object had moved to from its start are the goals to choose from.
  std::vector<std::size_t> reachable;
  for (std::size_t t = 1; t < states.size(); ++t) {
    if (!goal_env_->reached(states[0], goal_env_->achieved_goal(states[t]))) {
      reachable.push_back(t);
    }
  }
  if (reachable.empty()) return;
  detail::NStepWriter writer(config_.n_step, config_.dqn.gamma);
  for (int k = 0; k < config_.her_goals; ++k) {
    const std::size_t last = reachable[rng_() % reachable.size()];
    const std::vector<double> goal = goal_env_->achieved_goal(states[last]);
    std::vector<float> obs = goal_env_->observe_start(states, goal);
    // The episode up to the first step that reaches the goal (at `last` at the latest).
    for (std::size_t t = 1; t <= last; ++t) {
      Relabelled r = goal_env_->relabel(states, t, goal);
      writer.push(obs, actions[t - 1], static_cast<float>(r.reward), r.observation, r.terminated,
                  !r.terminated && t == last, replay_);
      if (r.terminated) break;
      obs = std::move(r.observation);
    }
  }
}

void Trainer::run_episode(float eps, detail::NStepWriter& agent, detail::NStepWriter& expert) {
  std::vector<float> obs = env_.reset(rng_());  // lines 14–15
  std::deque<std::vector<float>> recent;        // the last stuck_window observations
  int takeover_left = 0;
  // For hindsight: the states and the actions taken.
  const bool hindsight = config_.her_goals > 0;
  std::vector<std::vector<double>> states;
  std::vector<int> actions;
  if (hindsight) states.push_back(goal_env_->state());
  for (;;) {  // line 17
    if (takeover_left == 0 && begin_takeover(recent, obs, agent)) {
      takeover_left = config_.takeover_steps;
    }
    const bool by_expert = takeover_left > 0;
    const std::size_t a = by_expert ? demonstrator_.act() : explore(obs, eps);
    StepOutcome out = env_.step(a);  // line 19
    ++env_steps_;
    if (hindsight) {
      states.push_back(goal_env_->state());
      actions.push_back(static_cast<int>(a));
    }
    // Lines 20–21: the transition into D (the expert's into the demonstrations).
    (by_expert ? expert : agent)
        .push(obs, static_cast<int>(a), static_cast<float>(out.reward), out.observation,
              out.terminated, out.truncated, by_expert ? demos_ : replay_);
    if (by_expert && --takeover_left == 0) {
      expert.cut(out.observation, demos_);
      recent.clear();
    }
    if (out.terminated || out.truncated) {
      if (hindsight) replay_hindsight(states, actions);
      return;
    }
    if (config_.stuck_window > 0) {
      recent.push_back(obs);
      if (static_cast<int>(recent.size()) > config_.stuck_window) recent.pop_front();
    }
    obs = std::move(out.observation);
  }
}

void Trainer::train_iterations(LossSum& loss) {
  for (int it = 0; it < config_.iterations_per_episode; ++it) {
    if (replay_.size() == 0 && demos_.size() == 0) return;
    loss.sum += update(batch_);
    ++loss.count;
  }
}

const UnitRecord& Trainer::measure_unit(int unit, double mean_loss) {
  UnitRecord rec;
  rec.unit = unit;
  rec.episodes = episode_;
  rec.env_steps = env_steps_;
  rec.updates = dqn_.updates();
  rec.epsilon = epsilon(episode_);
  rec.mean_loss = mean_loss;
  detail::measure_unit(
      rec, seed_, config_,
      [this](int episodes, std::uint64_t seed_base) { return evaluate(episodes, seed_base); },
      [&] {
        report_phase(TrainPhase::kMeasuring, config_.test_episodes,
                     config_.test_episodes + config_.confirm_episodes, unit);
      },
      [this]() -> const MlpParams& { return measured().params(); }, result_);
  return result_.units.back();
}

bool Trainer::should_stop() {
  if (result_.best_success >= config_.success_threshold) result_.reached_threshold = true;
  return result_.reached_threshold;
}

TrainResult Trainer::run(const std::function<void(const TrainProgress&)>& on_episode,
                         const std::function<void(const Trainer&)>& on_unit) {
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return elapsed_before_s_ +
           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  on_progress_ = on_episode;
  struct Forget {  // the caller's callback is not kept past run(), however it ends
    std::function<void(const TrainProgress&)>& f;
    ~Forget() { f = nullptr; }
  } forget{on_progress_};
  const auto progress = [&](long episodes, float eps, double loss) {
    TrainProgress p = progress_now();
    p.unit = static_cast<int>(episodes > 0 ? (episodes - 1) / config_.unit_episodes + 1 : 1);
    p.episode = episodes;
    p.epsilon = eps;
    p.recent_loss = loss;
    p.elapsed_s = elapsed();
    return p;
  };
  if (!started_) prepare();  // lines 9–11
  // Episodes end with their n-step windows flushed, so a unit boundary holds none.
  detail::NStepWriter agent(config_.n_step, config_.dqn.gamma);
  detail::NStepWriter expert(config_.n_step, config_.dqn.gamma);
  const bool already_done =
      result_.reached_threshold && static_cast<int>(result_.units.size()) >= config_.min_units;
  for (int unit = next_unit_; unit <= config_.max_units && !already_done; ++unit) {
    LossSum loss;
    for (int e = 0; e < config_.unit_episodes; ++e, ++episode_) {  // line 13
      const float eps = epsilon(episode_);                         // line 16
      run_episode(eps, agent, expert);                             // lines 14–21
      train_iterations(loss);                                      // lines 23–25
      if ((episode_ + 1) % config_.target_period_episodes == 0) dqn_.sync_target();  // line 26
      if (on_episode) on_episode(progress(episode_ + 1, eps, loss.mean()));
    }
    report_phase(TrainPhase::kMeasuring, 0, config_.test_episodes, unit);
    const UnitRecord& rec = measure_unit(unit, loss.mean());  // lines 27–29
    if (on_episode) {
      TrainProgress p = progress(episode_, rec.epsilon, rec.mean_loss);
      p.unit_done = &rec;
      on_episode(p);
    }
    next_unit_ = unit + 1;
    elapsed_s_ = elapsed();
    const bool stop = should_stop();  // lines 30–33
    if (on_unit) on_unit(*this);
    if (stop && unit >= config_.min_units) break;
  }
  elapsed_s_ = elapsed();
  return result_;
}

namespace {
constexpr std::uint64_t kCheckpointMagic = 0x31544B435F445354ULL;  // "TSD_CKT1"
}  // namespace

std::string Trainer::checkpoint() const {
  detail::StateWriter out;
  out.pod(kCheckpointMagic);
  out.pod(seed_);
  out.pod(static_cast<std::uint8_t>(started_));
  out.pod(static_cast<std::int32_t>(next_unit_));
  out.pod(static_cast<std::int64_t>(episode_));
  out.pod(static_cast<std::int64_t>(env_steps_));
  out.pod(elapsed_s_);
  std::ostringstream rng;
  rng << rng_;
  out.text(rng.str());
  dqn_.save(out);
  out.params(average_.params());
  replay_.save(out);
  demos_.save(out);
  // The units so far.
  out.pod(static_cast<std::uint8_t>(result_.reached_threshold));
  out.pod(result_.best_success);
  out.pod(static_cast<std::int32_t>(result_.best_unit));
  out.pod(static_cast<std::int64_t>(result_.demo_transitions));
  out.pod(static_cast<std::int64_t>(result_.takeovers));
  out.pod(static_cast<std::uint64_t>(!result_.best_params.weights.empty()));
  if (!result_.best_params.weights.empty()) out.params(result_.best_params);
  out.pod(static_cast<std::uint64_t>(result_.units.size()));
  for (const UnitRecord& u : result_.units) out.pod(u);
  return out.bytes();
}

void Trainer::restore(const std::string& bytes) {
  detail::StateReader in(bytes);
  if (in.pod<std::uint64_t>() != kCheckpointMagic) {
    detail::StateReader::fail("no checkpoint header");
  }
  if (in.pod<std::uint64_t>() != seed_) detail::StateReader::fail("another seed");
  started_ = in.pod<std::uint8_t>() != 0;
  next_unit_ = in.pod<std::int32_t>();
  episode_ = in.pod<std::int64_t>();
  env_steps_ = in.pod<std::int64_t>();
  elapsed_before_s_ = elapsed_s_ = in.pod<double>();
  std::istringstream rng(in.text());
  rng >> rng_;
  if (!rng) detail::StateReader::fail("a corrupt random state");
  dqn_.load(in);
  in.params(average_.params());
  replay_.load(in);
  demos_.load(in);
  result_ = TrainResult{};
  result_.reached_threshold = in.pod<std::uint8_t>() != 0;
  result_.best_success = in.pod<double>();
  result_.best_unit = in.pod<std::int32_t>();
  result_.demo_transitions = in.pod<std::int64_t>();
  result_.takeovers = in.pod<std::int64_t>();
  if (in.pod<std::uint64_t>() != 0) {
    result_.best_params = dqn_.active().params();
    in.params(result_.best_params);
  }
  const auto n = in.pod<std::uint64_t>();
  if (n > 1'000'000) detail::StateReader::fail("too many units");
  for (std::uint64_t k = 0; k < n; ++k) result_.units.push_back(in.pod<UnitRecord>());
  if (!in.done()) detail::StateReader::fail("trailing bytes");
}

}  // namespace tsd::learning
