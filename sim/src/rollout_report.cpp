// The summary JSON and the trajectory drawing of a rollout.

#include <fmt/format.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "tsd/core/svg_path.hpp"
#include "tsd/core/xml.hpp"
#include "tsd/sim/rollout.hpp"

namespace tsd::sim {

std::string summary_json(const RolloutSummary& s) {
  nlohmann::ordered_json j;
  put_tally(s, j);
  j["steps_per_s"] =
      s.wall_s > 0 ? std::round(static_cast<double>(s.control_steps) / s.wall_s) : 0.0;
  return j.dump();
}

std::string trajectories_svg(const PushEnv& env, const RolloutSummary& s,
                             const std::string& title) {
  geometry::Map m;
  m.parts.push_back({env.walls().front(), {}});
  const geometry::Box b = geometry::bounding_box(m);
  const double span = std::max(b.max.x - b.min.x, b.max.y - b.min.y);
  const double scale = 800.0 / span;
  const double pad = 40.0;
  const double w = (b.max.x - b.min.x) * scale + 2 * pad;
  const double h = (b.max.y - b.min.y) * scale + 2 * pad + 30;
  auto X = [&](double x) { return (x - b.min.x) * scale + pad; };
  auto Y = [&](double y) { return (b.max.y - y) * scale + pad + 30; };
  std::string out = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" "
      "version=\"1.1\" "
      "width=\"{:.0f}\" height=\"{:.0f}\" viewBox=\"0 0 {:.0f} {:.0f}\" font-family=\"DejaVu Sans, "
      "Arial, sans-serif\">\n"
      "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n",
      w, h, w, h);
  const std::string title_text = xml_escape(title);
  out +=
      fmt::format("<text x=\"{:.1f}\" y=\"24\" font-size=\"16\" font-weight=\"bold\">{}</text>\n",
                  pad, title_text);
  out += fmt::format(
      "<path d=\"{}\" fill=\"#f4efe1\" fill-rule=\"evenodd\" stroke=\"#222\" "
      "stroke-width=\"2\"/>\n",
      svg_rings_path(env.walls(), X, Y));
  for (const auto& e : s.episodes) {
    for (const auto& [path, colour, width] :
         {std::tuple{&e.robot_path, "#9aa7b8", 0.8},
          std::tuple{&e.pallet_path, e.success ? "#1f5fbf" : "#c0392b", 1.4}}) {
      if (path->empty()) continue;
      std::string pts;
      for (const Pose& p : *path) pts += fmt::format("{:.1f},{:.1f} ", X(p.p.x), Y(p.p.y));
      out += fmt::format(
          "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{}\" "
          "stroke-opacity=\"0.7\"/>\n",
          pts, colour, width);
    }
    if (!e.pallet_path.empty()) {
      const Vec2 a = e.pallet_path.front().p;
      const Vec2 z = e.pallet_path.back().p;
      out += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3\" fill=\"#2e8b57\"/>\n", X(a.x),
                         Y(a.y));
      out +=
          fmt::format("<rect x=\"{:.1f}\" y=\"{:.1f}\" width=\"6\" height=\"6\" fill=\"#000\"/>\n",
                      X(z.x) - 3, Y(z.y) - 3);
    }
  }
  const Vec2 g = env.goal();
  out += fmt::format(
      "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" fill=\"none\" stroke=\"#c0392b\" "
      "stroke-width=\"2\"/>\n",
      X(g.x), Y(g.y), env.config().mdp.eps_success_m * scale);
  const double ly = h - 12;
  out += fmt::format(
      "<g font-size=\"12\"><line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" "
      "stroke=\"#1f5fbf\" stroke-width=\"2\"/>"
      "<text x=\"{3:.1f}\" y=\"{4:.1f}\">pallet (success)</text>"
      "<line x1=\"{5:.1f}\" y1=\"{1:.1f}\" x2=\"{6:.1f}\" y2=\"{1:.1f}\" stroke=\"#c0392b\" "
      "stroke-width=\"2\"/>"
      "<text x=\"{7:.1f}\" y=\"{4:.1f}\">pallet (failure)</text>"
      "<line x1=\"{8:.1f}\" y1=\"{1:.1f}\" x2=\"{9:.1f}\" y2=\"{1:.1f}\" stroke=\"#9aa7b8\" "
      "stroke-width=\"2\"/>"
      "<text x=\"{10:.1f}\" y=\"{4:.1f}\">robot</text>"
      "<circle cx=\"{11:.1f}\" cy=\"{1:.1f}\" r=\"3\" fill=\"#2e8b57\"/><text x=\"{12:.1f}\" "
      "y=\"{4:.1f}\">start</text>"
      "<rect x=\"{13:.1f}\" y=\"{14:.1f}\" width=\"6\" height=\"6\" fill=\"#000\"/><text "
      "x=\"{15:.1f}\" y=\"{4:.1f}\">end</text>"
      "<circle cx=\"{16:.1f}\" cy=\"{1:.1f}\" r=\"5\" fill=\"none\" stroke=\"#c0392b\" "
      "stroke-width=\"2\"/>"
      "<text x=\"{17:.1f}\" y=\"{4:.1f}\">goal (ε_success)</text></g>\n",
      pad, ly - 4, pad + 24, pad + 28, ly, pad + 140, pad + 164, pad + 168, pad + 280, pad + 304,
      pad + 308, pad + 365, pad + 373, pad + 420, ly - 7, pad + 430, pad + 475, pad + 485);
  out += "</svg>\n";
  return out;
}

}  // namespace tsd::sim
