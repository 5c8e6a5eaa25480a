// The summary JSON, its merge, and the table row.

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "tsd/core/atomic_file.hpp"
#include "tsd/core/error.hpp"
#include "tsd/core/json_int.hpp"
#include "tsd/core/rate.hpp"
#include "tsd/transport/report.hpp"

namespace tsd::transport {
namespace {

/// The most sub-goals a summary may name (the planner refuses routes of more).
constexpr std::size_t kMaxSubgoalCount = 1'000'000;

using Json = nlohmann::ordered_json;

Json run_json(const RunInfo& r) {
  Json j;
  j["map"] = r.map;
  j["policy"] = r.policy;
  j["sle_m"] = r.sle_m;
  j["act_epsilon"] = r.act_epsilon;
  j["lmax_m"] = r.lmax_m;
  j["method"] = r.method;
  j["recovery"] = r.recovery;
  j["pass_radius_m"] = r.pass_radius_m;
  j["lookahead_m"] = r.lookahead_m;
  j["lookahead_gain"] = r.lookahead_gain;
  j["robot_start"] = r.robot_start;
  j["trials_total"] = r.trials_total;
  j["shard"] = fmt::format("{}/{}", r.shard.index, r.shard.count);
  j["subgoals"] = r.subgoals;
  j["route_length_m"] = sim::round6(r.route_length_m);
  j["clearance_m"] = sim::round6(r.clearance_m);
  return j;
}

}  // namespace

std::string summary_json(const TransportSummary& s, const RunInfo& info) {
  Json j;
  sim::put_tally(s, j);
  // Means over the successful trials, as the tally's: none without one.
  auto mean = [&](double v) { return s.successes > 0 ? Json(sim::round6(v)) : Json(nullptr); };
  j["mean_robot_approach_m"] = mean(s.mean_robot_approach_m);
  j["mean_robot_still_m"] = mean(s.mean_robot_still_m);
  j["recoveries"] = s.recoveries;
  j["motionless_failures"] = s.motionless_failures;
  j["run"] = run_json(info);
  Json trials = Json::array();
  for (const TrialRecord& r : s.records) {
    Json t;
    t["trial"] = r.index;
    t["success"] = r.success;
    t["reason"] = ending_name(r.ending);
    t["steps"] = r.steps;
    t["legs_done"] = r.legs_done;
    t["recoveries"] = r.recoveries;
    // Full precision: merged means must equal a single run's.
    t["object_distance_m"] = r.object_distance_m;
    t["robot_distance_m"] = r.robot_distance_m;
    t["robot_approach_m"] = r.robot_approach_m;
    t["robot_still_m"] = r.robot_still_m;
    t["motionless_end_steps"] = r.motionless_end_steps;
    t["time_s"] = r.time_s;
    trials.push_back(std::move(t));
  }
  j["trial_results"] = std::move(trials);
  return j.dump();
}

std::pair<TransportSummary, RunInfo> merge_summaries(const std::vector<std::string>& files) {
  if (files.empty()) throw Error(ErrorKind::kUsage, "merge", "give the shard outputs to merge");
  TransportSummary out;
  RunInfo info;
  Json first_run;
  double wall = 0.0;
  std::vector<std::string> owner;  // file of each trial index
  for (const std::string& f : files) {
    const std::string text = read_file(f);
    Json j;
    try {
      j = Json::parse(text);
      const Json& run = j.at("run");
      Json same = run;
      same.erase("shard");
      if (first_run.is_null()) {
        first_run = same;
        info.map = run.at("map").get<std::string>();
        info.policy = run.at("policy").get<std::string>();
        info.sle_m = run.at("sle_m").get<double>();
        info.act_epsilon = run.value("act_epsilon", 0.0);
        info.lmax_m = run.at("lmax_m").get<double>();
        info.method = run.at("method").get<std::string>();
        info.recovery = run.at("recovery").get<bool>();
        info.pass_radius_m = run.value("pass_radius_m", 0.0);
        info.lookahead_m = run.value("lookahead_m", 0.0);
        info.lookahead_gain = run.value("lookahead_gain", 0.0);
        info.robot_start = run.value("robot_start", std::string("near"));
        // The counts are checked before the run's table of trials is sized from them.
        info.trials_total =
            json_int(run.at("trials_total"), "run.trials_total", std::size_t{1}, kMaxTrials, f);
        info.subgoals =
            json_int(run.at("subgoals"), "run.subgoals", std::size_t{0}, kMaxSubgoalCount, f);
        info.route_length_m = run.at("route_length_m").get<double>();
        info.clearance_m = run.value("clearance_m", 0.0);
        out.seed = json_int(j.at("seed"), "seed", std::uint64_t{0},
                            std::numeric_limits<std::uint64_t>::max(), f);
        owner.assign(info.trials_total, "");
      } else if (same != first_run ||
                 json_int(j.at("seed"), "seed", std::uint64_t{0},
                          std::numeric_limits<std::uint64_t>::max(), f) != out.seed) {
        throw Error(
            ErrorKind::kInvalidData, f,
            fmt::format(
                "not a shard of the same run as {} (map, policy, lmax, method, "
                "recovery, pass radius, lookahead, robot start, trials and seed must agree)",
                files.front()));
      }
      wall += j.at("wall_s").get<double>();
      for (const Json& t : j.at("trial_results")) {
        TrialRecord r;
        r.index = json_int(t.at("trial"), "trial", std::size_t{0}, kMaxTrials, f);
        r.success = t.at("success").get<bool>();
        const std::string reason = t.at("reason").get<std::string>();
        const std::optional<Ending> ending = ending_named(reason);
        if (!ending) {
          throw Error(ErrorKind::kInvalidData, f,
                      fmt::format("corrupt: trial reason '{}' is none of collision, no_progress, "
                                  "step_limit, success",
                                  reason));
        }
        r.ending = *ending;
        if (r.success != (r.ending == Ending::kSuccess)) {
          throw Error(ErrorKind::kInvalidData, f,
                      fmt::format("corrupt: trial {} has success {} but reason '{}'", r.index,
                                  r.success, reason));
        }
        r.steps = json_int(t.at("steps"), "steps", 0, std::numeric_limits<int>::max(), f);
        r.legs_done =
            json_int(t.at("legs_done"), "legs_done", 0, std::numeric_limits<int>::max(), f);
        r.recoveries =
            json_int(t.at("recoveries"), "recoveries", 0, std::numeric_limits<int>::max(), f);
        r.object_distance_m = t.at("object_distance_m").get<double>();
        r.robot_distance_m = t.at("robot_distance_m").get<double>();
        r.robot_approach_m = t.value("robot_approach_m", 0.0);
        r.robot_still_m = t.value("robot_still_m", 0.0);
        r.motionless_end_steps =
            json_int(t.value("motionless_end_steps", Json(0)), "motionless_end_steps", 0,
                     std::numeric_limits<int>::max(), f);
        r.time_s = t.at("time_s").get<double>();
        if (r.index >= owner.size()) {
          throw Error(
              ErrorKind::kInvalidData, f,
              fmt::format("trial {} is outside the run's {} trials", r.index, owner.size()));
        }
        if (!owner[r.index].empty()) {
          throw Error(ErrorKind::kInvalidData, f,
                      fmt::format("trial {} is also in {}", r.index, owner[r.index]));
        }
        owner[r.index] = f;
        out.records.push_back(std::move(r));
      }
    } catch (const nlohmann::json::exception& e) {
      throw Error(ErrorKind::kInvalidData, f,
                  fmt::format("not a tsdtransport --json output ({})", e.what()));
    }
  }
  std::size_t missing = 0;
  std::size_t first_missing = 0;
  for (std::size_t i = 0; i < owner.size(); ++i) {
    if (owner[i].empty() && missing++ == 0) first_missing = i;
  }
  if (missing > 0) {
    throw Error(ErrorKind::kInvalidData, files.front(),
                fmt::format("{} of the run's {} trials are in none of the files (first: trial {})",
                            missing, owner.size(), first_missing));
  }
  std::sort(out.records.begin(), out.records.end(),
            [](const TrialRecord& a, const TrialRecord& b) { return a.index < b.index; });
  summarise(out);
  out.wall_s = wall;
  info.shard = Shard{0, 1};
  return {out, info};
}

std::string table_header() {
  return "| environment | SLE | L_max^w | success/trials (rate) | object travel | robot travel |\n"
         "| --- | --- | --- | --- | --- | --- |\n";
}

std::string table_row(const TransportSummary& s, const RunInfo& info) {
  const std::string env = std::filesystem::path(info.map).stem().string();
  const std::string sle = info.sle_m > 0              ? fmt::format("{:g} m", info.sle_m)
                          : info.policy == "scripted" ? std::string("scripted")
                                                      : std::string("end-to-end");
  const std::string lmax = info.lmax_m > 0 ? fmt::format("{:g} m", info.lmax_m) : "-";
  const bool any = s.successes > 0;
  return fmt::format("| {} | {} | {} | {} | {} | {} |\n", env, sle, lmax,
                     format_successes(s.successes, s.trials),
                     any ? fmt::format("{:.2f} m", s.mean_object_distance_m) : "-",
                     any ? fmt::format("{:.2f} m", s.mean_robot_distance_m) : "-");
}

std::string trajectories_csv(const TransportSummary& s, double control_period_s) {
  std::string out =
      "trial,step,t_s,subgoal,robot_x,robot_y,robot_theta,object_x,object_y,object_theta\n";
  for (const TrialRecord& r : s.records) {
    for (std::size_t i = 0; i < r.robot_path.size(); ++i) {
      const Pose& a = r.robot_path[i];
      const Pose& o = r.pallet_path[i];
      out += fmt::format("{},{},{:.1f},{},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f}\n", r.index, i,
                         static_cast<double>(i) * control_period_s, r.leg_of_step[i], a.p.x, a.p.y,
                         a.theta, o.p.x, o.p.y, o.theta);
    }
  }
  return out;
}

}  // namespace tsd::transport
