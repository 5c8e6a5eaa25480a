#pragma once
// World files: the robot and the object a user pushes with, as JSON (`--world FILE` of tsdsim,
// tsdtrain and tsdtransport; recorded in model.json). Every field is optional and defaults to
// SimConfig's (the TurtleBot3 waffle and the 1.2 × 0.8 m pallet); docs/world.md lists them.
//
//   {"robot":    {"length_m": 0.281, "width_m": 0.306, "mass_kg": 1.8, "drive_force_n": 120, ...},
//    "object":   {"length_m": 1.2, "width_m": 0.8, "mass_kg": 15, "ground_friction": 0.3},
//    "contacts": {"robot_object_friction": 0.5, "wall_friction": 0.3, "restitution": 0},
//    "time":     {"control_period_s": 0.2, "substeps": 10, ...},
//    "gravity_mps2": 9.81}

#include <string>
#include <vector>

#include "tsd/sim/sim_config.hpp"

namespace tsd::sim {

/// Reads a world file. Error(kNoInput) when it cannot be read; Error(kInvalidData), naming the
/// file and the field, when it is not JSON, has a key it does not know (a typo must not pass
/// silently), a value of the wrong type, or a value SimConfig::validate() refuses.
SimConfig read_world_file(const std::string& path);

/// The same from JSON text; `where` names its source in errors.
SimConfig world_from_json(const std::string& text, const std::string& where);

/// A world tsdtrain recorded (model.json's "world", a checkpoint's; "{}" for a record made
/// before world files): as world_from_json, except that a field the record leaves out takes the
/// value of then — for `object.friction_grid` (added 2026-12-25) the friction joint,
/// SimConfig::kFrictionGridBefore, not today's default.
SimConfig recorded_world_from_json(const std::string& text, const std::string& where);

/// Every field of `world`, as the JSON object a world file holds (model.json's "world").
std::string world_json(const SimConfig& world);

/// The fields in which `now` differs from `trained`, each as "object.mass_kg 15 → 30", in the
/// file's order; empty when they agree.
std::vector<std::string> world_differences(const SimConfig& trained, const SimConfig& now);

}  // namespace tsd::sim
