#pragma once
// The paper's MDP (section 5.2): actions eq. (4), observation eqs. (2)–(3), reward eq. (5).

#include <array>
#include <cmath>
#include <optional>
#include <vector>

#include "tsd/core/pose.hpp"
#include "tsd/sim/turn_ahead.hpp"

namespace tsd::sim {

/// How "near a wall" (the collision terms of eq. 5) is decided.
enum class WallTest {
  /// Our default: a body's footprint within ε_margin of any wall (touching included). Works on
  /// any map; the literal tests below can never fire for bodies this size (see paper-mapping).
  kFootprint,
  /// Eq. (5) as printed: ‖p − p_g‖₁ > L/2 − ε_margin, centre positions, SLE only.
  kPaperL1,
  /// The square's own norm: ‖p − p_g‖∞ > L/2 − ε_margin, centre positions, SLE only.
  kPaperLinf,
};

/// Parameters of the MDP, Tables 1 and 2 and section 7.1 of the paper.
struct MdpConfig {
  double v_trans_mps = 0.3;    ///< m/s, Table 1
  double v_rot_radps = 1.0;    ///< rad/s, Table 1
  double eps_success_m = 0.3;  ///< m, section 7.1
  double eps_margin_m = 0.1;   ///< m, section 7.1
  double r_success = 1.0;      ///< Table 1
  double r_collision = -0.05;  ///< Table 1
  double w1 = 1.0;             ///< weight of Δd(goal, object), Table 1
  double w2 = 0.1;             ///< weight of Δd(robot, object), Table 1
  int max_steps = 1000;        ///< T_step, Table 2
  int frames = 3;              ///< frames stacked, eq. (3)
  WallTest wall_test = WallTest::kFootprint;
  bool terminate_on_collision = false;  ///< end the episode when a collision term fires
  double sle_side_m = NAN;              ///< m, L of the literal wall tests (SLE only)
  /// Ours, beside the paper's observation (a separate model: docs/paper-mapping.md, "goal
  /// headings"): each frame also holds the pallet's long axis in the robot's frame and, for a
  /// goal with a heading, that heading relative to the axis (heading_features); such a goal is
  /// reached only with the axis within eps_heading_rad of it, and eq. (5)'s progress term gains
  /// w_heading times how much a step brought the axis nearer it. False: the paper's MDP.
  bool observe_heading = false;
  /// Ours, with observe_heading: a goal without a heading shows the pallet's axis too
  /// ([cos 2φ, sin 2φ, 0, 0, 0]), as a model imitating the scripted pusher needs (the pusher
  /// reads the axis for every goal). False: all five 0 for such a goal.
  bool observe_axis_always = false;
  double eps_heading_rad = 0.15;  ///< rad, modulo π
  double w_heading = 0.3;         ///< per rad of the axis' error
  /// Ours, with observe_heading (a separate model: docs/paper-mapping.md, "The route ahead and
  /// the walls"): each frame also holds route_features (the sub-goal after the goal and the
  /// route's next turn, as the scripted pusher is told them) and wall_rays range readings from
  /// the pallet's centre (wall_ranges, the first straight ahead of the robot), what the pusher
  /// reads of the walls. False: none of them.
  bool observe_route = false;
  int wall_rays = 8;          ///< readings per frame, with observe_route
  double wall_range_m = 3.0;  ///< m, a reading's cap
  /// m, the cap of route_features' distances: a turn farther on looks the same (training's legs
  /// are at most 4 m, its corridors' 7 m; a network meets no farther one there)
  double route_range_m = 4.0;

  /// Throws Error(kUsage) naming the field, its value and the rule.
  void validate() const;
};

/// The eight actions of eq. (4), in its order.
enum Action : std::size_t { kB, kF, kLT, kRT, kFL, kFR, kBL, kBR, kActionCount };

/// Names as in eq. (4): "B", "F", "LT", "RT", "FL", "FR", "BL", "BR".
const char* action_name(std::size_t a);

/// The command of action `a`: forward speed (m/s) and turn rate counter-clockwise (rad/s).
/// Eq. (4) writes "left turn" as [0, −v_rot/2], so its ω is positive clockwise; we negate it so
/// that left turns turn left. Pure turns run at v_rot/2.
struct Command {
  double v;
  double omega;
};
Command command_of(std::size_t a, const MdpConfig& mdp);

/// Eq. (5) for one step from (robot0, object0) to (robot1, object1), positions in m, towards
/// `goal`, with the wall terms already decided; `reached`: the object is within ε_success of
/// the goal (the success term).
struct StepReward {
  double reward = 0.0;
  bool reached = false;
};
/// With a goal heading (observe_heading): the pallet axis' error before and after the step,
/// rad (axis_error), NaN for a goal without one (the paper's reward).
StepReward step_reward(Vec2 robot0, Vec2 object0, Vec2 robot1, Vec2 object1, Vec2 goal,
                       bool object_near_wall, bool robot_near_wall, const MdpConfig& mdp,
                       double axis_error0 = NAN, double axis_error1 = NAN);

/// rad in [0, π/2]: how far the pallet's long axis (heading `pallet_theta`) is from `heading`,
/// modulo π (the pallet is the same turned half round); NaN when `heading` is NaN.
double axis_error(double pallet_theta, double heading);

/// Eq. (2): [d(r,o), d(r,g), cos θ(r,o), sin θ(r,o), cos θ(r,g), sin θ(r,g)], distances in m,
/// bearings in the robot's frame (0 = straight ahead, positive to the left).
std::array<float, 6> frame_observation(Pose robot, Vec2 object, Vec2 goal);

/// Values per frame: 6 of eq. (2), heading_features' 5 with observe_heading, and
/// route_features' 12 and wall_rays readings with observe_route.
std::size_t frame_size(const MdpConfig& mdp);

/// Ours, appended to eq. (2) with observe_heading: [cos 2φ, sin 2φ, 1, cos 2ψ, sin 2ψ] for a goal
/// with a heading, φ the pallet's long axis in the robot's frame, ψ the goal heading less the
/// axis (both modulo π, hence the doubled angles); for a goal without one all 0, or with
/// `axis_always` [cos 2φ, sin 2φ, 0, 0, 0].
std::array<float, 5> heading_features(Pose robot, double pallet_theta, double goal_heading,
                                      bool axis_always = false);

/// Ours, with observe_route: [1, d(r,n), cos/sin bearing(r,n), cos/sin 2(heading of n − pallet
/// axis)] for the sub-goal after the goal, n (the last two 0 when it has no heading), then the
/// same for the route's next turn (its sub-goal, and the heading after it); all six 0 for one
/// there is not. Distances in m, capped at `range_m`; bearings in the robot's frame.
std::array<float, 12> route_features(Pose robot, double pallet_theta,
                                     const std::optional<Pose>& after,
                                     const std::optional<TurnAhead>& turn,
                                     double range_m = INFINITY);

}  // namespace tsd::sim
