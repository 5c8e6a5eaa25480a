#include "tsd/viewer/page.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>

#include "assets.hpp"
#include "tsd/core/error.hpp"
#include "tsd/core/xml.hpp"

namespace tsd::viewer {
namespace {

using nlohmann::json;

double mm(double x) {
  return std::round(x * 1000.0) / 1000.0;
}

json point(Vec2 p) {
  return json::array({mm(p.x), mm(p.y)});
}

json points(const std::vector<Vec2>& ps) {
  json a = json::array();
  for (const Vec2& p : ps) a.push_back(point(p));
  return a;
}

json flat_poses(const std::vector<Pose>& poses) {
  json a = json::array();
  for (const Pose& p : poses) {
    a.push_back(mm(p.p.x));
    a.push_back(mm(p.p.y));
    a.push_back(mm(p.theta));
  }
  return a;
}

json scene_json(const Scene& s) {
  json j;
  j["kind"] = s.kind == Scene::Kind::kPlan        ? "plan"
              : s.kind == Scene::Kind::kTransport ? "transport"
                                                  : "sim";
  j["title"] = s.title;
  j["command"] = s.command;
  j["summary"] = s.summary;
  json map = json::array();
  for (const geometry::PolygonData& part : s.map) {
    json holes = json::array();
    for (const Ring& h : part.holes) holes.push_back(points(h));
    map.push_back({{"outer", points(part.outer)}, {"holes", holes}});
  }
  j["map"] = map;
  j["start"] = point(s.start);
  std::vector<Vec2> route{s.start};
  route.insert(route.end(), s.subgoals.begin(), s.subgoals.end());
  j["route"] = points(route);
  j["goal"] = s.goal ? point(*s.goal) : json(nullptr);
  json headings = json::array();
  // None (null) where the route plans no heading (the disc's stretches).
  for (const double h : s.subgoal_headings) {
    headings.push_back(std::isfinite(h) ? json(mm(h)) : json(nullptr));
  }
  j["headings"] = headings;
  j["pallet"] = {s.pallet_length_m, s.pallet_width_m};
  j["robot"] = {s.robot_length_m, s.robot_width_m};
  j["dt"] = s.control_period_s;
  j["every"] = s.every;
  json tracks = json::array();
  for (const Track& t : s.tracks) {
    tracks.push_back({{"index", t.index},
                      {"seed", t.seed},
                      {"success", t.success},
                      {"ending", std::string(ending_name(t.ending))},
                      {"steps", t.steps},
                      {"legs_done", t.legs_done},
                      {"recoveries", t.recovery_steps},
                      {"subgoals", points(t.subgoals)},
                      {"step", t.step},
                      {"pallet", flat_poses(t.pallet)},
                      {"robot", flat_poses(t.robot)},
                      {"leg", t.leg}});
  }
  j["trials"] = tracks;
  return j;
}

std::string legend(const Scene& s) {
  auto item = [](const std::string& swatch, const std::string& text) {
    return fmt::format("<li><svg viewBox=\"0 0 28 14\">{}</svg>{}</li>\n", swatch,
                       xml_escape(text));
  };
  std::string out;
  out += item(R"(<rect x="1" y="1" width="26" height="12" fill="#fff" stroke="#333"/>)",
              "free space (walls drawn round it)");
  out += item(R"(<rect x="1" y="1" width="26" height="12" fill="#9a9a9a"/>)", "walls, obstacles");
  if (s.kind != Scene::Kind::kSim) {
    out += item(
        R"(<line x1="1" y1="7" x2="27" y2="7" stroke="#2a6fdb" stroke-width="2" stroke-dasharray="4 2"/>)",
        "route");
    out += item(R"(<circle cx="14" cy="7" r="5" fill="#2a6fdb"/>)",
                "sub-goal, numbered (hover: where, leg length)");
  }
  if (s.kind == Scene::Kind::kPlan) {
    if (!s.subgoal_headings.empty()) {
      out += item(
          R"(<rect x="4" y="2" width="20" height="10" fill="none" stroke="#2a6fdb"/><line x1="14" y1="7" x2="24" y2="7" stroke="#2a6fdb"/>)",
          fmt::format("the pallet ({:g} × {:g} m) at a sub-goal, at its planned heading",
                      s.pallet_length_m, s.pallet_width_m));
    }
    out += item(R"(<circle cx="14" cy="7" r="5" fill="#2a9d3a"/>)", "start");
    if (s.goal)
      out += item(R"(<circle cx="14" cy="7" r="5" fill="none" stroke="#c0392b" stroke-width="2"/>)",
                  "goal");
    return out;
  }
  out += item(R"(<circle cx="14" cy="7" r="5" fill="#f39c12"/>)",
              s.kind == Scene::Kind::kSim ? "the goal" : "the sub-goal in force");
  out += item(
      R"(<rect x="4" y="2" width="20" height="10" fill="#c8a165" stroke="#5b4424"/><line x1="14" y1="7" x2="24" y2="7" stroke="#e74c3c" stroke-width="2"/>)",
      fmt::format("pallet, {:g} × {:g} m, heading in red", s.pallet_length_m, s.pallet_width_m));
  out += item(R"(<rect x="9" y="2" width="10" height="10" fill="#333"/>)",
              fmt::format("robot, {:g} × {:g} m", s.robot_length_m, s.robot_width_m));
  out += item(R"(<line x1="1" y1="7" x2="27" y2="7" stroke="#2a9d3a" stroke-width="3"/>)",
              "the pallet's centre so far");
  out += item(R"(<line x1="1" y1="7" x2="27" y2="7" stroke="#8e44ad" stroke-width="2"/>)",
              "the robot's centre so far");
  if (s.kind == Scene::Kind::kTransport) {
    out += item(R"(<path d="M9,2l10,10m0,-10l-10,10" stroke="#d35400" stroke-width="2"/>)",
                "a recovery began here");
  }
  out += item(R"(<circle cx="14" cy="7" r="5" fill="none" stroke="#c0392b" stroke-width="2"/>)",
              "where a failed trial ended");
  out += fmt::format("<li>poses every {} control step{} ({:g} s)</li>\n", s.every,
                     s.every == 1 ? "" : "s", s.every * s.control_period_s);
  return out;
}

/// `page` with each key replaced by its value, the keys found in this order (a value cannot
/// be mistaken for a later key).
std::string fill(const std::string& page,
                 const std::vector<std::pair<std::string, std::string>>& values) {
  std::string out;
  std::size_t from = 0;
  for (const auto& [key, value] : values) {
    const std::size_t at = page.find(key, from);
    if (at == std::string::npos) {
      throw Error(ErrorKind::kInternal, "", "viewer page template lacks " + key);
    }
    out.append(page, from, at - from);
    out += value;
    from = at + key.size();
  }
  out.append(page, from, std::string::npos);
  return out;
}

}  // namespace

int decimation(std::size_t poses) {
  return static_cast<int>(std::max<std::size_t>(1, (poses + kMaxPagePoses - 1) / kMaxPagePoses));
}

Track decimated(Track t, int every) {
  if (every <= 1 || t.step.empty()) return t;
  Track out = t;
  out.step.clear();
  out.pallet.clear();
  out.robot.clear();
  out.leg.clear();
  for (std::size_t i = 0; i < t.step.size(); ++i) {
    if (t.step[i] % every == 0 || i + 1 == t.step.size()) {
      out.step.push_back(t.step[i]);
      out.pallet.push_back(t.pallet[i]);
      out.robot.push_back(t.robot[i]);
      out.leg.push_back(t.leg[i]);
    }
  }
  return out;
}

std::string page_html(const Scene& scene) {
  for (const Track& t : scene.tracks) {
    if (t.pallet.size() != t.step.size() || t.robot.size() != t.step.size() ||
        t.leg.size() != t.step.size() || t.step.empty()) {
      throw Error(
          ErrorKind::kInternal, "",
          fmt::format("viewer: track {} has {} steps, {} pallet and {} robot poses, {} "
                      "legs (need the same number, at least one)",
                      t.index, t.step.size(), t.pallet.size(), t.robot.size(), t.leg.size()));
    }
  }
  // '<' only occurs inside JSON strings, where \u003c means the same: no "</script>" can end
  // the data early.
  std::string data;
  // A file name or argument that is not UTF-8 is shown with U+FFFD, not refused.
  for (const char c : scene_json(scene).dump(-1, ' ', false, json::error_handler_t::replace)) {
    if (c == '<') {
      data += "\\u003c";
    } else {
      data += c;
    }
  }
  return fill(detail::kPageHtml, {{"@TITLE@", xml_escape(scene.title)},
                                  {"@STYLE@", detail::kReplayCss},
                                  {"@LEGEND@", legend(scene)},
                                  {"@DATA@", data},
                                  {"@SCRIPT@", detail::kReplayJs}});
}

}  // namespace tsd::viewer
