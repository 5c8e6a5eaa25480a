#include "footprint_path.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <numbers>

namespace tsd::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

Pose as_pose(const ob::State* s) {
  const auto* se = s->as<ob::SE2StateSpace::StateType>();
  return {{se->getX(), se->getY()}, se->getYaw()};
}

class FootprintMotion : public ob::MotionValidator {
 public:
  FootprintMotion(const ob::SpaceInformationPtr& si, const geometry::FootprintSpace& space,
                  double step_m)
      : ob::MotionValidator(si), space_(space), step_m_(step_m) {}

  // Stricter than the route's own check (motion_free at step_m, grown by half of it): each
  // tested rectangle grown by a whole step, so that check passes on any piece of this motion.
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    return space_.motion_free(as_pose(a), as_pose(b), step_m_, step_m_);
  }

  bool checkMotion(const ob::State* a, const ob::State* b,
                   std::pair<ob::State*, double>& last) const override {
    if (checkMotion(a, b)) return true;
    double lo = 0.0;  // the last free fraction, by bisection
    double hi = 1.0;
    ob::State* mid = si_->allocState();
    for (int i = 0; i < 20; ++i) {
      const double m = 0.5 * (lo + hi);
      si_->getStateSpace()->interpolate(a, b, m, mid);
      (space_.motion_free(as_pose(a), as_pose(mid), step_m_, step_m_) ? lo : hi) = m;
    }
    si_->freeState(mid);
    if (last.first != nullptr) si_->getStateSpace()->interpolate(a, b, lo, last.first);
    last.second = lo;
    return false;
  }

 private:
  const geometry::FootprintSpace& space_;
  double step_m_;
};

/// Uniform samples, and samples near the guide headed along it.
class GuidedSampler : public ob::StateSampler {
 public:
  GuidedSampler(const ob::StateSpace* space, const std::vector<Vec2>& guide,
                const FootprintSearch& search)
      : ob::StateSampler(space),
        uniform_(space->allocDefaultStateSampler()),
        guide_(guide),
        search_(search) {
    for (std::size_t i = 1; i < guide_.size(); ++i) {
      length_.push_back((length_.empty() ? 0.0 : length_.back()) +
                        distance(guide_[i - 1], guide_[i]));
    }
  }

  void sampleUniform(ob::State* state) override {
    if (length_.empty() || length_.back() <= 0 || rng_.uniform01() >= search_.guide_fraction) {
      uniform_->sampleUniform(state);
      return;
    }
    const double at = rng_.uniformReal(0.0, length_.back());
    std::size_t i = 0;
    while (i + 1 < length_.size() && length_[i] < at) ++i;
    const Vec2 a = guide_[i];
    const Vec2 b = guide_[i + 1];
    const double before = i == 0 ? 0.0 : length_[i - 1];
    const double t = (at - before) / std::max(1e-12, distance(a, b));
    const Vec2 p = a + t * (b - a);
    double yaw = std::atan2(b.y - a.y, b.x - a.x) + rng_.gaussian(0.0, search_.guide_spread_rad);
    if (rng_.uniformBool()) yaw += std::numbers::pi;
    auto* se = state->as<ob::SE2StateSpace::StateType>();
    se->setXY(p.x + rng_.gaussian(0.0, search_.guide_spread_m),
              p.y + rng_.gaussian(0.0, search_.guide_spread_m));
    se->setYaw(wrap_angle(yaw));
    space_->enforceBounds(state);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    uniform_->sampleUniformNear(state, near, distance);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stddev) override {
    uniform_->sampleGaussian(state, mean, stddev);
  }

 private:
  ob::StateSamplerPtr uniform_;
  std::vector<Vec2> guide_;
  std::vector<double> length_;  ///< along the guide to the end of each of its segments
  FootprintSearch search_;
};

}  // namespace

std::optional<std::vector<Pose>> footprint_path(const geometry::FootprintSpace& space,
                                                const geometry::Box& bounds, const Pose& start,
                                                const Pose& goal, const std::vector<Vec2>& guide,
                                                const FootprintSearch& search) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(search.seed);
  auto se2 = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds b(2);
  b.setLow(0, bounds.min.x);
  b.setHigh(0, bounds.max.x);
  b.setLow(1, bounds.min.y);
  b.setHigh(1, bounds.max.y);
  se2->setBounds(b);
  se2->setStateSamplerAllocator([guide, search](const ob::StateSpace* s) {
    return std::make_shared<GuidedSampler>(s, guide, search);
  });

  og::SimpleSetup ss(se2);
  const ob::SpaceInformationPtr si = ss.getSpaceInformation();
  ss.setStateValidityChecker([&space](const ob::State* s) { return space.pose_free(as_pose(s)); });
  si->setMotionValidator(std::make_shared<FootprintMotion>(si, space, search.step_m));
  ob::ScopedState<ob::SE2StateSpace> s(se2);
  ob::ScopedState<ob::SE2StateSpace> g(se2);
  s->setXY(start.p.x, start.p.y);
  s->setYaw(start.theta);
  g->setXY(goal.p.x, goal.p.y);
  g->setYaw(goal.theta);
  se2->enforceBounds(s.get());  // yaw into SO(2)'s [-π, π)
  se2->enforceBounds(g.get());
  ss.setStartAndGoalStates(s, g);
  auto planner = std::make_shared<og::RRTConnect>(si);
  planner->setRange(search.range_m);
  ss.setPlanner(planner);
  ss.setup();
  // Stops after so many evaluations of the condition (RRT-Connect asks about once an iteration,
  // and while it samples start and goal), never on wall time: the same seed gives the same poses
  // on any machine. OMPL's seed is process-wide: plans must run one at a time (they do: tsdplan
  // plans once, tsdtransport's re-planner runs under a lock).
  unsigned asked = 0;
  const ob::PlannerStatus status = ss.solve(
      ob::PlannerTerminationCondition([&asked, &search] { return ++asked > search.iterations; }));
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return std::nullopt;
  auto poses = [](og::PathGeometric& path) {
    std::vector<Pose> out;
    for (const ob::State* st : path.getStates()) out.push_back(as_pose(st));
    return out;
  };
  const std::vector<Pose> found = poses(ss.getSolutionPath());
  ss.simplifySolution();
  // The simplified path if each of its motions passes the search's own check (smoothing may
  // add states), else the path as found, every motion of which did.
  std::vector<Pose> simple = poses(ss.getSolutionPath());
  for (std::size_t i = 1; i < simple.size(); ++i) {
    if (!space.motion_free(simple[i - 1], simple[i], search.step_m, search.step_m)) return found;
  }
  return simple;
}

}  // namespace tsd::planning
