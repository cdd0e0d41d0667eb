// Fuzz target: a variplan-project document (any robot, its settings, the planner and its options)
// as the window's File > Open, `solve` and `plan` read it. Accepted documents save and load again
// unchanged; a valid PKM or hexapod project's initial solution evaluates.

#include "FuzzChecks.h"

#include "io/Project.h"

namespace variplan::fuzz {

bool fuzzProjectJson(std::string_view input)
{
    const std::optional<QJsonObject> json = jsonObjectOf(input);
    if (!json) return false;
    Project project;
    if (!accepts([&] { project = projectFromJson(*json); })) return false;
    checkSavesAndLoadsAgain("a project", project, projectToJson, [](const QJsonObject& j) { return projectFromJson(j); });
    if (!validateProject(project).ok()) return false;
    if (project.robot == ProjectRobot::Pkm) return checkInitialSolution(project, project.pkm.settings.intervals);
    if (project.robot == ProjectRobot::Hexapod) return checkInitialSolution(project, project.hexapod.settings.intervals);
    return true;
}

}  // namespace variplan::fuzz
