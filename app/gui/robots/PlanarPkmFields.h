#pragma once
// The planar PKM's fields as the window edits them (ProjectFields.h): one table per form.

#include "ProjectFields.h"
#include "robots/PlanarPkmCase.h"

namespace variplan::gui {

/// The project's planar PKM's case (the window's robot files read and write it through this).
inline PlanarPkmCase& pkmCase(Project& p) { return p.robotCase<PlanarPkmCase>(); }
inline const PlanarPkmCase& pkmCase(const Project& p) { return p.robotCase<PlanarPkmCase>(); }

/// The planar PKM's geometry, masses, force limits and workspace.
const std::vector<ProjectField>& pkmRobotFields();
/// Its ballscrew actuator model (used when switched on).
const std::vector<ProjectField>& pkmActuatorFields();
/// Its slider friction (used when switched on).
const std::vector<ProjectField>& pkmFrictionFields();
/// Its task, limits and weights.
const std::vector<ProjectField>& pkmPlanningFields();

}  // namespace variplan::gui
