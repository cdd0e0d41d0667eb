#pragma once
// What an arm scenario is called once its path has changed. A user who drew a path over the built-in
// arm-circle and saved saw "scenario arm-circle" over a polyline in the CLI (and in the project file):
// the name said what the path no longer was.

#include "io/ArmScenario.h"

namespace variplan {

/// After the scenario's path has changed (drawn, chosen or imported): a scenario named by VariPlan (a
/// built-in's name, or one this gave) takes the name and description of what it follows now: a
/// built-in's when its path is that built-in's again, else the path's ("drawn path", "circle path",
/// "CSV path (points.csv)"). A name of the user's own is kept, its description too.
/// projectName: the project's name, which follows where it was the scenario's (a project opened from a
/// built-in or a scenario file is named after it, and would otherwise seem to name itself).
void nameAfterItsPath(ArmScenario& scenario, std::string* projectName = nullptr);

/// "drawn path", "square path", "CSV path (points.csv)": the name nameAfterItsPath gives a path that
/// is no built-in's.
std::string pathScenarioName(const PathSpec& path);

}  // namespace variplan
