#pragma once
// TrainConfig's fields in one table: model.json records them through it and `tsdtrain --set`
// changes them through it, so a field cannot be recorded under one name and set under another.

#include <string>

#include "tsd/learning/trainer.hpp"

namespace tsd::learning {

/// Calls f(name, field) for every field of `c` (a TrainConfig, const or not), in one order.
/// Field types: bool, int, long, std::size_t, float, double, std::vector<int>.
template <class Config, class F>
void for_each_field(Config& c, F&& f) {
  f("network.inputs", c.dqn.network.inputs);
  f("network.hidden", c.dqn.network.hidden);
  f("network.outputs", c.dqn.network.outputs);
  f("adam.learning_rate", c.dqn.adam.learning_rate);
  f("adam.beta1", c.dqn.adam.beta1);
  f("adam.beta2", c.dqn.adam.beta2);
  f("adam.epsilon", c.dqn.adam.epsilon);
  f("gamma", c.dqn.gamma);
  f("double_dqn", c.dqn.double_dqn);
  f("huber", c.dqn.huber);
  f("margin", c.dqn.margin);
  f("margin_weight", c.dqn.margin_weight);
  f("unit_episodes", c.unit_episodes);
  f("iterations_per_episode", c.iterations_per_episode);
  f("target_period_episodes", c.target_period_episodes);
  f("test_episodes", c.test_episodes);
  f("success_threshold", c.success_threshold);
  f("batch", c.batch);
  f("replay_capacity", c.replay_capacity);
  f("epsilon_start", c.epsilon_start);
  f("epsilon_end", c.epsilon_end);
  f("epsilon_decay_episodes", c.epsilon_decay_episodes);
  f("max_units", c.max_units);
  f("min_units", c.min_units);
  f("n_step", c.n_step);
  f("demo_episodes", c.demo_episodes);
  f("demo_fraction", c.demo_fraction);
  f("pretrain_updates", c.pretrain_updates);
  f("demo_capacity", c.demo_capacity);
  f("stuck_window", c.stuck_window);
  f("stuck_tolerance", c.stuck_tolerance);
  f("takeover_steps", c.takeover_steps);
  f("her_goals", c.her_goals);
  f("weight_average", c.weight_average);
  f("confirm_episodes", c.confirm_episodes);
  f("eval_epsilon", c.eval_epsilon);
  f("dagger", c.dagger);
  f("dagger_beta", c.dagger_beta);
  f("dagger_noise", c.dagger_noise);
  f("dagger_keep_failures", c.dagger_keep_failures);
}

/// Sets the field `name` of `config` from `value` (as a number, true/false, or for
/// network.hidden widths joined by commas, "256,256,256"). network.inputs and .outputs belong
/// to the environment and cannot be set. Throws Error(kUsage) naming the field and the rule;
/// the caller validates the whole config afterwards.
void set_field(TrainConfig& config, const std::string& name, const std::string& value);

/// "name=value" → set_field(config, name, value). Throws Error(kUsage) on another form.
void set_field(TrainConfig& config, const std::string& assignment);

}  // namespace tsd::learning
