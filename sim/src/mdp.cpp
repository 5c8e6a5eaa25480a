#include "tsd/sim/mdp.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "tsd/core/error.hpp"

namespace tsd::sim {

void MdpConfig::validate() const {
  require_positive("v_trans_mps", v_trans_mps);
  require_positive("v_rot_radps", v_rot_radps);
  require_positive("eps_success_m", eps_success_m);
  if (!std::isfinite(eps_margin_m) || eps_margin_m < 0) {
    throw Error(ErrorKind::kUsage, "eps_margin_m",
                fmt::format("must be ≥ 0, got {}", eps_margin_m));
  }
  if (max_steps < 1) {
    throw Error(ErrorKind::kUsage, "max_steps", fmt::format("must be ≥ 1, got {}", max_steps));
  }
  if (frames < 1 || frames > 16) {
    throw Error(ErrorKind::kUsage, "frames", fmt::format("must be in [1, 16], got {}", frames));
  }
  if (observe_heading) {
    require_positive("eps_heading_rad", eps_heading_rad);
    if (!std::isfinite(w_heading) || w_heading < 0) {
      throw Error(ErrorKind::kUsage, "w_heading", fmt::format("must be ≥ 0, got {}", w_heading));
    }
  }
  if (observe_route) {
    if (!observe_heading) {
      throw Error(ErrorKind::kUsage, "observe_route", "goes with observe_heading");
    }
    if (wall_rays < 1 || wall_rays > 64) {
      throw Error(ErrorKind::kUsage, "wall_rays",
                  fmt::format("must be in [1, 64], got {}", wall_rays));
    }
    require_positive("wall_range_m", wall_range_m);
    require_positive("route_range_m", route_range_m);
  }
  if (wall_test != WallTest::kFootprint && !(sle_side_m > 0)) {
    throw Error(ErrorKind::kUsage, "wall_test",
                "the paper's wall tests need the SLE side (sle_side_m)");
  }
}

const char* action_name(std::size_t a) {
  static const char* const kNames[] = {"B", "F", "LT", "RT", "FL", "FR", "BL", "BR"};
  return a < kActionCount ? kNames[a] : "?";
}

Command command_of(std::size_t a, const MdpConfig& mdp) {
  const double v = mdp.v_trans_mps;
  const double w = mdp.v_rot_radps;
  // Eq. (4) as [v, ω_paper]; ω_paper is clockwise-positive, so ω = −ω_paper.
  static constexpr double kTable[kActionCount][2] = {{-1, 0}, {1, 0}, {0, -0.5}, {0, 0.5},
                                                     {1, -1}, {1, 1}, {-1, -1},  {-1, 1}};
  return {kTable[a][0] * v, -kTable[a][1] * w};
}

StepReward step_reward(Vec2 robot0, Vec2 object0, Vec2 robot1, Vec2 object1, Vec2 goal,
                       bool object_near_wall, bool robot_near_wall, const MdpConfig& m,
                       double axis_error0, double axis_error1) {
  // In eq. (5)'s order: success, object at a wall, robot at a wall, else progress.
  const double d_og = distance(object1, goal);
  const bool headed = std::isfinite(axis_error1);
  if (d_og < m.eps_success_m && (!headed || axis_error1 < m.eps_heading_rad)) {
    return {m.r_success, true};
  }
  if (object_near_wall) return {2 * m.r_collision, false};
  if (robot_near_wall) return {m.r_collision, false};
  // Δd: how much closer this step brought the object to the goal and the robot to the object.
  const double dd_og = distance(object0, goal) - d_og;
  const double dd_ro = distance(robot0, object0) - distance(robot1, object1);
  const double dd_axis = headed && std::isfinite(axis_error0) ? axis_error0 - axis_error1 : 0.0;
  return {m.w1 * dd_og + m.w2 * dd_ro + m.w_heading * dd_axis, false};
}

double axis_error(double pallet_theta, double heading) {
  if (!std::isfinite(heading)) return NAN;
  return std::abs(wrap_angle(2 * (pallet_theta - heading))) / 2;
}

std::array<float, 6> frame_observation(Pose robot, Vec2 object, Vec2 goal) {
  const Vec2 to_o = to_local(object - robot.p, robot.theta);
  const Vec2 to_g = to_local(goal - robot.p, robot.theta);
  const double d_o = norm(to_o);
  const double d_g = norm(to_g);
  // A bearing to a point under the robot is undefined; call it straight ahead.
  const double a_o = d_o > 1e-9 ? std::atan2(to_o.y, to_o.x) : 0.0;
  const double a_g = d_g > 1e-9 ? std::atan2(to_g.y, to_g.x) : 0.0;
  return {static_cast<float>(d_o),           static_cast<float>(d_g),
          static_cast<float>(std::cos(a_o)), static_cast<float>(std::sin(a_o)),
          static_cast<float>(std::cos(a_g)), static_cast<float>(std::sin(a_g))};
}

std::size_t frame_size(const MdpConfig& mdp) {
  if (!mdp.observe_heading) return 6;
  return mdp.observe_route ? 11 + 12 + static_cast<std::size_t>(mdp.wall_rays) : 11;
}

std::array<float, 5> heading_features(Pose robot, double pallet_theta, double goal_heading,
                                      bool axis_always) {
  const double phi = 2 * (pallet_theta - robot.theta);
  // All 0 without a heading: the pallet's axis is only of use for one (and, measured, the
  // axis alone slows the learning of the paper's task: docs/results.md) — unless asked.
  if (!std::isfinite(goal_heading)) {
    if (!axis_always) return {0.0F, 0.0F, 0.0F, 0.0F, 0.0F};
    return {static_cast<float>(std::cos(phi)), static_cast<float>(std::sin(phi)), 0.0F, 0.0F, 0.0F};
  }
  const double psi = 2 * (goal_heading - pallet_theta);
  return {static_cast<float>(std::cos(phi)), static_cast<float>(std::sin(phi)), 1.0F,
          static_cast<float>(std::cos(psi)), static_cast<float>(std::sin(psi))};
}

namespace {

/// [1, d, cos/sin bearing, cos/sin 2(heading − axis)] of a point in the robot's frame.
void point_features(Pose robot, double pallet_theta, Vec2 at, double heading_rad, double range_m,
                    float* out) {
  const Vec2 v = to_local(at - robot.p, robot.theta);
  const double d = norm(v);
  const double a = d > 1e-9 ? std::atan2(v.y, v.x) : 0.0;
  out[0] = 1.0F;
  out[1] = static_cast<float>(std::min(d, range_m));
  out[2] = static_cast<float>(std::cos(a));
  out[3] = static_cast<float>(std::sin(a));
  if (std::isfinite(heading_rad)) {
    const double psi = 2 * (heading_rad - pallet_theta);
    out[4] = static_cast<float>(std::cos(psi));
    out[5] = static_cast<float>(std::sin(psi));
  }
}

}  // namespace

std::array<float, 12> route_features(Pose robot, double pallet_theta,
                                     const std::optional<Pose>& after,
                                     const std::optional<TurnAhead>& turn, double range_m) {
  std::array<float, 12> out{};
  if (after) point_features(robot, pallet_theta, after->p, after->theta, range_m, out.data());
  if (turn) point_features(robot, pallet_theta, turn->at.p, turn->to_rad, range_m, out.data() + 6);
  return out;
}

}  // namespace tsd::sim
