// What a tsdtransport run writes, by its flags.

#include <fmt/format.h>

#include "tsd/transport/report.hpp"
#include "tsd/viewer/run_scenes.hpp"
#include "tsdtransport_cli.hpp"

namespace tsd::apps {

std::vector<OutputFile> transport_outputs(
    const TransportArgs& a, const transport::TransportTask& task, const sim::PolicyFactory& policy,
    const transport::TransportSummary& summary, const transport::RunInfo& info,
    const viewer::TrialPick& pick, const std::string& command) {
  std::vector<OutputFile> outputs;
  if (!a.svg_path.empty()) {
    const std::string title =
        fmt::format("{}: {}, L_max {:g} m, {} method: {}/{} successes", a.map_path, info.policy,
                    info.lmax_m, a.method, summary.successes, summary.trials);
    outputs.emplace_back(a.svg_path, transport::trajectories_svg(task, summary, title));
  }
  if (!a.html_path.empty()) {
    std::vector<std::string> lines = viewer::tally_lines(summary);
    lines.insert(lines.begin(),
                 fmt::format("{} · {} method · L_max {:g} m · {} sub-goals, {:.1f} m", info.policy,
                             a.method, info.lmax_m, info.subgoals, info.route_length_m));
    outputs.emplace_back(a.html_path,
                         viewer::page_html(viewer::transport_scene(
                             task, policy, a.config, summary, pick,
                             {fmt::format("{}: {}", a.map_path, info.policy), command, lines})));
  }
  if (!a.trajectories_path.empty()) {
    outputs.emplace_back(a.trajectories_path,
                         transport::trajectories_csv(summary, task.env.sim.control_period_s));
  }
  if (!a.json_path.empty()) {
    outputs.emplace_back(a.json_path, transport::summary_json(summary, info) + "\n");
  }
  if (a.json_path != "-") {
    outputs.emplace_back("-", transport::table_header() + transport::table_row(summary, info));
  }
  return outputs;
}

}  // namespace tsd::apps
