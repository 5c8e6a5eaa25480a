// A picture of a planned route for people: plain SVG 1.1 with presentation attributes only, so a
// browser and rsvg-convert draw the same thing. Map y points up; coordinates are flipped here
// rather than with a transform so that text is never mirrored.

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "tsd/core/xml.hpp"
#include "tsd/planning/writers.hpp"

namespace tsd::planning {
namespace {

// Sizes in px, independent of the map's size in metres.
constexpr double kMapPx = 1000.0;    // the map's larger side
constexpr double kMargin = 30.0;     // around everything
constexpr double kTitleH = 56.0;     // band above the map
constexpr double kBelowH = 70.0;     // band below the map: scale bar and extent
constexpr double kLegendGap = 30.0;  // map to legend
constexpr double kLegendW = 270.0;
constexpr double kLegendRow = 22.0;
constexpr double kTitleCharPx = 8.6;      // rough advance of a 16 px DejaVu Sans character
constexpr double kLabelSpacingPx = 22.0;  // between the centres of numbered sub-goals
constexpr double kSubtaskFillOpacity = 0.07;
constexpr double kSubtaskStrokeOpacity = 0.5;
constexpr const char* kFont = "DejaVu Sans, Arial, sans-serif";

// Colours. Start and goal also differ in shape (dot, square), so red-green colour blindness
// does not confuse them.
constexpr const char* kFree = "#f5efd9";
constexpr const char* kWall = "#222222";
constexpr const char* kObstacle = "#9e9e9e";
constexpr const char* kInner = "#7b1fa2";
constexpr const char* kOuter = "#00897b";
constexpr const char* kMid = "#ef6c00";
constexpr const char* kRoute = "#1565c0";
constexpr const char* kStart = "#2e7d32";
constexpr const char* kGoal = "#c62828";

std::string escape(std::string_view text) {
  return xml_escape(text);
}

// Map metres to canvas px: X = (x - minx)·s + ox, Y = (maxy - y)·s + oy.
struct View {
  double minx = 0.0, miny = 0.0, maxx = 1.0, maxy = 1.0;
  double s = 1.0;  // px per m
  double ox = kMargin, oy = kTitleH;
  double X(double x) const { return (x - minx) * s + ox; }
  double Y(double y) const { return (maxy - y) * s + oy; }
  double width_px() const { return (maxx - minx) * s; }
  double height_px() const { return (maxy - miny) * s; }
};

View make_view(const Route& route) {
  std::vector<Vec2> pts = route.workspace.outer;
  pts.push_back(route.start);
  pts.push_back(route.goal);
  pts.insert(pts.end(), route.subgoals.begin(), route.subgoals.end());
  View v;
  v.minx = v.maxx = pts.front().x;
  v.miny = v.maxy = pts.front().y;
  for (const Vec2& p : pts) {
    v.minx = std::min(v.minx, p.x);
    v.maxx = std::max(v.maxx, p.x);
    v.miny = std::min(v.miny, p.y);
    v.maxy = std::max(v.maxy, p.y);
  }
  const double span = std::max(v.maxx - v.minx, v.maxy - v.miny);
  v.s = kMapPx / (span > 0.0 ? span : 1.0);
  return v;
}

// A round length (1, 2 or 5 times a power of ten) nearest a fifth of the map's width, m.
double scale_bar_length(double width_m) {
  const double target = std::max(width_m, 1e-9) / 5.0;
  const double base = std::pow(10.0, std::floor(std::log10(target)));
  double best = base;
  for (double k : {1.0, 2.0, 5.0, 10.0}) {
    if (std::abs(std::log(k * base / target)) < std::abs(std::log(best / target))) {
      best = k * base;
    }
  }
  return best;
}

class Svg {
 public:
  template <typename... Args>
  void add(fmt::format_string<Args...> f, Args&&... args) {
    fmt::format_to(std::back_inserter(out_), f, std::forward<Args>(args)...);
    out_ += '\n';
  }
  void text(double x, double y, std::string_view s, double size, const char* fill = kWall,
            const char* anchor = "start", const char* weight = "normal") {
    add(R"(<text x="{:.2f}" y="{:.2f}" font-family="{}" font-size="{:.0f}" font-weight="{}" )"
        R"(fill="{}" text-anchor="{}">{}</text>)",
        x, y, kFont, size, weight, fill, anchor, escape(s));
  }
  void dot(double x, double y, double r, const char* fill) {
    add(R"(<circle cx="{:.2f}" cy="{:.2f}" r="{:.2f}" fill="{}" stroke="#ffffff" )"
        R"(stroke-width="1"/>)",
        x, y, r, fill);
  }
  void diamond(double x, double y, double h) {
    add(R"(<polygon points="{:.2f},{:.2f} {:.2f},{:.2f} {:.2f},{:.2f} {:.2f},{:.2f}" fill="{}" )"
        R"(stroke="#7a3500" stroke-width="0.8"/>)",
        x, y - h, x + h, y, x, y + h, x - h, y, kMid);
  }
  void subgoal(double x, double y, std::string_view label) {
    add(R"(<circle cx="{:.2f}" cy="{:.2f}" r="10" fill="#ffffff" stroke="{}" stroke-width="2"/>)",
        x, y, kRoute);
    text(x, y + 4.0, label, 11, kRoute, "middle", "bold");
  }
  void crowded_subgoal(double x, double y) {
    add(R"(<circle cx="{:.2f}" cy="{:.2f}" r="4" fill="#ffffff" stroke="{}" stroke-width="1.5"/>)",
        x, y, kRoute);
  }
  void goal(double x, double y) {
    add(R"(<rect x="{:.2f}" y="{:.2f}" width="26" height="26" fill="none" stroke="{}" )"
        R"(stroke-width="3"/>)",
        x - 13.0, y - 13.0, kGoal);
  }
  void start(double x, double y) {
    add(R"(<circle cx="{:.2f}" cy="{:.2f}" r="8" fill="{}" stroke="#ffffff" stroke-width="1.5"/>)",
        x, y, kStart);
  }
  // Legend samples, 22 px wide, centred on (x, y).
  void swatch(double x, double y, const char* fill, const char* stroke, std::string_view extra) {
    add(R"(<rect x="{:.2f}" y="{:.2f}" width="22" height="14" fill="{}" stroke="{}" )"
        R"(stroke-width="1"{}/>)",
        x - 11.0, y - 7.0, fill, stroke, extra);
  }
  void stroke_sample(double x, double y, const char* colour, double width) {
    add(R"(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}" stroke="{}" stroke-width="{}" )"
        R"(stroke-linecap="round"/>)",
        x - 11.0, y, x + 11.0, y, colour, width);
  }
  std::string& str() { return out_; }

 private:
  std::string out_;
};

std::string ring_path(const View& v, const Ring& ring) {
  std::string d;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    d += fmt::format("{}{:.2f} {:.2f} ", i == 0 ? "M" : "L", v.X(ring[i].x), v.Y(ring[i].y));
  }
  if (!ring.empty()) {
    d += "Z ";
  }
  return d;
}

void draw_workspace(Svg& svg, const View& v, const geometry::PolygonData& poly) {
  std::string all = ring_path(v, poly.outer);
  std::string holes;
  for (const Ring& h : poly.holes) {
    holes += ring_path(v, h);
  }
  all += holes;
  svg.add(R"(<defs><clipPath id="free-space"><path d="{}" clip-rule="evenodd"/></clipPath></defs>)",
          all);
  svg.add(R"(<g id="workspace">)");
  // Everything in the map's extent that is not free space is shown as obstacle, so a wall
  // notched into the outer ring reads the same as a hole.
  svg.add(R"(<rect x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}" fill="{}"/>)", v.ox, v.oy,
          v.width_px(), v.height_px(), kObstacle);
  // evenodd keeps the holes out of the free-space fill whatever their orientation.
  svg.add(R"(<path d="{}" fill="{}" fill-rule="evenodd" stroke="{}" stroke-width="2.5" )"
          R"(stroke-linejoin="miter"/>)",
          all, kFree, kWall);
  if (!holes.empty()) {
    svg.add(R"(<path d="{}" fill="{}" fill-rule="evenodd" stroke="{}" stroke-width="2.5"/>)", holes,
            kObstacle, kWall);
  }
  svg.add("</g>");
}

// Each sub-task space, the 2·lmax square centred on its sub-goal, clipped to the free space:
// past the walls it says nothing and would only hide the map. The bounding-box cut keeps the
// rectangles small when the clip path is absent (no workspace).
void draw_subtask_spaces(Svg& svg, const View& v, const Route& route, bool clip) {
  std::string rects;
  for (const Vec2& c : route.subgoals) {
    const double x0 = std::max(c.x - route.lmax_m, v.minx);
    const double x1 = std::min(c.x + route.lmax_m, v.maxx);
    const double y0 = std::max(c.y - route.lmax_m, v.miny);
    const double y1 = std::min(c.y + route.lmax_m, v.maxy);
    if (x1 <= x0 || y1 <= y0) {
      continue;
    }
    rects += fmt::format(R"(<rect x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}"/>)"
                         "\n",
                         v.X(x0), v.Y(y1), (x1 - x0) * v.s, (y1 - y0) * v.s);
  }
  // Group opacity composites a group once, so overlapping squares tint no darker than one
  // square; per-element opacity would add up to solid blue on routes of hundreds of sub-goals.
  svg.add(R"(<g id="subtask-spaces"{}>)", clip ? " clip-path=\"url(#free-space)\"" : "");
  svg.add(R"(<g opacity="{}" fill="{}" stroke="none">)", kSubtaskFillOpacity, kRoute);
  svg.str() += rects;
  svg.add("</g>");
  svg.add(R"(<g opacity="{}" fill="none" stroke="{}" stroke-width="1" stroke-dasharray="6 4">)",
          kSubtaskStrokeOpacity, kRoute);
  svg.str() += rects;
  svg.add("</g>");
  svg.add("</g>");
}

// Which sub-goals get a number: where they crowd (short legs round a corner) a number is only
// written at least kLabelSpacingPx from every other one, the goal's first, so all stay legible.
std::vector<bool> numbered_subgoals(const View& v, const std::vector<Vec2>& subgoals) {
  std::vector<bool> numbered(subgoals.size(), false);
  std::vector<Vec2> placed;
  const auto place = [&](std::size_t i) {
    const Vec2 p{v.X(subgoals[i].x), v.Y(subgoals[i].y)};
    for (const Vec2& q : placed) {
      if (distance(p, q) < kLabelSpacingPx) {
        return;
      }
    }
    placed.push_back(p);
    numbered[i] = true;
  };
  if (!subgoals.empty()) {
    place(subgoals.size() - 1);
  }
  for (std::size_t i = 0; i + 1 < subgoals.size(); ++i) {
    place(i);
  }
  return numbered;
}

void draw_route(Svg& svg, const View& v, const Route& route, const std::vector<bool>& numbered) {
  svg.add(R"(<g id="vertices">)");
  for (const geometry::ClassifiedVertex& cv : route.vertices) {
    if (cv.kind == geometry::VertexKind::kFlat) {
      continue;
    }
    svg.dot(v.X(cv.p.x), v.Y(cv.p.y), 4.5,
            cv.kind == geometry::VertexKind::kInner ? kInner : kOuter);
  }
  svg.add("</g>");
  svg.add(R"(<g id="midpoints">)");
  for (const geometry::Midpoint& m : route.midpoints) {
    svg.diamond(v.X(m.p.x), v.Y(m.p.y), 6.0);
  }
  svg.add("</g>");

  std::string pts;
  for (const Vec2& p : route.polyline()) {
    pts += fmt::format("{:.2f},{:.2f} ", v.X(p.x), v.Y(p.y));
  }
  svg.add(R"(<polyline id="route" points="{}" fill="none" stroke="{}" stroke-width="3" )"
          R"(stroke-linejoin="round" stroke-linecap="round"/>)",
          pts, kRoute);

  // The pallet's rectangle with its margin where the route plans its heading: at every sub-goal,
  // and faintly at every fifth pose of the footprint path (at most half a metre apart).
  if (!route.subgoal_headings.empty()) {
    const double hl = 0.5 * route.footprint_length_m + route.footprint_margin_m;
    const double hw = 0.5 * route.footprint_width_m + route.footprint_margin_m;
    auto rectangle = [&](const Pose& pose, double opacity) {
      const Vec2 f = heading(pose.theta);
      const Vec2 l{-f.y, f.x};
      std::string corners;
      for (const Vec2 c : {pose.p - hl * f - hw * l, pose.p + hl * f - hw * l,
                           pose.p + hl * f + hw * l, pose.p - hl * f + hw * l}) {
        corners += fmt::format("{:.2f},{:.2f} ", v.X(c.x), v.Y(c.y));
      }
      svg.add(R"(<polygon points="{}" opacity="{:.2f}"/>)", corners, opacity);
    };
    svg.add(R"(<g id="footprints" fill="none" stroke="{}" stroke-width="1">)", kRoute);
    for (std::size_t i = 0; i < route.footprint_path.size(); i += 5) {
      rectangle(route.footprint_path[i], 0.3);
    }
    for (std::size_t i = 0; i < route.subgoals.size() && i < route.subgoal_headings.size(); ++i) {
      if (std::isfinite(route.subgoal_headings[i])) {
        rectangle({route.subgoals[i], route.subgoal_headings[i]}, 1.0);
      }
    }
    svg.add("</g>");
  }

  // The goal's square goes under the last sub-goal (they coincide) so its number stays legible.
  svg.add(R"(<g id="goal">)");
  svg.goal(v.X(route.goal.x), v.Y(route.goal.y));
  svg.text(v.X(route.goal.x) + 17.0, v.Y(route.goal.y) - 12.0, "goal", 12, kGoal);
  svg.add("</g>");
  svg.add(R"(<g id="start">)");
  svg.start(v.X(route.start.x), v.Y(route.start.y));
  svg.text(v.X(route.start.x) + 12.0, v.Y(route.start.y) - 10.0, "start", 12, kStart);
  svg.add("</g>");
  // Numbered as in the GeoJSON's "index", so the two outputs can be read side by side.
  svg.add(R"(<g id="subgoals">)");
  for (std::size_t i = 0; i < route.subgoals.size(); ++i) {
    if (!numbered[i]) {
      svg.crowded_subgoal(v.X(route.subgoals[i].x), v.Y(route.subgoals[i].y));
    }
  }
  for (std::size_t i = 0; i < route.subgoals.size(); ++i) {
    if (numbered[i]) {
      svg.subgoal(v.X(route.subgoals[i].x), v.Y(route.subgoals[i].y), std::to_string(i));
    }
  }
  svg.add("</g>");
}

void draw_scale_and_extent(Svg& svg, const View& v) {
  const double len = scale_bar_length(v.maxx - v.minx);
  const double x0 = v.ox, y = v.oy + v.height_px() + 35.0, x1 = x0 + len * v.s;
  svg.add(R"(<g id="scale-bar" stroke="{}" stroke-width="2">)", kWall);
  svg.add(R"(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}" stroke-width="3"/>)", x0, y, x1,
          y);
  svg.add(R"(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}"/>)", x0, y - 6, x0, y + 6);
  svg.add(R"(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}"/>)", x1, y - 6, x1, y + 6);
  svg.add("</g>");
  svg.text(x1 + 10.0, y + 5.0, fmt::format("{:g} m", len), 14);
  svg.text(v.ox + v.width_px(), y + 5.0,
           fmt::format("map frame, m: x {:.2f} to {:.2f}, y {:.2f} to {:.2f}", v.minx, v.maxx,
                       v.miny, v.maxy),
           11, "#555555", "end");
}

struct LegendEntry {
  const char* label;
  void (*symbol)(Svg&, double x, double y);
  bool crowded_only = false;  // shown only when some sub-goals go unnumbered
};

const LegendEntry kLegend[] = {
    {"free space", [](Svg& s, double x, double y) { s.swatch(x, y, kFree, kWall, ""); }},
    {"wall", [](Svg& s, double x, double y) { s.stroke_sample(x, y, kWall, 2.5); }},
    {"obstacle, outside the map",
     [](Svg& s, double x, double y) { s.swatch(x, y, kObstacle, kWall, ""); }},
    {"inner vertex", [](Svg& s, double x, double y) { s.dot(x, y, 4.5, kInner); }},
    {"outer vertex", [](Svg& s, double x, double y) { s.dot(x, y, 4.5, kOuter); }},
    {"midpoint (Algorithm 2)", [](Svg& s, double x, double y) { s.diamond(x, y, 6.0); }},
    {"sub-task space (2 L_max)",
     [](Svg& s, double x, double y) {
       s.swatch(x, y, kRoute, kRoute,
                fmt::format(R"( fill-opacity="{}" stroke-opacity="{}" stroke-dasharray="6 4")",
                            kSubtaskFillOpacity, kSubtaskStrokeOpacity));
     }},
    {"route", [](Svg& s, double x, double y) { s.stroke_sample(x, y, kRoute, 3.0); }},
    {"sub-goal, in visiting order", [](Svg& s, double x, double y) { s.subgoal(x, y, "0"); }},
    {"sub-goal, unnumbered (crowded)", [](Svg& s, double x, double y) { s.crowded_subgoal(x, y); },
     true},
    {"start", [](Svg& s, double x, double y) { s.start(x, y); }},
    {"goal", [](Svg& s, double x, double y) { s.goal(x, y); }},
};

std::size_t legend_rows(bool crowded) {
  return static_cast<std::size_t>(
      std::count_if(std::begin(kLegend), std::end(kLegend),
                    [&](const LegendEntry& e) { return crowded || !e.crowded_only; }));
}

double legend_height(bool crowded) {
  return 40.0 + static_cast<double>(legend_rows(crowded)) * kLegendRow + 8.0;
}

void draw_legend(Svg& svg, double x, double y, bool crowded) {
  svg.add(R"(<g id="legend">)");
  svg.add(R"(<rect x="{:.2f}" y="{:.2f}" width="{:.2f}" height="{:.2f}" fill="#ffffff" )"
          R"(stroke="#888888" stroke-width="1"/>)",
          x, y, kLegendW, legend_height(crowded));
  svg.text(x + 12.0, y + 24.0, "Legend", 14, kWall, "start", "bold");
  double row = y + 48.0;
  for (const LegendEntry& e : kLegend) {
    if (e.crowded_only && !crowded) {
      continue;
    }
    e.symbol(svg, x + 26.0, row);
    svg.text(x + 50.0, row + 4.5, e.label, 13);
    row += kLegendRow;
  }
  svg.add("</g>");
}

}  // namespace

std::string route_to_svg(const Route& route) {
  const View v = make_view(route);
  const std::string title = fmt::format(
      "tsdplan route: method {}, L_max {:.2f} m, length {:.2f} m, "
      "{} sub-goal{}, clearance {:.2f} m",
      method_name(route.method), route.lmax_m, route.length_m, route.subgoals.size(),
      route.subgoals.size() == 1 ? "" : "s", route.clearance_m);
  const std::vector<bool> numbered = numbered_subgoals(v, route.subgoals);
  const bool crowded = std::find(numbered.begin(), numbered.end(), false) != numbered.end();
  const double legend_x = v.ox + v.width_px() + kLegendGap;
  const double width = std::max(legend_x + kLegendW + kMargin,
                                2.0 * kMargin + kTitleCharPx * static_cast<double>(title.size()));
  const double height = kTitleH + std::max(v.height_px(), legend_height(crowded)) + kBelowH;

  Svg svg;
  svg.add(R"(<?xml version="1.0" encoding="UTF-8" standalone="no"?>)");
  svg.add(R"(<svg xmlns="http://www.w3.org/2000/svg" version="1.1" width="{:.0f}" height="{:.0f}" )"
          R"(viewBox="0 0 {:.0f} {:.0f}">)",
          std::ceil(width), std::ceil(height), std::ceil(width), std::ceil(height));
  svg.add("<title>{}</title>", escape(title));
  svg.add(R"(<rect x="0" y="0" width="100%" height="100%" fill="#ffffff"/>)");
  svg.text(kMargin, 34.0, title, 16, kWall, "start", "bold");
  const bool has_workspace = route.workspace.outer.size() >= 3;
  if (has_workspace) {
    draw_workspace(svg, v, route.workspace);
  }
  draw_subtask_spaces(svg, v, route, has_workspace);
  draw_route(svg, v, route, numbered);
  draw_scale_and_extent(svg, v);
  draw_legend(svg, legend_x, v.oy, crowded);
  svg.add("</svg>");
  return std::move(svg.str());
}

}  // namespace tsd::planning
