#pragma once
// The scene (page.hpp) of a planned route, and what every page's caption holds.

#include <string>
#include <vector>

#include "tsd/geometry/map.hpp"
#include "tsd/planning/route.hpp"
#include "tsd/viewer/page.hpp"

namespace tsd::viewer {

/// The title, command and summary lines of a page.
struct Caption {
  std::string title;
  std::string command;
  std::vector<std::string> summary;
};

/// A scene of `kind` with the caption's title, command and summary, nothing else yet.
Scene captioned(Scene::Kind kind, Caption caption);

/// The route on every part of `map` (tsdplan --html).
Scene plan_scene(const geometry::Map& map, const planning::Route& route, Caption caption);

}  // namespace tsd::viewer
