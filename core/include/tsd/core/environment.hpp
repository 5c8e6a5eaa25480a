#pragma once
// The reinforcement-learning environment seam, in Gymnasium's terms, with plain types only:
// the simulator implements it, the learner uses it, and neither knows the other.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace tsd {

/// What one step returned.
struct StepOutcome {
  std::vector<float> observation;  ///< the next observation
  double reward = 0.0;
  bool terminated = false;  ///< the episode ended by the MDP (success or failure)
  bool truncated = false;   ///< the episode was cut by the step limit
  std::string reason;       ///< why it ended ("success", "step_limit", …), empty while running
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

}  // namespace tsd
