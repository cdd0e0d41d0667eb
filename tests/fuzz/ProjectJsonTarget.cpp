// Fuzz target: a variplan-project document (any robot, its settings, the planner and its options)
// as the window's File > Open, `solve` and `plan` read it. Accepted documents save and load again
// unchanged; a valid PKM or hexapod project's initial solution evaluates.

#include "FuzzChecks.h"

#include "project/Project.h"
#include "robots/GoughStewartCase.h"
#include "robots/PlanarPkmCase.h"

namespace variplan::fuzz {

bool fuzzProjectJson(std::string_view input)
{
    const std::optional<Project> document = acceptedDocument<Project>("a project", input, projectToJson, [](const QJsonObject& j) { return projectFromJson(j); });
    if (!document) return false;
    const Project& project = *document;
    if (!validateProject(project).ok()) return false;
    if (project.isActive<PlanarPkmCase>()) return checkInitialSolution(project, project.robotCase<PlanarPkmCase>().settings.intervals);
    if (project.isActive<GoughStewartCase>()) return checkInitialSolution(project, project.robotCase<GoughStewartCase>().settings.intervals);
    return true;
}

}  // namespace variplan::fuzz
