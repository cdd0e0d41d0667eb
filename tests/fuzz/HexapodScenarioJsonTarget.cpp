// Fuzz target: a variplan-hexapod document (the Gough-Stewart platform, its poses and planning
// settings) as `plan` and `kinematics --scenario` read it. Accepted documents save and load again
// unchanged; the home pose's kinematics and the initial solution evaluate.

#include "FuzzChecks.h"

#include "io/HexapodScenario.h"
#include "project/Project.h"
#include "robots/GoughStewartCase.h"

namespace variplan::fuzz {

bool fuzzHexapodScenarioJson(std::string_view input)
{
    const std::optional<HexapodPlanningCase> document = acceptedDocument<HexapodPlanningCase>("a hexapod scenario", input, hexapodCaseToJson, [](const QJsonObject& j) { return hexapodCaseFromJson(j); });
    if (!document) return false;
    const HexapodPlanningCase& c = *document;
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
