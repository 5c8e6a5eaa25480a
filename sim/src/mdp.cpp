#include "tsd/sim/mdp.hpp"

#include <fmt/format.h>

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

}  // namespace tsd::sim
