#include "tsd/sim/world_file.hpp"

#include <fmt/format.h>

#include <limits>
#include <nlohmann/json.hpp>
#include <variant>

#include "tsd/core/atomic_file.hpp"
#include "tsd/core/error.hpp"

namespace tsd::sim {

namespace {

using json = nlohmann::json;

/// One field of a world file: where it sits in the JSON and in SimConfig.
struct Field {
  const char* group;  ///< "" for a top-level key
  const char* key;
  std::variant<double SimConfig::*, int SimConfig::*> member;
};

/// The one table every reader, writer and comparison goes through.
const Field kFields[] = {
    {"robot", "length_m", &SimConfig::robot_length_m},
    {"robot", "width_m", &SimConfig::robot_width_m},
    {"robot", "mass_kg", &SimConfig::robot_mass_kg},
    {"robot", "drive_force_n", &SimConfig::drive_force_n},
    {"robot", "lateral_force_n", &SimConfig::lateral_force_n},
    {"robot", "drive_torque_nm", &SimConfig::drive_torque_nm},
    {"robot", "velocity_gain", &SimConfig::velocity_gain},
    {"robot", "velocity_integral_gain", &SimConfig::velocity_integral_gain},
    {"robot", "turn_gain", &SimConfig::turn_gain},
    {"robot", "turn_integral_gain", &SimConfig::turn_integral_gain},
    {"object", "length_m", &SimConfig::pallet_length_m},
    {"object", "width_m", &SimConfig::pallet_width_m},
    {"object", "mass_kg", &SimConfig::pallet_mass_kg},
    {"object", "ground_friction", &SimConfig::pallet_ground_friction},
    {"object", "friction_grid", &SimConfig::pallet_friction_grid},
    {"contacts", "robot_object_friction", &SimConfig::robot_pallet_friction},
    {"contacts", "wall_friction", &SimConfig::wall_friction},
    {"contacts", "restitution", &SimConfig::restitution},
    {"time", "control_period_s", &SimConfig::control_period_s},
    {"time", "substeps", &SimConfig::substeps},
    {"time", "velocity_iterations", &SimConfig::velocity_iterations},
    {"time", "position_iterations", &SimConfig::position_iterations},
    {"", "gravity_mps2", &SimConfig::gravity_mps2},
};

std::string name_of(const Field& f) {
  return *f.group == '\0' ? std::string(f.key) : fmt::format("{}.{}", f.group, f.key);
}

const Field* find(const std::string& group, const std::string& key) {
  for (const Field& f : kFields) {
    if (group == f.group && key == f.key) return &f;
  }
  return nullptr;
}

bool is_group(const std::string& name) {
  for (const Field& f : kFields) {
    if (name == f.group) return true;
  }
  return false;
}

/// Sets `f` in `c` from `v`; false when the value has the wrong type.
bool assign(const Field& f, const json& v, SimConfig& c) {
  if (const auto* d = std::get_if<double SimConfig::*>(&f.member)) {
    if (!v.is_number()) return false;
    c.** d = v.get<double>();
    return true;
  }
  if (!v.is_number_integer()) return false;
  if (v.is_number_unsigned() ? v.get<std::uint64_t>() > std::numeric_limits<int>::max()
                             : v.get<std::int64_t>() < std::numeric_limits<int>::min() ||
                                   v.get<std::int64_t>() > std::numeric_limits<int>::max()) {
    return false;  // not an int: said as a wrong type
  }
  c.*std::get<int SimConfig::*>(f.member) = static_cast<int>(v.get<std::int64_t>());
  return true;
}

nlohmann::ordered_json value_of(const Field& f, const SimConfig& c) {
  if (const auto* d = std::get_if<double SimConfig::*>(&f.member)) return c.**d;
  return c.*std::get<int SimConfig::*>(f.member);
}

/// The fields `text` gives, over `c` (a field left out keeps c's value).
SimConfig read_over(SimConfig c, const std::string& text, const std::string& where) {
  auto bad = [&where](const std::string& what) {
    return Error(ErrorKind::kInvalidData, where, "invalid world: " + what);
  };
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw bad(std::string("not JSON: ") + e.what());
  }
  if (!j.is_object()) throw bad("not a JSON object");
  auto set = [&](const std::string& group, const std::string& key, const json& v) {
    const Field* f = find(group, key);
    const std::string name = group.empty() ? key : group + "." + key;
    if (f == nullptr) throw bad(fmt::format("unknown field '{}' (docs/world.md lists them)", name));
    if (!assign(*f, v, c)) {
      throw bad(fmt::format(
          "'{}' must be {}, got {}", name,
          std::holds_alternative<int SimConfig::*>(f->member) ? "an integer" : "a number",
          v.dump()));
    }
  };
  for (const auto& [name, v] : j.items()) {
    if (is_group(name)) {
      if (!v.is_object()) throw bad(fmt::format("'{}' must be an object", name));
      for (const auto& [key, inner] : v.items()) set(name, key, inner);
    } else {
      set("", name, v);
    }
  }
  try {
    c.validate();
  } catch (const Error& e) {
    throw bad(fmt::format("{}: {}", e.subject(), e.what()));
  }
  return c;
}

}  // namespace

SimConfig world_from_json(const std::string& text, const std::string& where) {
  return read_over(SimConfig{}, text, where);
}

SimConfig recorded_world_from_json(const std::string& text, const std::string& where) {
  SimConfig before;  // what a field the record leaves out was then
  before.pallet_friction_grid = SimConfig::kFrictionGridBefore;
  return read_over(before, text, where);
}

SimConfig read_world_file(const std::string& path) {
  return world_from_json(read_file(path, std::uint64_t{1} << 20), path);
}

std::string world_json(const SimConfig& world) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();  // the table's order
  for (const Field& f : kFields) {
    if (*f.group == '\0') {
      j[f.key] = value_of(f, world);
    } else {
      j[f.group][f.key] = value_of(f, world);
    }
  }
  return j.dump();
}

std::vector<std::string> world_differences(const SimConfig& trained, const SimConfig& now) {
  std::vector<std::string> out;
  for (const Field& f : kFields) {
    const auto a = value_of(f, trained);
    const auto b = value_of(f, now);
    if (a != b) out.push_back(fmt::format("{} {} → {}", name_of(f), a.dump(), b.dump()));
  }
  return out;
}

}  // namespace tsd::sim
