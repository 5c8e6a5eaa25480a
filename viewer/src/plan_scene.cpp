#include "tsd/viewer/plan_scene.hpp"

namespace tsd::viewer {

Scene captioned(Scene::Kind kind, Caption caption) {
  Scene s;
  s.kind = kind;
  s.title = std::move(caption.title);
  s.command = std::move(caption.command);
  s.summary = std::move(caption.summary);
  return s;
}

Scene plan_scene(const geometry::Map& map, const planning::Route& route, Caption caption) {
  Scene s = captioned(Scene::Kind::kPlan, std::move(caption));
  s.map = map.parts;
  s.start = route.start;
  s.subgoals = route.subgoals;
  s.subgoal_headings = route.subgoal_headings;
  if (route.footprint_length_m > 0) {
    s.pallet_length_m = route.footprint_length_m;
    s.pallet_width_m = route.footprint_width_m;
  }
  s.goal = route.goal;
  return s;
}

}  // namespace tsd::viewer
