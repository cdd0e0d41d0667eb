// Fuzz target: a variplan-gough-stewart document (the Gough-Stewart platform, its poses and planning
// settings) as `plan` and `kinematics --scenario` read it. Accepted documents save and load again
// unchanged; the home pose's kinematics and the initial solution evaluate.

#include "FuzzChecks.h"

#include "io/GoughStewartScenario.h"
#include "project/Project.h"
#include "robots/GoughStewartCase.h"

namespace variplan::fuzz {

bool fuzzHexapodScenarioJson(std::string_view input)
{
    const std::optional<GoughStewartPlanningCase> document = acceptedDocument<GoughStewartPlanningCase>("a hexapod scenario", input, goughStewartCaseToJson, [](const QJsonObject& j) { return goughStewartCaseFromJson(j); });
    if (!document) return false;
    const GoughStewartPlanningCase& c = *document;
    const GoughStewart& h = c.hexapod;
    (void)legLengths(h, h.homePose);
    (void)singularityMeasures(h, h.homePose);
    (void)workspaceViolation(h, h.homePose);
    (void)forwardKinematics(h, legLengths(h, h.homePose), std::nullopt);
    const Project project = Project::of(GoughStewartCase(c));
    if (!validateProject(project).ok()) return false;
    return checkInitialSolution(project, c.settings.intervals);
}

}  // namespace variplan::fuzz
