#pragma once
// The planar five-bar as a ready-made planning set-up (robot + settings). "five-bar-pick" is ours
// (no seed plans a five-bar): a pick-and-place from rest to rest, 0.24 m across the box over a
// passage point 0.1 m higher (2 mm), both elbows out, clear of the singularities by sine margins of
// 0.1. Weights U = I (1/(N^2 m^2 s)), Q = 0.1 I, iota = 1, delta = 0.

#include "model/FiveBar.h"
#include "planning/FiveBarPlanningRobot.h"
#include "planning/TimeEnergyProblem.h"

#include <memory>
#include <string>
#include <vector>

namespace variplan {

class ValidationReport;

struct FiveBarPlanningCase {
    std::string name;
    FiveBar bar;
    TimeEnergySettings settings;  ///< type1_margin and type2_margin: the sines above

    std::shared_ptr<const FiveBarPlanningRobot> robot() const
    {
        return std::make_shared<FiveBarPlanningRobot>(bar, settings.type1Margin, settings.type2Margin);
    }
    /// Every problem at once: the mechanism's ("robot.distal_length"), the settings' ("planning.h_min"),
    /// and start, target and passages out of reach, in another assembly mode or past a margin.
    void collectIssues(ValidationReport& report) const;
};

/// "five-bar-pick". Throws std::invalid_argument for another name.
FiveBarPlanningCase fiveBarCase(const std::string& name);
std::vector<std::string> fiveBarCaseNames();

}  // namespace variplan
