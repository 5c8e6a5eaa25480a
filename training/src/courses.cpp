#include "tsd/training/courses.hpp"

#include <fmt/format.h>

#include <cmath>
#include <random>

#include "tsd/core/error.hpp"
#include "tsd/geometry/generators.hpp"
#include "tsd/planning/planner.hpp"
#include "tsd/sim/rollout.hpp"
#include "tsd/transport/run_route.hpp"

namespace tsd::training {

void CourseSpec::validate() const {
  if (count < 0 || count > 100000) {
    throw Error(ErrorKind::kUsage, "courses", fmt::format("must be in [0, 100000], got {}", count));
  }
  if (min_legs < 1 || max_legs < min_legs || max_legs > 50) {
    throw Error(ErrorKind::kUsage, "course legs",
                fmt::format("need 1 ≤ min ≤ max ≤ 50, got {} to {}", min_legs, max_legs));
  }
  if (!(lmax_m > 0) || !std::isfinite(lmax_m) || !(turn_room_m >= 0) ||
      !std::isfinite(turn_room_m)) {
    throw Error(
        ErrorKind::kUsage, "course route",
        fmt::format("needs L_max > 0 and turn room ≥ 0, got {} and {} m", lmax_m, turn_room_m));
  }
  if (!(rooms_fraction >= 0 && rooms_fraction <= 1)) {
    throw Error(ErrorKind::kUsage, "course rooms",
                fmt::format("the share must be in [0, 1], got {}", rooms_fraction));
  }
  if (!(max_turn_deg >= 0 && max_turn_deg <= 180)) {
    throw Error(ErrorKind::kUsage, "course turns",
                fmt::format("must be in [0, 180]°, got {}", max_turn_deg));
  }
  if (!(min_width_m > 0) || !(max_width_m >= min_width_m) || !std::isfinite(max_width_m)) {
    throw Error(ErrorKind::kUsage, "course width",
                fmt::format("needs 0 < min ≤ max, got {} to {} m", min_width_m, max_width_m));
  }
}

std::vector<sim::Course> make_courses(const CourseSpec& spec) {
  spec.validate();
  std::vector<sim::Course> out;
  planning::PlannerConfig plan;
  plan.method = spec.footprint ? planning::Method::kFootprint : planning::Method::kPaper;
  plan.lmax_m = spec.lmax_m;
  plan.turn_room_m = spec.turn_room_m;
  for (std::uint64_t draw = 0; static_cast<int>(out.size()) < spec.count; ++draw) {
    if (draw > 100 * static_cast<std::uint64_t>(spec.count)) {
      throw Error(ErrorKind::kUsage, "courses",
                  fmt::format("only {} of {} corridors drawn had a route", out.size(), spec.count));
    }
    std::mt19937_64 rng(sim::episode_seed(spec.seed ^ 0xC0'C0'5EULL, draw));
    const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
    const double width = spec.min_width_m + u * (spec.max_width_m - spec.min_width_m);
    const int legs =
        spec.min_legs +
        static_cast<int>(rng() % static_cast<std::uint64_t>(spec.max_legs - spec.min_legs + 1));
    // (The coin only when asked for, so that the corridors of a spec without rooms stay those
    // drawn before rooms were.)
    const bool rooms = spec.rooms_fraction > 0 &&
                       static_cast<double>(rng() >> 11) * 0x1.0p-53 < spec.rooms_fraction;
    const geometry::Map map =
        rooms               ? geometry::make_random_rooms(rng(), 2 + static_cast<int>(rng() % 2))
        : spec.right_angles ? geometry::make_random_right_angled_corridor(rng(), legs, width)
                            : geometry::make_random_corridor(rng(), legs, width, spec.max_turn_deg);
    planning::PlanResult r = planning::plan_route(map, plan);
    if (!r.ok() && !spec.footprint) {
      planning::PlannerConfig fallback = plan;
      fallback.method = planning::Method::kAuto;
      r = planning::plan_route(map, fallback);
    }
    if (!r.ok() || r.route.subgoals.empty()) continue;
    sim::Course c;
    c.walls.push_back(r.route.workspace.outer);
    c.walls.insert(c.walls.end(), r.route.workspace.holes.begin(), r.route.workspace.holes.end());
    c.route = r.route.polyline();
    if (!r.route.subgoal_headings.empty()) {
      // The headings tsdtransport shows (the leg's direction before a headed stretch too).
      const std::vector<double> shown =
          transport::lengthwise(r.route.subgoals, r.route.subgoal_headings, r.route.start);
      c.headings.push_back(NAN);  // the start's
      c.headings.insert(c.headings.end(), shown.begin(), shown.end());
    }
    out.push_back(std::move(c));
  }
  return out;
}

std::shared_ptr<const std::vector<sim::Course>> default_courses(int count, std::uint64_t seed) {
  if (count == 0) return nullptr;
  CourseSpec spec;
  spec.count = count;
  spec.seed = seed;
  return std::make_shared<const std::vector<sim::Course>>(make_courses(spec));
}

}  // namespace tsd::training
