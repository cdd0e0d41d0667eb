#pragma once
// The Gough-Stewart platform's fields as the window edits them (ProjectFields.h): one table per form.

#include "ProjectFields.h"
#include "robots/GoughStewartCase.h"

namespace variplan::gui {

/// The project's Gough-Stewart platform's case (the window's robot files read and write it through this).
inline GoughStewartCase& goughStewartOf(Project& p) { return p.robotCase<GoughStewartCase>(); }
inline const GoughStewartCase& goughStewartOf(const Project& p) { return p.robotCase<GoughStewartCase>(); }

/// The Gough-Stewart platform's masses, strokes and limits (its joint points and poses: the file and the pose table).
const std::vector<ProjectField>& hexapodRobotFields();
/// Its limits, margin and weights.
const std::vector<ProjectField>& hexapodPlanningFields();

}  // namespace variplan::gui
