// Trajectories over the map, as in the paper's Figures 6–9: the object's paths on the left, the
// robot's on the right, the sub-goals marked.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "tsd/core/svg_path.hpp"
#include "tsd/core/xml.hpp"
#include "tsd/transport/report.hpp"

namespace tsd::transport {
namespace {

// Ten distinguishable colours (Tableau 10).
constexpr const char* kColours[] = {"#4e79a7", "#f28e2b", "#e15759", "#76b7b2", "#59a14f",
                                    "#edc948", "#b07aa1", "#ff9da7", "#9c755f", "#bab0ac"};

/// A round length (1, 2 or 5 times a power of ten) at most a quarter of `width_m`, m.
double bar_length(double width_m) {
  const double target = std::max(width_m, 1e-9) / 4.0;
  const double base = std::pow(10.0, std::floor(std::log10(target)));
  double best = base;
  for (double k : {2.0, 5.0}) {
    if (k * base <= target) best = k * base;
  }
  return best;
}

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
  const double w = std::max(2 * pw + 3 * pad, 720.0);
  const double h = ph + top + pad + 78;  // below the panels: scale bars, two caption lines
  // The title in one line inside the frame: DejaVu Sans Bold is about 0.62 em per character.
  const double title_px =
      std::min(15.0, (w - 2 * pad) / (0.62 * std::max<std::size_t>(1, title.size())));
  std::string out = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
      "version=\"1.1\" width=\"{0:.0f}\" height=\"{1:.0f}\" viewBox=\"0 0 {0:.0f} {1:.0f}\" "
      "font-family=\"DejaVu Sans, Arial, sans-serif\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n"
      "<text x=\"{2:.1f}\" y=\"22\" font-size=\"{4:.1f}\" font-weight=\"bold\">{3}</text>\n",
      w, h, pad, xml_escape(title), title_px);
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
    // Labels that would overlap one already placed are left out (the goal's never).
    std::vector<Vec2> labels;
    for (std::size_t k = task.subgoals.size(); k-- > 0;) {
      const Vec2 g = task.subgoals[k];
      const bool last = k + 1 == task.subgoals.size();
      out += fmt::format(
          "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" fill=\"{}\" stroke=\"#c0392b\" "
          "stroke-width=\"1.5\"/>\n",
          X(g.x), Y(g.y), std::max(3.0, 0.3 * scale), last ? "#f5b7b1" : "none");
      const Vec2 at{X(g.x) + 5, Y(g.y) - 5};
      const bool crowded = std::any_of(labels.begin(), labels.end(), [at](Vec2 l) {
        return std::abs(l.x - at.x) < 16 && std::abs(l.y - at.y) < 11;
      });
      if (crowded && !last) continue;
      labels.push_back(at);
      out += fmt::format(
          "<text x=\"{:.1f}\" y=\"{:.1f}\" font-size=\"9\" fill=\"#c0392b\">{}</text>\n", at.x,
          at.y, last ? "goal" : std::to_string(k));
    }
    // A scale bar under the panel.
    const double bar = bar_length(b.max.x - b.min.x);
    const double by = top + ph + 22;
    out += fmt::format(
        "<g stroke=\"#222\" stroke-width=\"2\"><line x1=\"{0:.1f}\" y1=\"{2:.1f}\" x2=\"{1:.1f}\" "
        "y2=\"{2:.1f}\" stroke-width=\"3\"/><line x1=\"{0:.1f}\" y1=\"{3:.1f}\" x2=\"{0:.1f}\" "
        "y2=\"{4:.1f}\"/><line x1=\"{1:.1f}\" y1=\"{3:.1f}\" x2=\"{1:.1f}\" y2=\"{4:.1f}\"/></g>"
        "<text x=\"{5:.1f}\" y=\"{6:.1f}\" font-size=\"12\">{7:g} m</text>\n",
        ox, ox + bar * scale, by, by - 5, by + 5, ox + bar * scale + 8, by + 4, bar);
    out +=
        fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"7\" height=\"7\" fill=\"#2e8b57\"/>\n",
                    X(task.start.x) - 3.5, Y(task.start.y) - 3.5);
  }
  out += fmt::format(
      "<text x=\"{0:.1f}\" y=\"{1:.1f}\" font-size=\"12\">{3} trials drawn, one colour each "
      "(dashed, ×: failed); green square: start</text>\n"
      "<text x=\"{0:.1f}\" y=\"{2:.1f}\" font-size=\"12\">red circles: sub-goals (radius "
      "ε_success); grey dashes: planned route</text>\n",
      pad, h - 30, h - 12, shown.size());
  out += "</svg>\n";
  return out;
}

}  // namespace tsd::transport
