#include "tsd/sim/scripted_pusher.hpp"

#include <algorithm>
#include <cmath>

#include "footprint.hpp"
#include "tsd/sim/mdp.hpp"

namespace tsd::sim {
namespace {

double angle_of(Vec2 v) {
  return std::atan2(v.y, v.x);
}

}  // namespace

ScriptedPusher::ScriptedPusher(const SimConfig& sim, const ScriptedPusherConfig& config)
    : sim_(sim), config_(config) {}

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

std::size_t ScriptedPusher::act(Pose robot, Pose pallet, Vec2 goal) {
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
  const Vec2 to_goal = goal - pallet.p;
  const double d_goal = norm(to_goal);
  const Vec2 u = d_goal > 1e-9 ? (1.0 / d_goal) * to_goal : heading(robot.theta);
  // Where the push line meets the pallet's face (not its widest corner).
  const double face = detail::ray_exit(pallet.theta, sim_.pallet_length_m, sim_.pallet_width_m, u);
  const double contact = face + sim_.robot_length_m / 2;
  const Vec2 rel = robot.p - pallet.p;
  const double along = dot(rel, u);      // negative: behind the pallet
  const double lateral = cross(u, rel);  // signed offset from the push line
  const double heading_err = wrap_angle(angle_of(u) - robot.theta);

  // Push while behind the pallet, near its face, on the push line and facing the goal.
  const bool behind = along < -(contact - 0.08) && along > -(contact + config_.stage_gap_m + 0.1);
  const bool lined_up = std::abs(lateral) < config_.push_lateral_m &&
                        std::abs(heading_err) < config_.push_heading_rad;
  const Vec2 stage = pallet.p - (contact + config_.stage_gap_m) * u;
  if (restage_ && distance(robot.p, stage) < 0.1 && std::abs(heading_err) < 0.25) {
    restage_ = false;
  }
  const bool was_pushing = pushing_;
  pushing_ = !restage_ && behind && lined_up && (pushing_ || std::abs(heading_err) < 0.25);
  if (pushing_ && !was_pushing) {
    push_since_ = steps_;
    push_from_m_ = d_goal;
  }
  if (pushing_ && steps_ - push_since_ >= config_.push_window_steps) {
    if (push_from_m_ - d_goal < config_.push_progress_m) {
      // Circling with the pallet rather than moving it: back off and line up again.
      pushing_ = false;
      restage_ = true;
      backoff_until_ = steps_ + 3;
      return kB;
    }
    push_since_ = steps_;
    push_from_m_ = d_goal;
  }
  if (pushing_) return drive_towards(robot, pallet.p + config_.aim_ahead_m * u);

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
  if (std::abs(to_stage) < 0.35 && along < 0) {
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
