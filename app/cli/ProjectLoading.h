#pragma once
// A project as a command runs it: read and checked (the active robot's sections and the planner's,
// ScenarioError naming the file and field), the other robots' problems said on stderr as warnings.
// Only the active robot is run, so a broken arm beside a hexapod stops nothing; it was not said at
// all (the window opened the file without a word, and `plan` planned the hexapod unwarned).

#include "project/Project.h"

#include <string>

namespace variplan::cli {

/// loadProject(nameOrFile), then "variplan-cli: warning: FILE: not run here, so not checked: the
/// serial arm: serial-arm.robot.links[1].length must be > 0 m" on stderr when another robot's
/// section has a problem.
Project loadProjectToRun(const std::string& nameOrFile);
/// The warning above for the robots but `run`'s (a command that runs another than the active one).
void warnOfOtherRobots(const Project& project, const std::string& nameOrFile, const std::string& run = {});

}  // namespace variplan::cli
