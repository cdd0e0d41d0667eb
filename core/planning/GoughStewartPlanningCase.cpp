#include "planning/GoughStewartPlanningCase.h"

#include "common/ValidationReport.h"

#include <stdexcept>

namespace variplan {

std::vector<std::string> goughStewartCaseNames() { return {"hexapod-lift-and-turn"}; }

const std::vector<std::pair<std::string, std::string>>& goughStewartCaseAliases()
{
    static const std::vector<std::pair<std::string, std::string>> aliases{{"seed001-hexapod", "hexapod-lift-and-turn"}};
    return aliases;
}

GoughStewartPlanningCase goughStewartCase(const std::string& nameOrAlias)
{
    std::string name = nameOrAlias;
    for (const auto& [alias, canonical] : goughStewartCaseAliases())
        if (name == alias) name = canonical;
    if (name != "hexapod-lift-and-turn")
        throw std::invalid_argument("unknown hexapod planning scenario '" + nameOrAlias + "' (built-ins: hexapod-lift-and-turn)");
    GoughStewartPlanningCase c;
    c.name = name;
    c.hexapod = GoughStewart::seed001();
    TimeEnergySettings& s = c.settings;
    s.intervals = 30;
    s.start = (Vector6d() << -0.15, -0.10, 0.95, 0.0, 0.0, -0.20).finished();
    s.target = (Vector6d() << 0.15, 0.12, 1.15, 0.10, -0.10, 0.25).finished();
    PassagePoint via;
    via.position = (Vector6d() << 0.05, 0.0, 1.10, 0.05, 0.05, 0.0).finished();
    via.tolerance = 1e-3;
    via.tolerances = (Vector6d() << 1e-3, 1e-3, 1e-3, 2e-3, 2e-3, 2e-3).finished();
    s.passages = {via};
    s.weights = TimeEnergyWeights::scaledIdentity(6, 1e-6, 1.0);
    s.type1Margin = s.type2Margin = 0.0;  // the planar PKM's rows; the hexapod has its own
    s.initialSpeed = 0.2;
    s.initialAcceleration = 2.0;
    return c;
}

void GoughStewartPlanningCase::collectIssues(ValidationReport& report) const
{
    ValidationReport robotIssues;
    hexapod.collectIssues(robotIssues);
    report.merge(robotIssues, "robot.");
    if (!(singularityMargin >= 0.0 && singularityMargin < 1.0))
        report.add("planning.singularity_margin", "planning.singularity_margin must be in [0, 1) (0: the row is off)");
    if (!robotIssues.ok()) {
        // The settings' own problems beside the robot's (the poses' checks need a sound platform).
        ValidationReport settingsIssues;
        settings.collectRobotFreeIssues(6, settingsIssues);
        report.merge(settingsIssues, "planning.");
        return;
    }
    const GoughStewartPlanningRobot r(hexapod, 0.0);
    ValidationReport settingsIssues;
    settings.collectIssues(r, settingsIssues);
    report.merge(settingsIssues, "planning.");
    auto reachable = [&](const Eigen::VectorXd& q, const std::string& key) {
        if (q.size() != 6 || !settingsIssues.ok()) return;
        if (const auto why = workspaceViolation(hexapod, Vector6d(q))) report.add(key, key + ": " + *why);
        else if (singularityMargin > 0 && singularityMeasures(hexapod, Vector6d(q)).relativeDeterminant < singularityMargin)
            report.add(key, key + " is closer to a singularity than planning.singularity_margin allows");
    };
    reachable(settings.start, "planning.start");
    reachable(settings.target, "planning.target");
    for (std::size_t j = 0; j < settings.passages.size(); ++j)
        reachable(settings.passages[j].position, "planning.passages[" + std::to_string(j) + "].position");
}

}  // namespace variplan
