#pragma once
// Planning scenarios (Khoukhi et al. 2005): the PKM and the planning settings as versioned JSON, SI units.
// {
//   "format": "variplan-planar-pkm" ("variplan-planning" before 2026-12-23, still read), "version": 1, "name": "...",
//   "robot": { "type": "planar-pkm", "R": m, "r": m, "L": m, "end_effector_mass": kg, "leg_mass": kg,
//              "slider_mass": kg, "gravity": m/s^2,
//              "actuator": { "enabled", "pitch": m, "gear_ratio", "screw_inertia": kg m^2, "motor_inertia",
//                            "screw_damping": N m s, "motor_damping" },
//              "friction": { "enabled", "viscous": N s/m, "coulomb": N, "smoothing": m/s },
//              "workspace": { "x_min", "x_max", "y_min", "y_max" }, "force_min": [N, N], "force_max": [N, N] },
//   "planning": { "intervals", "start": [x, y], "target": [x, y], "h_min": s, "h_max": s, "max_time": s (0: no bound),
//                 "max_speed": m/s (0: unbounded), "max_acceleration": m/s^2 (0: unbounded),
//                 "type1_margin" (0: row off), "type2_margin" (0: row off),
//                 "type2_condition": "legs-parallel" (default) | "leg-vertical" (the paper's eq. 112),
//                 "initial_speed", "initial_acceleration",
//                 "weights": { "U": [[..], [..]], "Q": [[..], [..]], "iota", "delta" (0: no singularity cost), "delta_form": "integrated" (default, eq. 83-84) | "per-sample" },
//                 "passages": [ { "position": [x, y], "tolerance": m, "sample": stage or -1 (nearest on the initial path) } ] }
// }
// Every field is optional except format/version; errors name the field. Where 0 means "off" a
// negative value is an error, and a switched-off option's fields are checked all the same.

#include "planning/Seed001Scenarios.h"

#include <QJsonObject>
#include <string>

namespace variplan {

/// validateValues = false: range checks left to the caller (see armScenarioFromJson).
PlanarPkmPlanningCase planarPkmCaseFromJson(const QJsonObject& json, bool validateValues = true);
QJsonObject planarPkmCaseToJson(const PlanarPkmPlanningCase& c);
/// A built-in name (seed001-line, seed001-passage) or a file. Throws ScenarioError (from ArmScenario.h).
PlanarPkmPlanningCase loadPlanarPkmCase(const std::string& nameOrFile);
void savePlanarPkmCaseFile(const PlanarPkmPlanningCase& c, const std::string& fileName);

}  // namespace variplan
