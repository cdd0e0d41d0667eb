#pragma once
// The planar five-bar's fields as the window edits them (ProjectFields.h): one table per form.

#include "ProjectFields.h"
#include "robots/FiveBarCase.h"

namespace variplan::gui {

/// The project's planar five-bar case (the window's robot files read and write it through this).
inline FiveBarCase& fiveBarOf(Project& p) { return p.robotCase<FiveBarCase>(); }
inline const FiveBarCase& fiveBarOf(const Project& p) { return p.robotCase<FiveBarCase>(); }

/// Its geometry, masses, torque limits and box.
const std::vector<ProjectField>& fiveBarRobotFields();
/// Its task, limits, singularity margins and weights.
const std::vector<ProjectField>& fiveBarPlanningFields();

}  // namespace variplan::gui
