// tsdplan: a floor plan in, the task-space-decomposition sub-goal route out (CONTRACTS.md).

#include <fmt/format.h>

#include <iostream>

#include "app_common.hpp"
#include "tsd/core/atomic_file.hpp"
#include "tsd/core/error.hpp"
#include "tsd/geometry/map_io.hpp"
#include "tsd/planning/planner.hpp"
#include "tsd/planning/writers.hpp"
#include "tsd/viewer/plan_scene.hpp"

int main(int argc, char** argv) {
  using namespace tsd;
  const std::string program = "tsdplan";
  CLI::App app{"Plans the sub-goal route a pushing robot follows through a polygon map."};
  tsd::apps::add_version_flag(app, program);

  std::string map_path;
  planning::PlannerConfig config;
  std::string start_text;
  std::string goal_text;
  std::string geojson_path;
  std::string svg_path;
  std::string nav2_path;
  std::string wkt_path;
  bool json = false;
  geometry::MapReadOptions read;
  app.add_option("MAP", map_path, "map file: WKT in metres, or a ROS map_server map.yaml")
      ->required();
  app.add_option("--lmax", config.lmax_m, "L_max^w: longest leg between sub-goals, m")
      ->default_val(config.lmax_m);
  app.add_option("--clearance", config.clearance_m,
                 "object centre to walls, m (default: pallet half-diagonal + 0.1)")
      ->default_val(config.clearance_m);
  std::string method = "auto";
  app.add_option("--method", method,
                 "paper: Algorithms 2-4; auto: shortest path with clearance; footprint: auto, "
                 "or where the disc does not fit the pallet's rectangle in SE(2) (OMPL)")
      ->check(CLI::IsMember({"paper", "auto", "footprint"}))
      ->default_val(method);
  std::uint64_t seed = config.seed;
  tsd::apps::add_seed_flag(app, seed);
  app.add_option("--turn-room", config.turn_room_m,
                 "move each turn of the route (up to 1.5 m) so the pallet has this much more "
                 "room than the clearance there, m (0: off; tsdtransport uses 0.5)")
      ->default_val(config.turn_room_m);
  app.add_option("--start", start_text, "start X,Y, m (overrides the map's)");
  app.add_option("--goal", goal_text, "goal X,Y, m (overrides the map's)");
  app.add_option("--geojson", geojson_path, "write the GeoJSON here ('-' for stdout)");
  app.add_option("--svg", svg_path, "write the SVG drawing here");
  std::string html_path;
  tsd::apps::add_html_flags(app, html_path, nullptr);
  app.add_option("--nav2-graph", nav2_path, "write a nav2 route-server graph here");
  app.add_option("--export-wkt", wkt_path, "write the map as tsd sees it (WKT) here");
  tsd::apps::add_grid_flags(app, read.grid);
  app.add_flag("--json", json, "print one summary line instead of the GeoJSON");
  bool quiet = false;
  app.add_flag("--quiet", quiet, "no progress output (tsdplan prints none)");

  return tsd::apps::run_main(program, app, argc, argv, [&]() {
    config.method = planning::method_named(method);
    config.seed = seed;
    planning::Endpoints ends;
    if (!start_text.empty()) ends.start = tsd::apps::parse_point(start_text, "--start");
    if (!goal_text.empty()) ends.goal = tsd::apps::parse_point(goal_text, "--goal");
    config.validate();  // before the map is read
    read.start = ends.start;
    read.goal = ends.goal;
    const geometry::Map map = tsd::apps::read_map(program, map_path, read, quiet);
    if (!quiet) {
      tsd::apps::print_warning(
          program, planning::clearance_warning(config.clearance_m, planning::kPalletLength,
                                               planning::kPalletWidth));
    }
    // The map as tsd sees it: written with the route, or alone when there is nothing to plan
    // or no route (exit 1), never after bad input.
    geometry::Map seen = map;
    if (ends.start) seen.start = ends.start;
    if (ends.goal) seen.goal = ends.goal;
    const OutputFile seen_wkt{wkt_path, geometry::to_wkt(seen) + "\n"};
    if (!wkt_path.empty() && (!seen.start || !seen.goal)) {
      write_files_atomic({seen_wkt});
      return 0;
    }
    const planning::PlanResult result =
        tsd::apps::naming_file(map_path, [&] { return planning::plan_route(map, config, ends); });
    if (!result.ok()) {
      if (!wkt_path.empty()) write_files_atomic({seen_wkt});
      tsd::apps::print_error(program, map_path, result.error_line());
      return 1;
    }
    const planning::Route& route = result.route;
    std::vector<OutputFile> outputs;
    if (!wkt_path.empty()) outputs.push_back(seen_wkt);
    if (!geojson_path.empty()) {
      outputs.emplace_back(geojson_path, planning::route_to_geojson(route));
    }
    if (!svg_path.empty()) outputs.emplace_back(svg_path, planning::route_to_svg(route));
    if (!nav2_path.empty()) outputs.emplace_back(nav2_path, planning::route_to_nav2_graph(route));
    if (!html_path.empty()) {
      const std::string line = fmt::format(
          "{} sub-goals, {:.2f} m, {} method, L_max {:g} m, clearance {:.2f} m",
          route.subgoals.size(), route.length_m, method, route.lmax_m, route.clearance_m);
      outputs.emplace_back(
          html_path,
          viewer::page_html(viewer::plan_scene(
              map, route,
              {map_path + ": the route", tsd::apps::command_line(program, argc, argv), {line}})));
    }
    if (json) {
      outputs.emplace_back("-", planning::route_summary_json(route, result.plan_ms) + "\n");
    } else if (geojson_path.empty() && svg_path.empty() && nav2_path.empty() && wkt_path.empty() &&
               html_path.empty()) {
      outputs.emplace_back("-", planning::route_to_geojson(route));
    }
    write_files_atomic(outputs);
    return 0;
  });
}
