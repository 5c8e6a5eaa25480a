#include "tsd/sim/scripted_pusher.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "footprint.hpp"
#include "tsd/geometry/footprint_space.hpp"
#include "tsd/sim/mdp.hpp"

namespace tsd::sim {
namespace {

double angle_of(Vec2 v) {
  return std::atan2(v.y, v.x);
}

}  // namespace

bool ScriptedPusher::clear_of(Pose pallet, Vec2 from, Vec2 to) const {
  const double keep = 0.5 * std::hypot(sim_.robot_length_m, sim_.robot_width_m) + 0.05;
  const Vec2 ax = heading(pallet.theta);
  const double n = std::max(1.0, std::ceil(distance(from, to) / 0.05));
  for (double i = 0; i <= n; ++i) {
    const Vec2 q = from + (i / n) * (to - from) - pallet.p;
    const double dx = std::max(std::abs(dot(q, ax)) - sim_.pallet_length_m / 2, 0.0);
    const double dy = std::max(std::abs(cross(ax, q)) - sim_.pallet_width_m / 2, 0.0);
    if (std::hypot(dx, dy) < keep) return false;
  }
  return true;
}

ScriptedPusher::ScriptedPusher(const SimConfig& sim, const ScriptedPusherConfig& config)
    : sim_(sim), config_(config) {}

void ScriptedPusher::set_walls(std::vector<Ring> walls) {
  walls_ = std::move(walls);
  pallet_space_.reset();
  if (walls_.empty()) return;
  geometry::PolygonData polygon{walls_.front(), {walls_.begin() + 1, walls_.end()}};
  pallet_space_ = std::make_shared<const geometry::FootprintSpace>(polygon, sim_.pallet_length_m,
                                                                   sim_.pallet_width_m, 0.0);
}

bool ScriptedPusher::turns_through(Pose from, double turn, int first) const {
  for (int k = first; k <= 8 && pallet_space_; ++k) {
    if (!pallet_space_->pose_free({from.p, from.theta + turn * k / 8}, config_.align_fit_gap_m)) {
      return false;
    }
  }
  return true;
}

bool ScriptedPusher::can_stand(Vec2 robot, Vec2 stand, double keep) const {
  return walls_.empty() ||
         (detail::clear_inside(walls_, stand, keep) && detail::sees(walls_, robot, stand));
}

std::size_t ScriptedPusher::drive_towards(Pose robot, Vec2 target) const {
  const double err = wrap_angle(angle_of(target - robot.p) - robot.theta);
  // Arcs (FL/FR) turn on a 0.3 m radius: near the target they would circle it, so turn in place.
  const bool near = distance(robot.p, target) < 2 * sim_.robot_length_m + 0.3;
  if (std::abs(err) > (near ? config_.straight_rad * 2 : config_.turn_in_place_rad)) {
    return err > 0 ? kLT : kRT;
  }
  if (std::abs(err) > config_.straight_rad) return err > 0 ? kFL : kFR;
  return kF;
}

Vec2 ScriptedPusher::goal_axis(Vec2 goal, double goal_heading) const {
  const Vec2 axis = heading(goal_heading);
  return dot(axis, goal - leg_from_) < 0 ? -1.0 * axis : axis;
}

std::optional<Vec2> ScriptedPusher::approach_point(Pose pallet, Vec2 goal, double goal_heading) {
  if (!(goal.x == last_goal_.x && goal.y == last_goal_.y)) {
    last_goal_ = goal;
    leg_from_ = pallet.p;
    approached_ = rotating_ = pivoting_ = false;
  }
  if (approached_) return std::nullopt;
  const Vec2 axis = goal_axis(goal, goal_heading);
  const Vec2 pre = goal - config_.align_approach_m * axis;
  const bool on_line = std::abs(cross(axis, pallet.p - goal)) < config_.align_line_m;
  // Lined up from here once on the line or there, or when there is no room there.
  const bool room = walls_.empty() ||
                    detail::clear_inside(
                        walls_, pre, 0.5 * std::hypot(sim_.pallet_length_m, sim_.pallet_width_m));
  if (on_line || !room || distance(pallet.p, pre) < config_.align_line_m) {
    approached_ = true;
    return std::nullopt;
  }
  return pre;
}

ScriptedPusher::Aligned ScriptedPusher::aligned(Pose robot, Pose pallet, Vec2 goal,
                                                double goal_heading, double inner) {
  // The line through the goal along its heading, directed the way the leg goes.
  const Vec2 axis = goal_axis(goal, goal_heading);
  // (Never beyond the goal: a pallet that passes it to one side comes back to it.)
  const Vec2 target =
      goal + std::min(dot(pallet.p - goal, axis) + config_.align_lookahead_m, 0.0) * axis;
  const Vec2 off = target - pallet.p;
  const Vec2 want = (1.0 / std::max(norm(off), 1e-9)) * off;
  // The pallet's long axis off the goal's, modulo π.
  const double turn = wrap_angle(2 * (goal_heading - pallet.theta)) / 2;
  rotating_ = std::abs(turn) > (rotating_ ? config_.align_done_rad : config_.align_start_rad);
  const Vec2 ax = heading(pallet.theta);
  const Vec2 side = heading(pallet.theta + 1.5707963267948966);
  // The end that leads: the one nearer the way, the other once clearly nearer (in a corner the
  // way can be square to the pallet).
  Vec2 lead = lead_forward_ ? ax : -1.0 * ax;
  if (dot(-1.0 * lead, want) > dot(lead, want) + config_.lead_switch) {
    lead_forward_ = !lead_forward_;
    lead = -1.0 * lead;
  }
  if (rotating_) {
    // Turn it: push a long face square to it near an end, so the push's moment beats the floor's
    // (ends and faces that turn it the right way: +end from −side or −end from +side for
    // counter-clockwise); of the two, the push that also goes the way the pallet should.
    const double end = config_.align_end_frac * sim_.pallet_length_m / 2;
    const double sign = turn > 0 ? 1.0 : -1.0;
    const Vec2 push_a = sign * side;   // at the +x end
    const Vec2 push_b = -sign * side;  // at the −x end
    // Where the robot stands to push there, and whether it has room (it knows no walls: yes).
    const double back = sim_.pallet_width_m / 2 + sim_.robot_length_m / 2 + config_.stage_gap_m;
    const double keep = sim_.robot_width_m / 2;
    auto room = [&](Vec2 origin, Vec2 u) { return can_stand(robot.p, origin - back * u, keep); };
    const Vec2 at_a = pallet.p + end * ax;
    const Vec2 at_b = pallet.p - end * ax;
    // (And only where the pallet itself can turn there: a corner as narrow as the L's jams it.)
    const bool turns = std::abs(turn) <= config_.align_pivot_rad || turns_through(pallet, turn, 1);
    const bool room_a = turns && room(at_a, push_a);
    const bool room_b = turns && room(at_b, push_b);
    if (room_a || room_b) {
      const bool a = room_a && (!room_b || dot(push_a, want) >= dot(push_b, want));
      const Vec2 u = a ? push_a : push_b;
      const Vec2 origin = a ? at_a : at_b;
      return {u, origin, sim_.pallet_width_m / 2, origin + config_.aim_ahead_m * u};
    }
  }
  // No room to turn it from the side (a corridor about as wide as the pallet): turn it by
  // pushing the trailing face off its centre, on the side that brings the leading end round to
  // the way the leg goes (not modulo π: in a corner the other way sends the trailing end into a
  // wall). On the friction joint (friction_grid 1) only a push with the robot's face on the
  // pallet's corner turns it (the floor's moment limit), and as it slides only that of the last
  // centimetres: otherwise only as the push sets it moving (act() starts such a push again,
  // align_restart_*); one nearer the axis moves it without turning it. The same pushes keep it
  // `inner` off the goal's line (before a narrow turn): turned towards there.
  const double aside = cross(axis, pallet.p - goal) - inner;  // m, left of the line kept: +
  const double beyond = std::max(std::abs(aside) - config_.align_track_dead_m, 0.0);
  const double track =
      inner == 0.0
          ? 0.0
          : std::copysign(std::min(config_.align_track_gain * beyond, config_.align_track_rad),
                          aside);
  if ((rotating_ || track != 0.0) && !walls_.empty()) {
    const double swing = wrap_angle(angle_of(axis) - track - angle_of(lead));
    // (Never a half turn: a leading end against the way is the pallet pushed back, lined up.)
    pivoting_ =
        std::abs(swing) > (pivoting_ ? config_.align_pivot_done_rad : config_.align_pivot_rad) &&
        std::abs(swing) < kMaxPivotRad;
    if (pivoting_) {
      // The robot stands o off the axis on side n, to the right of the leading end for a turn
      // counter-clockwise (swing > 0), to its left for one clockwise: as far off as it has room
      // for (its face then on the pallet's corner), and in its sight.
      const Vec2 n = (swing > 0 ? -1.0 : 1.0) * heading(angle_of(lead) + 1.5707963267948966);
      const double back = sim_.pallet_length_m / 2 + sim_.robot_length_m / 2 + config_.stage_gap_m;
      for (double o = config_.align_pivot_offset_m; o >= config_.align_pivot_min_m - 1e-9;
           o -= config_.align_pivot_step_m) {
        const Vec2 origin = pallet.p + o * n;
        const Vec2 stand = origin - back * lead;
        if (can_stand(robot.p, stand, sim_.robot_width_m / 2 + config_.align_fit_gap_m)) {
          // (Turned a little towards that side, so that its face meets the pallet's corner.)
          const double tilt = (swing > 0 ? -1.0 : 1.0) * config_.align_pivot_aim_rad;
          return {lead, origin, sim_.pallet_length_m / 2,
                  origin + config_.aim_ahead_m * heading(angle_of(lead) + tilt), true};
        }
      }
      // No room on that side: push it end first away from it, to make some.
      return {lead, pallet.p, sim_.pallet_length_m / 2,
              pallet.p +
                  config_.aim_ahead_m *
                      heading(angle_of(lead) + (swing > 0 ? 1.0 : -1.0) * config_.align_steer_rad)};
    }
  }
  // Lined up: push the end away from the goal, steering the push towards the line (on the
  // joint the floor holds the pallet's heading; on the grid the pallet turns with the push).
  const double e = wrap_angle(angle_of(want) - angle_of(lead));
  const double steer = std::clamp(e, -config_.align_steer_rad, config_.align_steer_rad);
  return {lead, pallet.p, sim_.pallet_length_m / 2,
          pallet.p + config_.aim_ahead_m * heading(angle_of(lead) + steer)};
}

bool ScriptedPusher::turns_at(Vec2 goal, double goal_heading, double next_heading) {
  // (Asked every step, about the goal and the turn ahead: the last answers are kept.)
  for (const TurnsAt& c : turns_cache_) {
    if (goal.x == c.at.p.x && goal.y == c.at.p.y && goal_heading == c.at.theta &&
        next_heading == c.next_rad) {
      return c.turns;
    }
  }
  const bool turns =
      turns_through({goal, goal_heading}, wrap_angle(2 * (next_heading - goal_heading)) / 2, 0);
  turns_cache_[turns_next_slot_] = {{goal, goal_heading}, next_heading, turns};
  turns_next_slot_ = (turns_next_slot_ + 1) % turns_cache_.size();
  return turns;
}

std::size_t ScriptedPusher::act(Pose robot, Pose pallet, Vec2 goal, double goal_heading,
                                std::optional<Pose> next, std::optional<TurnAhead> turn) {
  // Stuck against something it does not see (a wall across its way round): back off, then go
  // round the other way for a while.
  ++steps_;
  if (steps_ % kStuckCheck == 0) {
    const bool still =
        distance(robot.p, last_check_.p) < 0.03 &&
        std::abs(wrap_angle(robot.theta - last_check_.theta)) < 0.2;  // turning is not stuck
    if (!pushing_ && still) back_off();
    last_check_ = robot;
  }
  if (steps_ < backoff_until_) return kB;
  // A goal where the pallet cannot turn to the next heading: handed over early (and for good).
  if (next && std::isfinite(goal_heading) && std::isfinite(next->theta)) {
    const bool handed = goal.x == ahead_of_.x && goal.y == ahead_of_.y;
    if (handed || (distance(pallet.p, goal) < config_.align_ahead_m &&
                   !turns_at(goal, goal_heading, next->theta))) {
      ahead_of_ = goal;
      goal = next->p;
      goal_heading = next->theta;
    }
  }
  // Off the goal's line: first (as with no heading) to a point on it before the goal.
  if (std::isfinite(goal_heading)) {
    if (const auto pre = approach_point(pallet, goal, goal_heading)) {
      goal = *pre;
      goal_heading = NAN;
    }
  }
  // Before a turn it cannot make in place: the pallet kept towards its inside (the side the
  // route turns to from the way it comes in, the turn's heading directed from where this leg
  // began, so that it holds past the turn's point too).
  double inner = 0.0;
  if (turn && std::isfinite(goal_heading) && std::isfinite(turn->at.theta) &&
      std::isfinite(turn->to_rad) && !turns_at(turn->at.p, turn->at.theta, turn->to_rad)) {
    Vec2 in = heading(turn->at.theta);
    if (dot(in, turn->at.p - leg_from_) < 0) in = -1.0 * in;
    const Vec2 out = turn->towards - turn->at.p;
    if (norm(out) > 1e-9) inner = (cross(in, out) > 0 ? 1.0 : -1.0) * config_.align_inner_m;
  }
  const Vec2 to_goal = goal - pallet.p;
  const double d_goal = norm(to_goal);
  Vec2 u = d_goal > 1e-9 ? (1.0 / d_goal) * to_goal : heading(robot.theta);
  const bool with_heading = std::isfinite(goal_heading);
  Vec2 aim = pallet.p + config_.aim_ahead_m * u;
  Vec2 origin = pallet.p;  // the push line runs through here along u
  std::optional<double> face_m;
  bool corner_push = false;
  if (with_heading) {
    const Aligned a = aligned(robot, pallet, goal, goal_heading, inner);
    u = a.u;
    origin = a.origin;
    face_m = a.face_m;
    aim = a.aim;
    corner_push = a.corner;
  }
  // Where the push line meets the pallet's face (not its widest corner).
  const double face =
      face_m ? *face_m
             : detail::ray_exit(pallet.theta, sim_.pallet_length_m, sim_.pallet_width_m, u);
  const double contact = face + sim_.robot_length_m / 2;
  const Vec2 rel = robot.p - pallet.p;
  const double along = dot(robot.p - origin, u);      // negative: behind the pallet
  const double lateral = cross(u, robot.p - origin);  // signed offset from the push line
  const double heading_err = wrap_angle(angle_of(u) - robot.theta);

  // Push while behind the pallet, near its face, on the push line and facing the goal.
  const bool behind = along < -(contact - 0.08) && along > -(contact + config_.stage_gap_m + 0.1);
  const bool lined_up = std::abs(lateral) < config_.push_lateral_m &&
                        std::abs(heading_err) < config_.push_heading_rad;
  const Vec2 stage = origin - (contact + config_.stage_gap_m) * u;
  if (restage_ && distance(robot.p, stage) < 0.1 && std::abs(heading_err) < 0.25) {
    restage_ = false;
  }
  const bool was_pushing = pushing_;
  pushing_ = !restage_ && behind && lined_up && (pushing_ || std::abs(heading_err) < 0.25);
  if (pushing_ && !was_pushing) {
    push_since_ = steps_;
    push_from_m_ = d_goal;
    push_from_ = pallet;
    corner_window_.reset();
  }
  if (pushing_ && steps_ - push_since_ >= config_.push_window_steps) {
    // Along a heading a push may lead away from the goal for a while, or turn the pallet: it
    // must move it (a tenth of a radian counting as push_progress_m).
    const double progress = with_heading
                                ? distance(push_from_.p, pallet.p) +
                                      std::abs(wrap_angle(pallet.theta - push_from_.theta)) *
                                          config_.push_progress_m / 0.1
                                : push_from_m_ - d_goal;
    if (progress < config_.push_progress_m) {
      // Circling with the pallet rather than moving it: back off and line up again.
      pushing_ = false;
      restage_ = true;
      backoff_until_ = steps_ + 3;
      return kB;
    }
    push_since_ = steps_;
    push_from_m_ = d_goal;
    push_from_ = pallet;
  }
  // A push on the pallet's corner that has not turned it in align_restart_steps: broken off and
  // started again (a fresh window from the step it pushes again).
  if (pushing_ && corner_push) {
    if (!corner_window_) {
      corner_window_ = CornerWindow{steps_, pallet.theta};
    } else if (steps_ - corner_window_->since >= config_.align_restart_steps) {
      const bool turned = std::abs(wrap_angle(pallet.theta - corner_window_->from_rad)) >=
                          config_.align_restart_rad;
      if (!turned) {
        corner_window_.reset();
        backoff_until_ = steps_ + config_.align_restart_back_steps;
        return kB;
      }
      corner_window_ = CornerWindow{steps_, pallet.theta};
    }
  } else {
    corner_window_.reset();
  }
  if (pushing_) return drive_towards(robot, aim);

  // Otherwise get to the staging point behind the pallet: round the pallet on a circle that
  // clears it whatever its heading, then straight in along the push line.
  if (distance(robot.p, stage) < 0.1) {
    if (std::abs(heading_err) < 0.2) return kF;
    return heading_err > 0 ? kLT : kRT;
  }
  const double orbit = 0.5 * std::hypot(sim_.pallet_length_m, sim_.pallet_width_m) +
                       0.5 * std::hypot(sim_.robot_length_m, sim_.robot_width_m) +
                       config_.clear_gap_m;
  const double d_r = norm(rel);
  const double a_r = angle_of(rel);
  const double to_stage = wrap_angle(angle_of(stage - pallet.p) - a_r);
  // Along a heading (narrow places, where the way round may be through a wall): straight to
  // the staging point too whenever that way keeps clear of the pallet.
  if ((std::abs(to_stage) < 0.35 && along < 0) ||
      (with_heading && clear_of(pallet, robot.p, stage))) {
    escaping_ = false;
    return drive_towards(robot, stage);
  }
  // Too close to go round: out first (to the circle, so it does not dither on its edge),
  // reversing if the pallet is in front.
  escaping_ = d_r < orbit - 0.3 || (escaping_ && d_r < orbit - 0.1);
  if (escaping_) {
    if (dot(heading(robot.theta), -1.0 * rel) > 0) return kB;
    return drive_towards(robot, pallet.p + (orbit / std::max(d_r, 1e-6)) * rel);
  }
  if (d_r > orbit + 0.3) {
    const double way = steps_ < reverse_until_ && reversed_ ? -to_stage : to_stage;
    const double step = std::copysign(std::min(std::abs(to_stage), 0.6), way);
    return drive_towards(robot, pallet.p + orbit * heading(a_r + step));
  }
  // On the circle: follow its tangent towards the stage, steering back onto the radius.
  const double side =
      (to_stage > 0 ? 1.0 : -1.0) * (steps_ < reverse_until_ && reversed_ ? -1.0 : 1.0);
  const double correction = std::clamp(1.5 * (d_r - orbit), -0.8, 0.8);
  const double want = a_r + side * (1.5707963267948966 + correction);
  const double err = wrap_angle(want - robot.theta);
  if (std::abs(err) > config_.turn_in_place_rad) return err > 0 ? kLT : kRT;
  if (std::abs(err) > config_.straight_rad) return err > 0 ? kFL : kFR;
  return kF;
}

}  // namespace tsd::sim
