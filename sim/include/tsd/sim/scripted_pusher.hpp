#pragma once
// A hand-written geometric pushing controller over the same eight actions as the DQN. It sees
// the pallet's full pose (the DQN sees only the paper's robot-relative observation): go round
// the pallet to the side away from the goal, line up, push, correct, and back off to re-approach
// when the contact slides off. Given a heading for the pallet at the goal (routes planned for its
// rectangle, through doors), it first turns the pallet to that heading where it has room, then
// pushes it end first and steers the push onto the goal's line: the floor's friction (a moment
// limit of its own, PushWorld) keeps a pallet pushed near its axis from turning, so a push a
// little off the axis moves it sideways instead. Where there is no room to turn it from the side
// (a corridor about as wide as the pallet) it turns it by pushing the trailing face at its corner
// (started afresh while the pallet does not turn: such a push turns it as it sets it moving), and
// at a corner of such a corridor it makes that turn on the way in, aiming at the goal after.

#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "tsd/core/pose.hpp"
#include "tsd/sim/sim_config.hpp"
#include "tsd/sim/turn_ahead.hpp"

namespace tsd::geometry {
class FootprintSpace;
}

namespace tsd::sim {

/// Tuning of the scripted pusher, m and rad.
struct ScriptedPusherConfig {
  double stage_gap_m = 0.15;      ///< m, how far behind the contact point it lines up
  double clear_gap_m = 0.12;      ///< m, extra clearance kept from the pallet while going round it
  double aim_ahead_m = 1.0;       ///< m, it steers at a point this far ahead of the pallet's centre
  double push_lateral_m = 0.2;    ///< m, largest sideways offset from the push line to keep pushing
  double push_heading_rad = 0.6;  ///< rad, largest heading error to keep pushing
  /// rad, heading error below which it drives straight (on a floor that lets the pallet turn,
  /// the pallet follows the robot's heading: 0.08 steered it past a 1.0 m door's jambs)
  double straight_rad = 0.03;
  double turn_in_place_rad = 0.6;  ///< rad, heading error above which it turns in place
  /// Steps over which a push must bring the pallet push_progress_m nearer the goal; otherwise
  /// it stops, backs off and lines up again (a push off the pallet's centre turns it in circles).
  long push_window_steps = 25;
  double push_progress_m = 0.1;  ///< m
  /// m, with a goal heading: it steers the pallet at the point this far ahead of it on the line
  /// through the goal along that heading (pure pursuit), so that it arrives lined up.
  double align_lookahead_m = 0.8;
  double align_steer_rad = 0.45;  ///< rad, the most a push along the axis steers off it
  /// rad: the pallet is turned (pushed on a long face near an end) once its axis is this far
  /// off the goal's heading, until it is within align_done_rad; within align_start_rad the pushes
  /// along the axis steer it (on friction over a grid a turn from the side overshoots a tighter
  /// band, and the robot circled the pallet pushing it back and forth)
  double align_start_rad = 0.2;
  double align_done_rad = 0.08;  ///< rad
  double align_end_frac = 0.75;  ///< of the half length: where on a long face it pushes to turn
  /// rad: where it has no room to turn the pallet from the side, while it turns it (between
  /// align_start_rad and align_done_rad) or keeps it off the line before a narrow turn, and the
  /// leading end is more than this off the way, it pushes the trailing face align_pivot_offset_m
  /// off the axis (the walls hold it); a turn in place of more than this is made only where the
  /// pallet's rectangle fits all through
  double align_pivot_rad = 0.1;
  double align_pivot_done_rad = 0.03;  ///< rad, until within this
  double align_pivot_offset_m = 0.45;  ///< m, or as far as there is room, down to
  double align_pivot_min_m = 0.3;      ///< m (less: it first moves the pallet away from there)
  double align_pivot_aim_rad = 0.1;    ///< rad, the push turned that way (its face on the corner)
  double align_pivot_step_m = 0.05;    ///< m, the offsets tried between the two
  /// A push on the corner that has turned the pallet less than align_restart_rad (either way)
  /// after align_restart_steps control steps (from the step it began, the robot's last few
  /// centimetres to the pallet included) is broken off: the robot backs off
  /// align_restart_back_steps and pushes again. On the friction joint (friction_grid 1) the floor
  /// holds a pallet's turning apart from its sliding (force and moment limited each on its own),
  /// so a push whose contact is nearer the axis than the footprint's mean radius (0.39 m for the
  /// 1.2 × 0.8 m pallet, whose face reaches 0.4 m off its axis) turns a sliding pallet only while
  /// it sets it moving, pushing harder than the floor holds it back.
  long align_restart_steps = 10;      ///< control steps (0.2 s)
  double align_restart_rad = 0.03;    ///< rad
  long align_restart_back_steps = 2;  ///< control steps reversing
  /// m: the pallet (and the robot's place for a push on its corner) kept this clear of the walls
  /// when it checks where the pallet can turn
  double align_fit_gap_m = 0.02;
  /// The other end leads once it points the way the pallet should go by this much more (a
  /// difference of cosines): so that the leading end does not flip back and forth.
  double lead_switch = 0.3;
  /// m: within this of a goal where the pallet cannot turn to the next goal's heading, it pushes
  /// the pallet towards the next goal already
  double align_ahead_m = 3.0;
  /// m: before a turn it cannot make in place, it keeps the pallet this far off the goal's line
  /// towards the inside of the turn, turning it towards there by align_track_gain per metre off
  /// (at most align_track_rad; within align_track_dead_m it is on the line)
  double align_inner_m = 0.2;
  double align_track_gain = 1.0;     ///< rad per m
  double align_track_rad = 0.15;     ///< rad
  double align_track_dead_m = 0.02;  ///< m
  /// m: a pallet more than align_line_m off the goal's line is first pushed (as with no
  /// heading) to the point align_approach_m before the goal on it
  double align_line_m = 0.2;
  double align_approach_m = 1.5;  ///< m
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
    push_from_ = {};
    leg_from_ = {};
    last_goal_ = {NAN, NAN};
    lead_forward_ = true;
    rotating_ = approached_ = pivoting_ = false;
    corner_window_.reset();
    ahead_of_ = {NAN, NAN};
    turns_cache_ = {};
    turns_next_slot_ = 0;
    last_check_ = {};
  }
  /// The walls, when it may know them (copied): it then turns the pallet only where it has
  /// room beside it (in a corridor about as wide as the pallet, the walls line it up).
  void set_walls(std::vector<Ring> walls);
  /// The action (eq. 4 index) for the current poses and goal. With a finite `goal_heading`
  /// (rad, the pallet's long axis at the goal, modulo π), it pushes the pallet end first, on the
  /// face square to its long axis, and steers it onto the line through the goal along that
  /// heading, so that it arrives lined up (through a door it fits only lengthwise).
  /// Given also the sub-goal after this one (`next`, its heading as theta), a goal where the pallet
  /// has no room to turn to the next heading is handed over early: within align_ahead_m of it
  /// the pallet is already pushed towards the next, so that it turns while it still moves (in a
  /// corner as narrow as the pallet, a pallet stopped at the goal is wedged).
  /// Given the route's next turn (`turn`: where, the headings before and after it, the
  /// sub-goal after it) where the pallet cannot be turned in place, it keeps the pallet
  /// align_inner_m towards the inside of that turn on its way there, by pushes on its corner: a
  /// pallet that comes into such a corner along the outer wall is wedged in it.
  std::size_t act(Pose robot, Pose pallet, Vec2 goal, double goal_heading = NAN,
                  std::optional<Pose> next = std::nullopt,
                  std::optional<TurnAhead> turn = std::nullopt);

 private:
  std::size_t drive_towards(Pose robot, Vec2 target) const;
  /// Whether the robot's footprint (as a disc) keeps 5 cm clear of the pallet all the way from
  /// `from` to `to`.
  bool clear_of(Pose pallet, Vec2 from, Vec2 to) const;
  /// With a goal heading: the pallet's end that should lead (unit, along its long axis) and the
  /// point a push steers at: first turning it on the spot until its axis is within
  /// align_done_rad of the heading (where it has no room for that, by pushes on its trailing
  /// corner), then pushing it end first.
  struct Aligned {
    Vec2 u;               ///< the way it pushes (unit)
    Vec2 origin;          ///< the push line runs through here along u...
    double face_m;        ///< ...and meets the pallet's face this far behind it
    Vec2 aim;             ///< where a push steers
    bool corner = false;  ///< a push on the trailing face's corner, to turn the pallet
  };
  /// `inner`: m, the line it keeps the pallet on, off the goal's to its left (+) or right (−).
  Aligned aligned(Pose robot, Pose pallet, Vec2 goal, double goal_heading, double inner);
  /// The goal's heading as a unit vector the way the leg goes (from where it began).
  Vec2 goal_axis(Vec2 goal, double goal_heading) const;
  /// Whether the pallet, at `goal` with `goal_heading`, has room there to turn to `next_heading`.
  bool turns_at(Vec2 goal, double goal_heading, double next_heading);
  /// Whether the pallet's rectangle, align_fit_gap_m clear of the walls, fits at every eighth of
  /// a turn by `turn` rad from `from` (from the `first` eighth on; yes with no walls).
  bool turns_through(Pose from, double turn, int first) const;
  /// Whether the robot can stand at `stand` (`keep` m clear of the walls) and sees it from
  /// `robot` (not beyond a wall, in the next room through a door); yes with no walls.
  bool can_stand(Vec2 robot, Vec2 stand, double keep) const;
  /// Starts a leg at a new goal; while the pallet is more than align_line_m off the goal's
  /// line, the point align_approach_m before the goal on it, where there is room (once on the
  /// line, none for the rest of the leg).
  std::optional<Vec2> approach_point(Pose pallet, Vec2 goal, double goal_heading);
  SimConfig sim_;
  ScriptedPusherConfig config_;
  std::vector<Ring> walls_;  ///< none: it assumes room everywhere
  /// The pallet's rectangle against walls_ (none without walls).
  std::shared_ptr<const geometry::FootprintSpace> pallet_space_;
  /// Steps between checks that the robot is still getting somewhere.
  static constexpr long kStuckCheck = 10;
  /// rad: the most a push off the axis turns the leading end by (a pallet facing the other way
  /// is pushed back lined up, not turned round).
  static constexpr double kMaxPivotRad = 2.2;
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
  Pose push_from_;            ///< with a goal heading: the pallet's pose then
  // With a goal heading.
  Vec2 last_goal_{NAN, NAN};  ///< the goal of the last call (a new one starts a leg)
  Vec2 leg_from_;             ///< where the pallet was when the leg began
  bool lead_forward_ = true;  ///< the pallet's +x end leads
  bool rotating_ = false;     ///< turning the pallet to the goal's heading
  bool approached_ = false;   ///< on the goal's line (or no room to get there) this leg
  Vec2 ahead_of_{NAN, NAN};   ///< the goal last handed over early (to the next one)
  /// turns_at's last answers: where, the headings, whether the pallet turns there.
  struct TurnsAt {
    Pose at{{NAN, NAN}, NAN};
    double next_rad = NAN;
    bool turns = true;
  };
  std::array<TurnsAt, 2> turns_cache_{};
  std::size_t turns_next_slot_ = 0;
  bool pivoting_ = false;  ///< turning it by pushes off its axis
  /// A push on the pallet's corner under way: the step its window began, the pallet's heading
  /// then (rad).
  struct CornerWindow {
    long since = 0;
    double from_rad = 0.0;
  };
  std::optional<CornerWindow> corner_window_;
};

}  // namespace tsd::sim
