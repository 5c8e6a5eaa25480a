#include "tsd/sim/tally.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

namespace tsd::sim {

void RunTally::add(bool success, Ending ending, int steps, double object_m, double robot_m,
                   double time_s) {
  ++trials;
  control_steps += static_cast<std::uint64_t>(steps);
  if (success) {
    ++successes;
    mean_object_distance_m += object_m;
    mean_robot_distance_m += robot_m;
    mean_time_s += time_s;
  } else {
    ++failures[ending];
  }
}

void RunTally::finish() {
  if (successes > 0) {
    const auto k = static_cast<double>(successes);
    mean_object_distance_m /= k;
    mean_robot_distance_m /= k;
    mean_time_s /= k;
  }
  success_rate = trials > 0 ? static_cast<double>(successes) / static_cast<double>(trials) : 0.0;
}

double round6(double v) {
  return std::round(v * 1e6) / 1e6;
}

void put_tally(const RunTally& t, nlohmann::ordered_json& j) {
  using Json = nlohmann::ordered_json;
  // Means over the successes: none without one.
  auto mean = [&t](double v) { return t.successes > 0 ? Json(round6(v)) : Json(nullptr); };
  j["trials"] = t.trials;
  j["successes"] = t.successes;
  j["success_rate"] = round6(t.success_rate);
  j["mean_object_distance_m"] = mean(t.mean_object_distance_m);
  j["mean_robot_distance_m"] = mean(t.mean_robot_distance_m);
  j["mean_time_s"] = mean(t.mean_time_s);
  j["failures"] = Json::object();
  for (const auto& [ending, n] : t.failures) j["failures"][std::string(ending_name(ending))] = n;
  j["seed"] = t.seed;
  j["wall_s"] = round6(t.wall_s);
  j["control_steps"] = t.control_steps;
}

}  // namespace tsd::sim
