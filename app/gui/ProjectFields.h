#pragma once
// Every scalar field the window edits, described once: its key in the project document (the JSON
// path the core's validation uses), label, shown unit and scale, help, and how to read and write
// it on a Project. The editors are built from these tables, so a field's name, unit and checks are
// the same in the file, the CLI's messages and the window.

#include "FieldForm.h"
#include "project/Project.h"

#include <functional>
#include <vector>

namespace variplan::gui {

struct ProjectField {
    widgets::FieldSpec spec;
    std::function<double(const Project&)> get;
    std::function<void(Project&, double)> set;
};

/// Arm payload (the links are edited in the link table).
const std::vector<ProjectField>& armRobotFields();
const std::vector<ProjectField>& pkmRobotFields();
/// The PKM's ballscrew actuator model and slider friction (used when switched on).
const std::vector<ProjectField>& pkmActuatorFields();
const std::vector<ProjectField>& pkmFrictionFields();
/// IK solver and trajectory settings of the arm.
const std::vector<ProjectField>& ikFields();
const std::vector<ProjectField>& armPlanningFields();
const std::vector<ProjectField>& pkmPlanningFields();
/// The Gough-Stewart platform's masses, strokes and limits (the points and poses are edited in tables).
const std::vector<ProjectField>& hexapodRobotFields();
const std::vector<ProjectField>& hexapodPlanningFields();
/// AL and Ipopt options.
const std::vector<ProjectField>& solverFields();

}  // namespace variplan::gui
