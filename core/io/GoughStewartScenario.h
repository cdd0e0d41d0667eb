#pragma once
// Hexapod planning scenarios (Khoukhi et al. 2005, section 3): the Gough-Stewart platform and its planning
// settings as versioned JSON, SI units, angles in rad.
// {
//   "format": "variplan-gough-stewart" ("variplan-hexapod" before 2026-12-23, still read), "version": 1, "name": "...",
//   "robot": { "type": "gough-stewart", "name", "base_points": [[x, y, z] x 6], "platform_points": [[x, y, z] x 6],
//              "platform_mass": kg, "platform_centre_of_mass": [x, y, z], "platform_inertia": [[3] x 3] kg m^2,
//              "cylinder_mass": kg, "cylinder_offset": m, "piston_mass": kg, "piston_offset": m, "gravity": m/s^2,
//              "leg_min": m, "leg_max": m, "actuator": { as variplan-planar-pkm }, "friction": { as variplan-planar-pkm },
//              "force_min": [N x 6], "force_max": [N x 6], "pose_min": [6], "pose_max": [6], "home_pose": POSE },
//   "planning": { "intervals", "start": POSE, "target": POSE, "h_min": s, "h_max": s, "max_time": s (0: no bound),
//                 "max_speed" (0: unbounded), "max_acceleration" (0: unbounded), "singularity_margin" (0: row off),
//                 "initial_speed", "initial_acceleration",
//                 "weights": { "U": number (times I) or [[6] x 6], "Q": the same, "iota", "delta" (0: no singularity cost), "delta_form": "integrated" (default, eq. 83-84) | "per-sample" },
//                 "passages": [ { "position": POSE, "tolerance": m, "tolerances": [6], "sample": stage or -1 (nearest) } ] }
// }
// POSE: [x, y, z, roll, pitch, yaw] (the planner's coordinates, R = Rz(yaw) Ry(pitch) Rx(roll)) or
// { "position": [x, y, z], "zyz": [phi, theta, psi] } in the paper's ZYZ Euler angles (eq. 1),
// converted on reading. Every field is optional except format/version; errors name the field; where
// 0 means "off" a negative value is an error (as in variplan-planar-pkm).

#include "planning/GoughStewartPlanningCase.h"

#include <QJsonObject>
#include <string>

namespace variplan {

GoughStewartPlanningCase goughStewartCaseFromJson(const QJsonObject& json, bool validateValues = true);
QJsonObject goughStewartCaseToJson(const GoughStewartPlanningCase& c);
/// True when the object is a variplan-gough-stewart document.
bool isGoughStewartJson(const QJsonObject& json);
/// The built-in seed001-hexapod or a file. Throws ScenarioError (ArmScenario.h) naming the field.
GoughStewartPlanningCase loadGoughStewartCase(const std::string& nameOrFile);
void saveGoughStewartCaseFile(const GoughStewartPlanningCase& c, const std::string& fileName);

}  // namespace variplan
