#pragma once
// The serial arm's fields as the window edits them (ProjectFields.h): one table per form.

#include "ProjectFields.h"
#include "robots/SerialArmCase.h"

namespace variplan::gui {

/// The project's serial arm's case (the window's robot files read and write it through this).
inline SerialArmCase& armCase(Project& p) { return p.robotCase<SerialArmCase>(); }
inline const SerialArmCase& armCase(const Project& p) { return p.robotCase<SerialArmCase>(); }

/// The arm's payload and gravity (the links are edited in the link table).
const std::vector<ProjectField>& armRobotFields();
/// The IK solvers' and the path trajectory's settings.
const std::vector<ProjectField>& ikFields();
/// The arm's planning: limits, weights, the joint-space plan's grid.
const std::vector<ProjectField>& armPlanningFields();

}  // namespace variplan::gui
