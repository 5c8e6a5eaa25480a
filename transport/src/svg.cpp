// Trajectories over the map, as in the paper's Figures 6–9: the object's paths on the left, the
// robot's on the right, the sub-goals marked.

#include <fmt/format.h>

#include <algorithm>

#include "tsd/core/svg_path.hpp"
#include "tsd/core/xml.hpp"
#include "tsd/transport/report.hpp"

namespace tsd::transport {
namespace {

// Ten distinguishable colours (Tableau 10).
constexpr const char* kColours[] = {"#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f",
                                    "#edc948", "#b07aa1", "#ff9da7", "#9c755f", "#bab0ac"};

}  // namespace

std::string trajectories_svg(const TransportTask& task, const TransportSummary& s,
                             const std::string& title) {
  geometry::Map m;
  m.parts.push_back(task.workspace);
  const geometry::Box b = geometry::bounding_box(m);
  const double span = std::max(b.max.x - b.min.x, b.max.y - b.min.y);
  const double scale = 560.0 / span;
  const double pad = 30.0;
  const double top = 50.0;
  const double pw = (b.max.x - b.min.x) * scale;  // one panel
  const double ph = (b.max.y - b.min.y) * scale;
  const double w = 2 * pw + 3 * pad;
  const double h = ph + top + pad + 30;
  std::string out = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
      "version=\"1.1\" width=\"{0:.0f}\" height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} {1:.0f}\" "
      "font-family=\"DejaVu Sans, Arial, sans-serif\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n"
      "<text x=\"{2:.1f}\" y=\"22\" font-size=\"15\" font-weight=\"bold\">{3}</text>\n",
      w, h, pad, xml_escape(title));
  std::vector<const TrialRecord*> shown;
  for (const TrialRecord& r : s.records) {
    if (!r.pallet_path.empty() && shown.size() < 10) shown.push_back(&r);
  }
  std::vector<Ring> rings{task.workspace.outer};
  rings.insert(rings.end(), task.workspace.holes.begin(), task.workspace.holes.end());
  for (int panel = 0; panel < 2; ++panel) {
    const double ox = pad + panel * (pw + pad);
    auto X = [&](double x) { return ox + (x - b.min.x) * scale; };
    auto Y = [&](double y) { return top + (b.max.y - y) * scale; };
    out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"13\">{}</text>\n", ox, top - 8,
                       panel == 0 ? "object (pallet centre)" : "robot");
    out += fmt::format(
        "<path d=\"{}\" fill=\"#f4efe1\" fill-rule=\"evenodd\" stroke=\"#222\" "
        "stroke-width=\"1.5\"/>\n",
        svg_rings_path(rings, X, Y));
    // The planned sub-goals (before any re-planning), numbered, and the route through them.
    std::string route = fmt::format("{:.1f},{:.1f} ", X(task.start.x), Y(task.start.y));
    for (const Vec2& g : task.subgoals) route += fmt::format("{:.1f},{:.1f} ", X(g.x), Y(g.y));
    out += fmt::format(
        "<polyline points=\"{}\" fill=\"none\" stroke=\"#999\" stroke-width=\"1\" "
        "stroke-dasharray=\"4 3\"/>\n",
        route);
    for (std::size_t i = 0; i < shown.size(); ++i) {
      const auto& path = panel == 0 ? shown[i]->pallet_path : shown[i]->robot_path;
      std::string pts;
      const std::size_t stride = std::max<std::size_t>(1, path.size() / 2000);
      for (std::size_t k = 0; k < path.size(); k += stride) {
        pts += fmt::format("{:.1f},{:.1f} ", X(path[k].p.x), Y(path[k].p.y));
      }
      pts += fmt::format("{:.1f},{:.1f}", X(path.back().p.x), Y(path.back().p.y));
      out += fmt::format(
          "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.2\" "
          "stroke-opacity=\"0.8\"{}/>\n",
          pts, kColours[i % 10], shown[i]->success ? "" : " stroke-dasharray=\"5 2\"");
      if (!shown[i]->success) {
        out += fmt::format(
            "<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"14\" fill=\"#c0392b\" "
            "text-anchor=\"middle\">×</text>\n",
            X(path.back().p.x), Y(path.back().p.y) + 5);
      }
    }
    for (std::size_t i = 0; i < task.subgoals.size(); ++i) {
      const Vec2 g = task.subgoals[i];
      const bool last = i + 1 == task.subgoals.size();
      out += fmt::format(
          "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" fill=\"{}\" stroke=\"#c0392b\" "
          "stroke-width=\"1.5\"/><text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"9\" "
          "fill=\"#c0392b\">{}</text>\n",
          X(g.x), Y(g.y), std::max(3.0, 0.3 * scale), last ? "#f5b7b1" : "none", X(g.x) + 5,
          Y(g.y) - 5, last ? "goal" : std::to_string(i));
    }
    out +=
        fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"7\" height=\"7\" fill=\"#2e8b57\"/>\n",
                    X(task.start.x) - 3.5, Y(task.start.y) - 3.5);
  }
  out += fmt::format(
      "<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"12\">{} trials drawn, one colour each "
      "(dashed, ×: failed); green square: start; red circles: sub-goals (radius ε_success); "
      "grey dashes: planned route</text>\n",
      pad, h - 12, shown.size());
  out += "</svg>\n";
  return out;
}

}  // namespace tsd::transport
