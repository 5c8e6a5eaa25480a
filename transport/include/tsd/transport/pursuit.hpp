#pragma once
// Going past the paper: pursuing the route instead of stopping at each sub-goal. The policy is
// shown a goal that moves along the route ahead of the pallet (a "carrot", as a pure-pursuit
// path follower uses), so the pallet is pushed on without a hand-over at every way-point.

#include <cstddef>
#include <vector>

#include "tsd/core/vec2.hpp"

namespace tsd::transport {

/// How the moving goal is placed.
struct Pursuit {
  /// m, how far along the route, beyond the pallet's nearest point on it, the goal is shown.
  /// 0: off (the sub-goal itself, the paper's Algorithm 5).
  double lookahead_m = 0.0;
  /// The goal is also moved towards the route by this many times the pallet's distance from
  /// it (dimensionless), so a pallet that drifts off the route is steered back more sharply
  /// than the lookahead alone would (the policy corrects small bearings at a distance poorly).
  double gain = 1.0;

  bool on() const { return lookahead_m > 0; }
  /// Throws Error(kUsage) naming the flag, its value and the rule.
  void validate() const;
};

/// The goal shown to the policy while sub-goal k is in force. The route runs from `from`
/// (where the leg to sub-goal k began) through subgoals[k], subgoals[k+1], …; the pallet's
/// foot is its nearest point on the leg from `from` to subgoals[k]. The goal is the point
/// `lookahead_m` beyond the foot along the route, plus gain × (foot − pallet); once the route
/// has less than lookahead_m left, it is the last sub-goal itself. (Off the route the goal is
/// farther than lookahead_m: about √(lookahead² + ((1 + gain)·offset)²).) With pursuit off,
/// subgoals[k].
Vec2 pursuit_goal(const std::vector<Vec2>& subgoals, std::size_t k, Vec2 from, Vec2 pallet,
                  const Pursuit& pursuit);

/// Whether the pallet has moved on to the leg after sub-goal k: it is at least as near that
/// leg as the one leading to sub-goal k, and its nearest point on it is past sub-goal k. Never
/// for the last sub-goal. At a turn sharper than 90° a pallet on the inside of the turn can
/// count as on the next leg before it reaches the way-point (by up to about its distance from
/// the route, more at a hairpin, where the legs lie side by side); the goal shown then moves on
/// by as much.
bool on_next_leg(const std::vector<Vec2>& subgoals, std::size_t k, Vec2 from, Vec2 pallet);

}  // namespace tsd::transport
