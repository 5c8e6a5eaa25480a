#pragma once
// A hand-written geometric pushing controller over the same eight actions as the DQN. It sees
// the pallet's full pose (the DQN sees only the paper's robot-relative observation): go round
// the pallet to the side away from the goal, line up, push, correct, and back off to re-approach
// when the contact slides off.

#include <cstddef>

#include "tsd/core/pose.hpp"
#include "tsd/sim/sim_config.hpp"

namespace tsd::sim {

/// Tuning of the scripted pusher, m and rad.
struct ScriptedPusherConfig {
  double stage_gap_m = 0.15;      ///< m, how far behind the contact point it lines up
  double clear_gap_m = 0.12;      ///< m, extra clearance kept from the pallet while going round it
  double aim_ahead_m = 1.0;       ///< m, it steers at a point this far ahead of the pallet's centre
  double push_lateral_m = 0.2;    ///< m, largest sideways offset from the push line to keep pushing
  double push_heading_rad = 0.6;  ///< rad, largest heading error to keep pushing
  double straight_rad = 0.08;     ///< rad, heading error below which it drives straight
  double turn_in_place_rad = 0.6;  ///< rad, heading error above which it turns in place
  /// Steps over which a push must bring the pallet push_progress_m nearer the goal; otherwise
  /// it stops, backs off and lines up again (a push off the pallet's centre turns it in circles).
  long push_window_steps = 25;
  double push_progress_m = 0.1;  ///< m
};

/// The controller; keeps a little state (whether it is pushing). Deterministic.
class ScriptedPusher {
 public:
  explicit ScriptedPusher(const SimConfig& sim, const ScriptedPusherConfig& config = {});
  /// Forgets the phase (call at each episode start).
  /// Told that the robot is stalled (against something it cannot see): backs off first, then
  /// goes round the other way, as when it finds itself stuck.
  void back_off() {
    backoff_until_ = steps_ + 5;
    reverse_until_ = steps_ + 5 + 6 * kStuckCheck;
    reversed_ = !reversed_;
  }
  void reset() {
    pushing_ = escaping_ = reversed_ = restage_ = false;
    steps_ = backoff_until_ = reverse_until_ = push_since_ = 0;
    push_from_m_ = 0.0;
    last_check_ = {};
  }
  /// The action (eq. 4 index) for the current poses and goal.
  std::size_t act(Pose robot, Pose pallet, Vec2 goal);

 private:
  std::size_t drive_towards(Pose robot, Vec2 target) const;
  SimConfig sim_;
  ScriptedPusherConfig config_;
  /// Steps between checks that the robot is still getting somewhere.
  static constexpr long kStuckCheck = 10;
  bool pushing_ = false;
  bool escaping_ = false;
  bool reversed_ = false;  ///< going round the pallet the other way
  long steps_ = 0;
  long backoff_until_ = 0;  ///< reverse until this step
  long reverse_until_ = 0;  ///< go round the other way until this step
  Pose last_check_;
  bool restage_ = false;      ///< a push made no progress: go back to the staging point first
  long push_since_ = 0;       ///< step at which the current progress window began
  double push_from_m_ = 0.0;  ///< m, the pallet's distance to the goal then
};

}  // namespace tsd::sim
