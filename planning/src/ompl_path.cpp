#include "ompl_path.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace tsd::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

Vec2 as_vec2(const ob::State* s) {
  const auto* r = s->as<ob::RealVectorStateSpace::StateType>();
  return {r->values[0], r->values[1]};
}

/// Segments are checked exactly against the walls instead of by OMPL's sampling along them.
class SegmentValidator : public ob::MotionValidator {
 public:
  SegmentValidator(const ob::SpaceInformationPtr& si, const geometry::ClearanceMap& space)
      : ob::MotionValidator(si), space_(space) {}

  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    return space_.segment_clear(as_vec2(a), as_vec2(b));
  }

  bool checkMotion(const ob::State* a, const ob::State* b,
                   std::pair<ob::State*, double>& last) const override {
    if (checkMotion(a, b)) return true;
    // Bisect for the last valid fraction, which only some planners ask for.
    double lo = 0.0;
    double hi = 1.0;
    const Vec2 pa = as_vec2(a);
    const Vec2 pb = as_vec2(b);
    for (int i = 0; i < 20; ++i) {
      const double mid = 0.5 * (lo + hi);
      (space_.segment_clear(pa, pa + mid * (pb - pa)) ? lo : hi) = mid;
    }
    if (last.first != nullptr) si_->getStateSpace()->interpolate(a, b, lo, last.first);
    last.second = lo;
    return false;
  }

 private:
  const geometry::ClearanceMap& space_;
};

}  // namespace

std::optional<std::vector<Vec2>> ompl_path(const geometry::ClearanceMap& space, Vec2 start,
                                           Vec2 goal, const OmplOptions& options) {
  const int comp = space.component_of(start);
  if (comp < 0 || comp != space.component_of(goal)) return std::nullopt;
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(options.seed);

  auto state_space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  const auto& outer = space.components()[static_cast<std::size_t>(comp)].outer;
  bounds.setLow(0, outer[0].x);
  bounds.setHigh(0, outer[0].x);
  bounds.setLow(1, outer[0].y);
  bounds.setHigh(1, outer[0].y);
  for (Vec2 p : outer) {
    bounds.low[0] = std::min(bounds.low[0], p.x);
    bounds.high[0] = std::max(bounds.high[0], p.x);
    bounds.low[1] = std::min(bounds.low[1], p.y);
    bounds.high[1] = std::max(bounds.high[1], p.y);
  }
  state_space->setBounds(bounds);

  og::SimpleSetup ss(state_space);
  const ob::SpaceInformationPtr si = ss.getSpaceInformation();
  ss.setStateValidityChecker(
      [&space, comp](const ob::State* s) { return space.component_of(as_vec2(s)) == comp; });
  si->setMotionValidator(std::make_shared<SegmentValidator>(si, space));
  ob::ScopedState<> s(state_space);
  ob::ScopedState<> g(state_space);
  s[0] = start.x;
  s[1] = start.y;
  g[0] = goal.x;
  g[1] = goal.y;
  ss.setStartAndGoalStates(s, g);
  ss.getProblemDefinition()->setOptimizationObjective(
      std::make_shared<ob::PathLengthOptimizationObjective>(si));
  if (options.planner == OmplPlanner::kPrmStar) {
    ss.setPlanner(std::make_shared<og::PRMstar>(si));
  } else {
    ss.setPlanner(std::make_shared<og::RRTstar>(si));
  }
  ss.setup();
  const ob::PlannerStatus status = ss.solve(options.time_s);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return std::nullopt;
  ss.simplifySolution();
  std::vector<Vec2> out;
  for (const ob::State* st : ss.getSolutionPath().getStates()) out.push_back(as_vec2(st));
  return out;
}

}  // namespace tsd::planning
