// Fuzz target: a variplan-serial-arm document (serial arm, path, IK settings) as `solve` and the
// window read it. Accepted documents save and load again unchanged; their path builds (shapes and
// polylines up to 20000 points; CSV paths name a file and are left to the path CSV target).

#include "FuzzChecks.h"

#include "io/ArmScenario.h"

namespace variplan::fuzz {

bool fuzzScenarioJson(std::string_view input)
{
    const std::optional<ArmScenario> document = acceptedDocument<ArmScenario>("a scenario", input, armScenarioToJson, [](const QJsonObject& j) { return armScenarioFromJson(j); });
    if (!document) return false;
    const ArmScenario& scenario = *document;
    if (scenario.pathSpec.type == "csv" || scenario.pathSpec.count > 20000 || scenario.pathSpec.vertices.size() > 20000) return true;
    Path path;
    if (!accepts([&] { path = scenario.buildPath(); })) return false;  // the solve would say why
    if (path.size() == 0) throw PropertyViolation("an accepted scenario built an empty path");
    for (const Point2& p : path.points)
        if (!std::isfinite(p.x()) || !std::isfinite(p.y())) throw PropertyViolation("an accepted scenario built a non-finite path point");
    (void)scenario.makeSolver();
    (void)scenario.resolvedTrajectory();
    return true;
}

}  // namespace variplan::fuzz
