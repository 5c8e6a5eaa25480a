#pragma once
// The reinforcement-learning environment seam, in Gymnasium's terms, with plain types only:
// the simulator implements it, the learner uses it, and neither knows the other.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "tsd/core/ending.hpp"

namespace tsd {

/// What one step returned.
struct StepOutcome {
  std::vector<float> observation;  ///< the next observation
  double reward = 0.0;
  bool terminated = false;  ///< the episode ended by the MDP (success or failure)
  bool truncated = false;   ///< the episode was cut by the step limit
  Ending ending = Ending::kNone;  ///< why it ended; kNone while running
};

/// An episodic environment with a discrete action set.
class Environment {
 public:
  virtual ~Environment() = default;
  /// Number of observation entries.
  virtual std::size_t observation_size() const = 0;
  /// Number of discrete actions; actions are 0 .. action_count() − 1.
  virtual std::size_t action_count() const = 0;
  /// Starts a new episode; the same seed gives the same episode, bit for bit.
  virtual std::vector<float> reset(std::uint64_t seed) = 0;
  /// Applies `action` for one control period. Precondition: action < action_count().
  virtual StepOutcome step(std::size_t action) = 0;
};

/// What a step would have given had the goal been another one (hindsight relabelling).
struct Relabelled {
  std::vector<float> observation;  ///< the observation after the step
  double reward = 0.0;
  bool terminated = false;  ///< the other goal reached (or the MDP's own end)
};

/// Optional, beside Environment: an environment whose goal enters the observation and the
/// reward, so that an episode can be replayed as if it had aimed at a goal it reached on the way
/// (hindsight experience replay, Andrychowicz et al. 2017). States and goals are the
/// environment's own plain numbers; the learner only stores and hands them back.
class GoalEnvironment {
 public:
  virtual ~GoalEnvironment() = default;
  /// The state after the last reset or step: what relabel() needs of it.
  virtual std::vector<double> state() const = 0;
  /// The goal that `state` achieves (the object's position, for pushing).
  virtual std::vector<double> achieved_goal(std::span<const double> state) const = 0;
  /// Whether `state` counts as having reached `goal`.
  virtual bool reached(std::span<const double> state, std::span<const double> goal) const = 0;
  /// Step t of an episode (t ≥ 1) with `goal`: the observation after it and its reward.
  /// `states[0]` is the reset's state, `states[k]` the one after step k; only states[0..t]
  /// are read.
  virtual Relabelled relabel(std::span<const std::vector<double>> states, std::size_t t,
                             std::span<const double> goal) const = 0;
  /// The observation at the reset (`states[0]`) with `goal`.
  virtual std::vector<float> observe_start(std::span<const std::vector<double>> states,
                                           std::span<const double> goal) const = 0;
};

}  // namespace tsd
