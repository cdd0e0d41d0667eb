// Fuzz target: a variplan-planar-pkm document (the planar PKM, its planning settings and weights)
// as `plan` and the window read it. Accepted documents save and load again unchanged, and the
// planner's kinematic initial solution (seed 001 Fig. 7) evaluates and writes its plan CSV (up to
// 1000 intervals: the work every plan starts with).

#include "FuzzChecks.h"

#include "io/PlanarPkmScenario.h"
#include "project/Project.h"
#include "robots/PlanarPkmCase.h"

namespace variplan::fuzz {

bool fuzzPlanningScenarioJson(std::string_view input)
{
    const std::optional<PlanarPkmPlanningCase> document = acceptedDocument<PlanarPkmPlanningCase>("a planning scenario", input, planarPkmCaseToJson, [](const QJsonObject& j) { return planarPkmCaseFromJson(j); });
    if (!document) return false;
    const PlanarPkmPlanningCase& c = *document;
    const Project project = Project::of(PlanarPkmCase(c));
    if (!validateProject(project).ok()) return false;  // the CLI's and the window's next check: a clean rejection
    return checkInitialSolution(project, c.settings.intervals);
}

}  // namespace variplan::fuzz
