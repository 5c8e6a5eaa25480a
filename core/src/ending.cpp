#include "tsd/core/ending.hpp"

#include <array>
#include <utility>

namespace tsd {
namespace {

constexpr std::array<std::pair<Ending, std::string_view>, 4> kNames = {{
    {Ending::kCollision, "collision"},
    {Ending::kNoProgress, "no_progress"},
    {Ending::kStepLimit, "step_limit"},
    {Ending::kSuccess, "success"},
}};

}  // namespace

std::string_view ending_name(Ending e) {
  for (const auto& [ending, name] : kNames) {
    if (ending == e) return name;
  }
  return "";
}

std::optional<Ending> ending_named(std::string_view name) {
  for (const auto& [ending, n] : kNames) {
    if (n == name) return ending;
  }
  return std::nullopt;
}

}  // namespace tsd
