#pragma once
// Khoukhi et al.'s (2005) Gough-Stewart platform as a ready-made planning set-up (robot + settings), the 6-DOF
// counterpart of Seed001Scenarios.h. The paper plans no hexapod motion; "hexapod-lift-and-turn" is ours: a
// point-to-point motion from rest to rest that translates 0.32 m, rises 0.2 m and turns the platform
// by 0.1 rad roll, -0.1 rad pitch and 0.45 rad yaw, through one passage pose (1 mm / 2 mrad).
// Weights U = 1e-6 I (1/(N^2 s): leg forces are ~10x the planar PKM's), Q = I, iota = 1, delta = 0.

#include "model/GoughStewart.h"
#include "planning/GoughStewartPlanningRobot.h"
#include "planning/TimeEnergyProblem.h"

#include <memory>
#include <string>
#include <vector>

namespace variplan {

struct GoughStewartPlanningCase {
    std::string name;
    GoughStewart hexapod;
    /// det J^-1 / det J^-1(home) >= this along the motion (0 = the row is off).
    double singularityMargin = 0.2;
    TimeEnergySettings settings;

    std::shared_ptr<const GoughStewartPlanningRobot> robot() const
    {
        return std::make_shared<GoughStewartPlanningRobot>(hexapod, singularityMargin);
    }
    /// Every problem at once: the geometry's ("robot.leg_min"), the settings' ("planning.h_min"),
    /// start, target and passages outside the strokes or past a singularity.
    void collectIssues(ValidationReport& report) const;
};

/// "hexapod-lift-and-turn" (alias "seed001-hexapod", its former name). Throws std::invalid_argument for another name.
GoughStewartPlanningCase goughStewartCase(const std::string& nameOrAlias);
std::vector<std::string> goughStewartCaseNames();
/// (alias, name) pairs.
const std::vector<std::pair<std::string, std::string>>& goughStewartCaseAliases();

}  // namespace variplan
