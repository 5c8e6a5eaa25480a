#include "tsd/transport/run_route.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "tsd/core/error.hpp"

namespace tsd::transport {

void check_model_reach(const std::string& model, double sle_m, const TransportConfig& config,
                       double lmax_m, bool end_to_end) {
  if (end_to_end) return;
  if (sle_m == 0) {
    throw Error(ErrorKind::kUsage, "--model",
                model +
                    " was trained end to end in a map, not in an SLE: run it with "
                    "--end-to-end");
  }
  const bool pursuing = config.pursuit.on();
  const double reach = pursuing ? config.pursuit.lookahead_m : lmax_m;
  if (sle_m >= 2 * reach - 1e-9) return;
  throw Error(ErrorKind::kUsage, pursuing ? "--lookahead" : "--lmax",
              fmt::format("{} need{} a model trained in an SLE of at least {:g} m (2 × {}); {} "
                          "was trained in {:g} m and never saw such distances",
                          pursuing ? fmt::format("a goal {:g} m ahead", reach)
                                   : fmt::format("{:g} m legs", reach),
                          pursuing ? "s" : "", 2 * reach,
                          pursuing ? "the lookahead"
                                   : "L_max^w; with --lookahead 0 the model is shown each sub-goal",
                          model, sle_m));
}

namespace {

RunRoute plan_or_auto(const geometry::Map& map, const planning::PlannerConfig& config,
                      const planning::Endpoints& ends, bool paper_else_auto) {
  RunRoute out{planning::plan_route(map, config, ends), config, std::nullopt};
  if (!paper_else_auto || out.plan.failure != planning::PlanFailure::kMidpointGraphDisconnected) {
    return out;
  }
  planning::PlannerConfig fallback = config;
  fallback.method = planning::Method::kAuto;
  planning::PlanResult second = planning::plan_route(map, fallback, ends);
  if (!second.ok()) return out;
  out.fell_back = out.plan.message.substr(0, out.plan.message.find(';'));
  out.plan = std::move(second);
  out.config = fallback;
  return out;
}

}  // namespace

RunRoute plan_run_route(const geometry::Map& map, const planning::PlannerConfig& config,
                        const planning::Endpoints& ends, bool paper_else_auto) {
  RunRoute out = plan_or_auto(map, config, ends, paper_else_auto);
  if (!out.plan.ok() || config.turn_room_m <= 0 || config.method == planning::Method::kFootprint) {
    return out;
  }
  planning::PlannerConfig wide = config;
  wide.clearance_m = config.clearance_m + config.turn_room_m;
  RunRoute w;
  try {
    w = plan_or_auto(map, wide, ends, paper_else_auto);
  } catch (const Error&) {
    return out;  // the wider route breaks a limit the asked one keeps (e.g. too many legs)
  }
  if (!w.plan.ok() || w.plan.route.length_m > kWidenedLengthRatio * out.plan.route.length_m) {
    return out;
  }
  w.asked_clearance_m = config.clearance_m;  // widened
  if (w.fell_back && !out.fell_back) {
    *w.fell_back += fmt::format(" widened by the {:g} m turn room", config.turn_room_m);
    w.widened_off_paper = true;
  }
  return w;
}

std::optional<std::string> fallback_note(const RunRoute& route) {
  if (!route.fell_back) return std::nullopt;
  if (route.widened_off_paper) {
    return fmt::format(
        "planning with --method auto, whose route keeps the turn room from the walls ({}; "
        "--method paper pushes the paper's route)",
        *route.fell_back);
  }
  return fmt::format("the paper's method has no route ({}); planning with --method auto",
                     *route.fell_back);
}

void make_end_to_end(planning::PlannerConfig& plan, TransportConfig& config, bool keep_leg_steps,
                     int end_to_end_steps) {
  plan.lmax_m = 1e6;
  plan.method = planning::Method::kAuto;
  plan.turn_room_m = 0.0;
  config.pursuit.lookahead_m = 0.0;
  if (!keep_leg_steps) config.leg_step_limit = end_to_end_steps;
}

std::vector<double> lengthwise(const std::vector<Vec2>& subgoals,
                               const std::vector<double>& headings, Vec2 start, double reach_m) {
  std::vector<double> out = headings;
  const std::size_t n = std::min(out.size(), subgoals.size());
  // Backwards: the route's length from each sub-goal to the next one with a planned heading.
  double to_headed = INFINITY;
  for (std::size_t k = n; k-- > 0;) {
    if (std::isfinite(headings[k])) {
      to_headed = 0.0;
      continue;
    }
    if (k + 1 < n) to_headed += distance(subgoals[k], subgoals[k + 1]);
    if (to_headed > reach_m) continue;
    const Vec2 from = k == 0 ? start : subgoals[k - 1];
    out[k] = std::atan2(subgoals[k].y - from.y, subgoals[k].x - from.x);
  }
  return out;
}

TransportTask task_along(const geometry::Map& map, const RunRoute& route,
                         const sim::SimConfig& world, bool end_to_end) {
  const planning::Route& r = route.plan.route;
  TransportTask task;
  task.env.sim = world;
  task.workspace = r.workspace;
  task.start = r.start;
  task.subgoals = end_to_end ? std::vector<Vec2>{r.goal} : r.subgoals;
  if (!end_to_end) task.subgoal_headings = lengthwise(r.subgoals, r.subgoal_headings, r.start);
  if (!end_to_end) {
    task.replan = replanner(map, route.config, r.goal, route.asked_clearance_m);
  }
  return task;
}

void describe_run(RunInfo& info, const std::string& map, const RunRoute& route,
                  const std::string& method, const TransportConfig& config,
                  std::size_t trials_total, Shard shard, bool end_to_end) {
  info.map = map;
  info.lmax_m = end_to_end ? 0.0 : route.config.lmax_m;
  info.method = end_to_end ? "end-to-end" : method;
  info.recovery = config.recovery;
  info.pass_radius_m = config.pass_radius_m;
  info.lookahead_m = config.pursuit.lookahead_m;
  info.lookahead_gain = config.pursuit.on() ? config.pursuit.gain : 0.0;
  info.trials_total = trials_total;
  info.shard = shard;
  info.subgoals = route.plan.route.subgoals.size();
  info.route_length_m = route.plan.route.length_m;
  info.clearance_m = route.config.clearance_m;
}

Replanner replanner(const geometry::Map& map, const planning::PlannerConfig& config, Vec2 goal,
                    std::optional<double> asked_clearance_m) {
  auto shared = std::make_shared<const geometry::Map>(map);
  return [shared, config, goal, asked_clearance_m](Vec2 pallet) -> std::optional<Subgoals> {
    const planning::Endpoints from{pallet, goal};
    // Smaller discs next (a widened route's asked clearance, then the bare half-diagonal);
    // footprint plans its rectangle either way, so once.
    std::vector<double> clearances{config.clearance_m};
    if (asked_clearance_m && *asked_clearance_m < config.clearance_m) {
      clearances.push_back(*asked_clearance_m);
    }
    if (config.method != planning::Method::kFootprint) {
      clearances.push_back(planning::kPalletHalfDiagonal);
    }
    for (const double clearance : clearances) {
      planning::PlannerConfig c = config;
      c.clearance_m = std::min(c.clearance_m, clearance);
      try {
        const planning::PlanResult r = planning::plan_route(*shared, c, from);
        if (r.ok()) {
          return Subgoals{r.route.subgoals,
                          lengthwise(r.route.subgoals, r.route.subgoal_headings, pallet)};
        }
      } catch (const Error&) {
        // The pallet is off the free space it can be planned in: keep the old sub-goals.
      }
    }
    return std::nullopt;
  };
}

}  // namespace tsd::transport
