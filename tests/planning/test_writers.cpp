// The three writers of tsdplan on a hand-built route, plus seeded random routes for the
// properties every output must keep.

#include <cmath>
#include <map>
#include <random>
#include <regex>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tsd/core/version.hpp"
#include "tsd/planning/writers.hpp"

namespace tsd::planning {
namespace {

using geometry::VertexKind;
using nlohmann::json;

double signed_area(const json& closed_ring) {
  double twice = 0.0;
  for (std::size_t i = 0; i + 1 < closed_ring.size(); ++i) {
    twice += closed_ring[i][0].get<double>() * closed_ring[i + 1][1].get<double>() -
             closed_ring[i + 1][0].get<double>() * closed_ring[i][1].get<double>();
  }
  return 0.5 * twice;
}

// An L-shaped room, 10 m arms 4 m wide, with a 1 m pillar in the lower arm. Start in the lower
// arm, goal at the top of the upper one, three legs of at most 4 m.
Route l_shaped_route() {
  Route r;
  r.workspace.outer = {{0, 0}, {5, 0}, {10, 0}, {10, 4}, {4, 4}, {4, 10}, {0, 10}};
  r.workspace.holes = {{{6, 1}, {6, 2}, {7, 2}, {7, 1}}};
  r.vertices = {
      {{0, 0}, 0, 0, VertexKind::kOuter},  {{5, 0}, 0, 1, VertexKind::kFlat},
      {{10, 0}, 0, 2, VertexKind::kOuter}, {{10, 4}, 0, 3, VertexKind::kOuter},
      {{4, 4}, 0, 4, VertexKind::kInner},  {{4, 10}, 0, 5, VertexKind::kOuter},
      {{0, 10}, 0, 6, VertexKind::kOuter}, {{6, 1}, 1, 0, VertexKind::kInner},
      {{6, 2}, 1, 1, VertexKind::kInner},  {{7, 2}, 1, 2, VertexKind::kInner},
      {{7, 1}, 1, 3, VertexKind::kInner},
  };
  r.midpoints = {{{4, 7}, 0, 3}, {{6.5, 1.5}, 1, 1}};
  r.start = {8.5, 2.0};
  r.goal = {2.0, 8.0};
  r.subgoals = {{5.0, 3.0}, {2.5, 5.0}, {2.0, 8.0}};
  r.method = Method::kPaper;
  r.lmax_m = 4.0;
  r.clearance_m = kPalletHalfDiagonal + kClearanceMargin;
  r.length_m = polyline_length(r.polyline());
  return r;
}

std::multimap<std::string, json> by_kind(const json& fc) {
  std::multimap<std::string, json> out;
  for (const json& f : fc.at("features")) {
    out.emplace(f.at("properties").at("kind"), f);
  }
  return out;
}

TEST(GeoJsonWriter, ParsesAsFeatureCollectionWithEveryKind) {
  const json fc = json::parse(route_to_geojson(l_shaped_route()));
  EXPECT_EQ(fc.at("type"), "FeatureCollection");
  const auto kinds = by_kind(fc);
  for (const char* kind : {"workspace", "start", "goal", "inner_vertex", "outer_vertex", "midpoint",
                           "subgoal", "route", "subtask_space"}) {
    EXPECT_GE(kinds.count(kind), 1u) << kind;
  }
  EXPECT_EQ(kinds.count("workspace"), 1u);
  EXPECT_EQ(kinds.count("inner_vertex"), 5u);
  EXPECT_EQ(kinds.count("outer_vertex"), 5u);  // the flat vertex is neither
  EXPECT_EQ(kinds.count("midpoint"), 2u);
  EXPECT_EQ(kinds.count("subgoal"), 3u);
  EXPECT_EQ(kinds.count("subtask_space"), 3u);
  for (const json& f : fc.at("features")) {
    EXPECT_EQ(f.at("type"), "Feature");
  }
}

TEST(GeoJsonWriter, TopLevelTsdMember) {
  const json tsd = json::parse(route_to_geojson(l_shaped_route())).at("tsd");
  EXPECT_EQ(tsd.at("version"), tsd::version());
  EXPECT_EQ(tsd.at("frame"), "map");
  EXPECT_EQ(tsd.at("units"), "m");
  EXPECT_EQ(tsd.at("lmax"), 4.0);
  EXPECT_EQ(tsd.at("method"), "paper");
  EXPECT_NEAR(tsd.at("clearance_m").get<double>(), 0.821110, 1e-6);
}

TEST(GeoJsonWriter, RingsClosedOuterCounterClockwiseHolesClockwise) {
  const auto kinds = by_kind(json::parse(route_to_geojson(l_shaped_route())));
  const json& rings = kinds.find("workspace")->second.at("geometry").at("coordinates");
  ASSERT_EQ(rings.size(), 2u);
  EXPECT_EQ(rings[0].size(), 8u);
  EXPECT_EQ(rings[1].size(), 5u);
  for (const json& ring : rings) {
    EXPECT_EQ(ring.front(), ring.back());
  }
  EXPECT_DOUBLE_EQ(signed_area(rings[0]), 64.0);
  EXPECT_DOUBLE_EQ(signed_area(rings[1]), -1.0);
  auto [lo, hi] = kinds.equal_range("subtask_space");
  for (auto it = lo; it != hi; ++it) {
    const json& sq = it->second.at("geometry").at("coordinates");
    ASSERT_EQ(sq.size(), 1u);
    EXPECT_EQ(sq[0].front(), sq[0].back());
    EXPECT_GT(signed_area(sq[0]), 0.0);
  }
}

TEST(GeoJsonWriter, SubgoalsIndexedInVisitingOrderLastIsGoal) {
  const Route r = l_shaped_route();
  const json fc = json::parse(route_to_geojson(r));
  std::vector<json> subgoals;
  for (const json& f : fc.at("features")) {
    if (f.at("properties").at("kind") == "subgoal") {
      subgoals.push_back(f);
    }
  }
  ASSERT_EQ(subgoals.size(), r.subgoals.size());
  for (std::size_t i = 0; i < subgoals.size(); ++i) {
    EXPECT_EQ(subgoals[i].at("properties").at("index"), i);
    EXPECT_EQ(subgoals[i].at("geometry").at("coordinates"),
              json::array({r.subgoals[i].x, r.subgoals[i].y}));
  }
  const json goal = by_kind(fc).find("goal")->second.at("geometry").at("coordinates");
  EXPECT_EQ(subgoals.back().at("geometry").at("coordinates"), goal);
}

TEST(GeoJsonWriter, RouteIsStartThenSubgoals) {
  const Route r = l_shaped_route();
  const auto kinds = by_kind(json::parse(route_to_geojson(r)));
  const json& route = kinds.find("route")->second;
  EXPECT_EQ(route.at("geometry").at("type"), "LineString");
  const json expected = json::array({{8.5, 2.0}, {5.0, 3.0}, {2.5, 5.0}, {2.0, 8.0}});
  EXPECT_EQ(route.at("geometry").at("coordinates"), expected);
  EXPECT_NEAR(route.at("properties").at("length_m").get<double>(), r.length_m, 1e-6);
  EXPECT_EQ(route.at("properties").at("lmax"), 4.0);
  EXPECT_EQ(route.at("properties").at("method"), "paper");
}

TEST(GeoJsonWriter, VertexFeaturesNameRingAndIndex) {
  const auto kinds = by_kind(json::parse(route_to_geojson(l_shaped_route())));
  std::set<std::pair<int, int>> inner;
  auto [lo, hi] = kinds.equal_range("inner_vertex");
  for (auto it = lo; it != hi; ++it) {
    const json& p = it->second.at("properties");
    inner.emplace(p.at("ring").get<int>(), p.at("index").get<int>());
  }
  EXPECT_EQ(inner, (std::set<std::pair<int, int>>{{0, 4}, {1, 0}, {1, 1}, {1, 2}, {1, 3}}));
}

TEST(GeoJsonWriter, SubtaskSpaceIsSquareOfSideTwiceLmaxCentredOnItsSubgoal) {
  const Route r = l_shaped_route();
  const auto kinds = by_kind(json::parse(route_to_geojson(r)));
  auto [lo, hi] = kinds.equal_range("subtask_space");
  for (auto it = lo; it != hi; ++it) {
    const std::size_t i = it->second.at("properties").at("index");
    ASSERT_LT(i, r.subgoals.size());
    const json& ring = it->second.at("geometry").at("coordinates")[0];
    double minx = 1e9, maxx = -1e9, miny = 1e9, maxy = -1e9;
    for (const json& p : ring) {
      minx = std::min(minx, p[0].get<double>());
      maxx = std::max(maxx, p[0].get<double>());
      miny = std::min(miny, p[1].get<double>());
      maxy = std::max(maxy, p[1].get<double>());
    }
    EXPECT_DOUBLE_EQ(maxx - minx, 2 * r.lmax_m);
    EXPECT_DOUBLE_EQ(maxy - miny, 2 * r.lmax_m);
    EXPECT_DOUBLE_EQ((minx + maxx) / 2, r.subgoals[i].x);
    EXPECT_DOUBLE_EQ((miny + maxy) / 2, r.subgoals[i].y);
  }
}

TEST(GeoJsonWriter, CoordinatesRoundedToMicrometresAndPrintedShort) {
  Route r = l_shaped_route();
  r.start = {1.23456789, -0.0000001};
  const std::string text = route_to_geojson(r);
  EXPECT_NE(text.find("[1.234568,0.0]"), std::string::npos);  // and no "-0.0"
  EXPECT_NE(text.find("[2.5,5.0]"), std::string::npos);       // not 2.500000
  EXPECT_EQ(text.find("e-"), std::string::npos);
  EXPECT_EQ(text.find("0000000"), std::string::npos);
}

TEST(GeoJsonWriter, SameRouteSameBytes) {
  EXPECT_EQ(route_to_geojson(l_shaped_route()), route_to_geojson(l_shaped_route()));
  EXPECT_EQ(route_to_svg(l_shaped_route()), route_to_svg(l_shaped_route()));
  EXPECT_EQ(route_to_nav2_graph(l_shaped_route()), route_to_nav2_graph(l_shaped_route()));
}

TEST(SummaryLine, ExactFormat) {
  Route r = l_shaped_route();
  r.length_m = 9.875;
  EXPECT_EQ(route_summary_json(r, 12.5),
            R"({"subgoals":3,"length_m":9.875,"plan_ms":12.5,"method":"paper"})");
  r.method = Method::kAuto;
  r.subgoals.resize(1);
  r.length_m = 3.0;
  EXPECT_EQ(route_summary_json(r, 0.25),
            R"({"subgoals":1,"length_m":3.0,"plan_ms":0.25,"method":"auto"})");
}

TEST(SvgWriter, WellFormedWithLegendScaleBarAndNumberedSubgoals) {
  const std::string svg = route_to_svg(l_shaped_route());
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  for (const char* label : {"free space", "wall", "obstacle", "inner vertex", "outer vertex",
                            "midpoint", "sub-task space", "route", "sub-goal", "start", "goal"}) {
    EXPECT_NE(svg.find(std::string(">") + label), std::string::npos) << label;
  }
  EXPECT_NE(svg.find(">2 m</text>"), std::string::npos);  // a fifth of the 10 m width
  for (const char* n : {">0</text>", ">1</text>", ">2</text>"}) {
    EXPECT_NE(svg.find(n), std::string::npos) << n;
  }
  EXPECT_NE(svg.find("fill-rule=\"evenodd\""), std::string::npos);
  EXPECT_NE(svg.find("method paper"), std::string::npos);
  for (const char* bad : {"nan", "inf", "scale(", "<style", "foreignObject", "var("}) {
    EXPECT_EQ(svg.find(bad), std::string::npos) << bad;
  }
  const auto count = [&](const std::string& s) {
    std::size_t n = 0;
    for (std::size_t at = svg.find(s); at != std::string::npos; at = svg.find(s, at + 1)) {
      ++n;
    }
    return n;
  };
  EXPECT_EQ(count("<g"), count("</g>"));
  EXPECT_EQ(count("<text"), count("</text>"));
}

TEST(SvgWriter, MapYAxisPointsUp) {
  const std::string svg = route_to_svg(l_shaped_route());
  const std::regex circle(R"re(<g id="start">\s*<circle cx="([0-9.]+)" cy="([0-9.]+)")re");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(svg, m, circle));
  const double start_cx = std::stod(m[1]), start_cy = std::stod(m[2]);
  const std::regex square(R"re(<g id="goal">\s*<rect x="([0-9.]+)" y="([0-9.]+)")re");
  ASSERT_TRUE(std::regex_search(svg, m, square));
  const double goal_x = std::stod(m[1]) + 13, goal_y = std::stod(m[2]) + 13;
  // Start (8.5, 2) is right of and below the goal (2, 8); 100 px per m.
  EXPECT_NEAR(start_cx - goal_x, 650.0, 0.01);
  EXPECT_NEAR(start_cy - goal_y, 600.0, 0.01);
}

// Found on maze.wkt: forty sub-goals a few px apart round a corner drew their numbers on top of
// each other.
TEST(SvgWriter, CrowdedSubgoalsKeepNumbersApart) {
  Route r = l_shaped_route();
  r.subgoals.clear();
  for (int i = 0; i < 40; ++i) {
    r.subgoals.push_back({5.0 + 0.01 * i, 3.0});
  }
  r.subgoals.push_back(r.goal);
  const std::string svg = route_to_svg(r);
  EXPECT_NE(svg.find(">40</text>"), std::string::npos) << "the goal's number always shows";
  EXPECT_NE(svg.find(">0</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">1</text>"), std::string::npos) << "0.01 m = 1 px from sub-goal 0";
  EXPECT_NE(svg.find(">sub-goal, unnumbered"), std::string::npos);
  EXPECT_EQ(route_to_svg(l_shaped_route()).find("unnumbered"), std::string::npos);
}

TEST(Nav2Writer, GraphOfForwardLegs) {
  const Route r = l_shaped_route();
  const json g = json::parse(route_to_nav2_graph(r));
  EXPECT_EQ(g.at("type"), "FeatureCollection");
  EXPECT_EQ(g.at("name"), "graph");
  EXPECT_EQ(g.at("crs").at("type"), "name");
  std::map<unsigned, json> nodes;
  std::vector<json> edges;
  std::set<unsigned> ids;
  for (const json& f : g.at("features")) {
    EXPECT_TRUE(ids.insert(f.at("properties").at("id").get<unsigned>()).second)
        << "ids must be unique across nodes and edges";
    if (f.at("geometry").at("type") == "Point") {
      EXPECT_EQ(f.at("properties").at("frame"), "map");
      nodes[f.at("properties").at("id").get<unsigned>()] = f.at("geometry").at("coordinates");
    } else {
      EXPECT_EQ(f.at("geometry").at("type"), "MultiLineString");
      edges.push_back(f);
    }
  }
  const std::vector<Vec2> pts = r.polyline();
  ASSERT_EQ(nodes.size(), pts.size());
  ASSERT_EQ(edges.size(), pts.size() - 1);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    EXPECT_EQ(nodes.at(i), json::array({pts[i].x, pts[i].y})) << "node " << i;
  }
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const json& p = edges[i].at("properties");
    EXPECT_EQ(p.at("startid"), i);
    EXPECT_EQ(p.at("endid"), i + 1);
    EXPECT_NEAR(p.at("cost").get<double>(), distance(pts[i], pts[i + 1]), 1e-6);
    const json& line = edges[i].at("geometry").at("coordinates");
    ASSERT_EQ(line.size(), 1u);
    EXPECT_EQ(line[0], json::array({nodes.at(i), nodes.at(i + 1)}));
  }
}

// Property check over seeded random routes in a square room: whatever the points, the outputs
// parse, keep their counts and name the same coordinates.
TEST(Writers, RandomRoutesKeepCountsAndCoordinates) {
  std::mt19937 rng(20240611);
  std::uniform_real_distribution<double> coord(-50.0, 50.0);
  std::uniform_int_distribution<int> count(1, 12);
  for (int trial = 0; trial < 50; ++trial) {
    Route r;
    r.workspace.outer = {{-60, -60}, {60, -60}, {60, 60}, {-60, 60}};
    r.start = {coord(rng), coord(rng)};
    const int n = count(rng);
    for (int i = 0; i < n; ++i) {
      r.subgoals.push_back({coord(rng), coord(rng)});
    }
    r.goal = r.subgoals.back();
    r.lmax_m = std::uniform_real_distribution<double>(0.5, 10.0)(rng);
    r.length_m = polyline_length(r.polyline());
    SCOPED_TRACE(trial);

    const json fc = json::parse(route_to_geojson(r));
    const auto kinds = by_kind(fc);
    EXPECT_EQ(kinds.count("subgoal"), static_cast<std::size_t>(n));
    const json& line = kinds.find("route")->second.at("geometry").at("coordinates");
    ASSERT_EQ(line.size(), static_cast<std::size_t>(n + 1));
    for (int i = 0; i <= n; ++i) {
      const Vec2 p = i == 0 ? r.start : r.subgoals[i - 1];
      EXPECT_NEAR(line[i][0].get<double>(), p.x, 5e-7);
      EXPECT_NEAR(line[i][1].get<double>(), p.y, 5e-7);
    }

    const json g = json::parse(route_to_nav2_graph(r));
    EXPECT_EQ(g.at("features").size(), static_cast<std::size_t>(2 * n + 1));

    const std::string svg = route_to_svg(r);
    EXPECT_NE(svg.find(">" + std::to_string(n - 1) + "</text>"), std::string::npos);
    EXPECT_TRUE(std::regex_search(svg, std::regex(R"(>[0-9.]+ m</text>)")));
  }
}

}  // namespace
}  // namespace tsd::planning
