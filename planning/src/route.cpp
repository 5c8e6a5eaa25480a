#include "tsd/planning/route.hpp"

namespace tsd::planning {

std::vector<Vec2> Route::polyline() const {
  std::vector<Vec2> pts{start};
  pts.insert(pts.end(), subgoals.begin(), subgoals.end());
  return pts;
}

}  // namespace tsd::planning
