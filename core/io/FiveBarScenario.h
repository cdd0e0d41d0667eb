#pragma once
// The planar five-bar's scenarios as versioned JSON, SI units:
// {
//   "format": "variplan-five-bar", "version": 1, "name": "...",
//   "robot": { "type": "five-bar", "name": "...", "base_half_width": m, "proximal_length": m, "distal_length": m,
//              "proximal_mass": kg, "distal_mass": kg, "rotor_inertia": kg m^2, "end_effector_mass": kg,
//              "gravity": m/s^2 (along -y; 0: a horizontal mechanism),
//              "working_mode": "+-" (each leg's elbow: + counter-clockwise of A_i -> P; "+-": both out),
//              "assembly_mode": "+" | "-" (the sign of e_1 x e_2 kept),
//              "torque_min": [N m, N m], "torque_max": [N m, N m],
//              "workspace": { "x_min", "x_max", "y_min", "y_max" } },
//   "planning": { "intervals", "start": [x, y], "target": [x, y], "h_min": s, "h_max": s, "max_time": s (0: none),
//                 "max_speed", "max_acceleration" (0: unbounded), "type1_margin", "type2_margin" (sines; 0: row off),
//                 "initial_speed", "initial_acceleration",
//                 "weights": { "U": [[..], [..]], "Q": [[..], [..]], "iota", "delta", "delta_form" },
//                 "passages": [ { "position": [x, y], "tolerance": m, "sample": stage or -1 } ] }
// }
// Every field is optional except format and version; errors name the field.

#include "planning/FiveBarPlanningCase.h"

#include <QJsonObject>
#include <string>

namespace variplan {

/// validateValues = false: range checks left to the caller (the project's validation).
FiveBarPlanningCase fiveBarCaseFromJson(const QJsonObject& json, bool validateValues = true);
QJsonObject fiveBarCaseToJson(const FiveBarPlanningCase& c);
/// A built-in name (five-bar-pick) or a file. Throws ScenarioError (io/ArmScenario.h).
FiveBarPlanningCase loadFiveBarCase(const std::string& nameOrFile);
/// Atomic save (QSaveFile). Throws ScenarioError.
void saveFiveBarCaseFile(const FiveBarPlanningCase& c, const std::string& fileName);

}  // namespace variplan
