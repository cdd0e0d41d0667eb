#include "planning/FiveBarPlanningCase.h"

#include "common/ValidationReport.h"

#include <cmath>
#include <stdexcept>

namespace variplan {

std::vector<std::string> fiveBarCaseNames() { return {"five-bar-pick"}; }

FiveBarPlanningCase fiveBarCase(const std::string& name)
{
    if (name != "five-bar-pick") throw std::invalid_argument("unknown five-bar scenario '" + name + "' (built-ins: five-bar-pick)");
    FiveBarPlanningCase c;
    c.name = name;
    TimeEnergySettings& s = c.settings;
    s.intervals = 30;
    s.start = Eigen::Vector2d(-0.12, 0.18);
    s.target = Eigen::Vector2d(0.12, 0.18);
    s.passages = {PassagePoint(Eigen::Vector2d(0.0, 0.28), 2e-3, -1)};
    s.hMin = 0.001;
    s.hMax = 0.2;
    s.maxTime = 5.0;
    s.type1Margin = 0.1;
    s.type2Margin = 0.1;
    s.weights = TimeEnergyWeights::scaledIdentity(2, 1.0, 0.1);
    s.weights.iota = 1.0;
    s.initialSpeed = 0.2;
    s.initialAcceleration = 2.0;
    return c;
}

void FiveBarPlanningCase::collectIssues(ValidationReport& report) const
{
    ValidationReport robotIssues;
    bar.collectIssues(robotIssues);
    report.merge(robotIssues, "robot.");
    if (!robotIssues.ok()) {
        // The settings' own problems beside the robot's (the points' checks need a sound robot).
        ValidationReport settingsIssues;
        settings.collectRobotFreeIssues(2, settingsIssues);
        report.merge(settingsIssues, "planning.");
        return;
    }
    ValidationReport settingsIssues;
    settings.collectIssues(*robot(), settingsIssues);
    report.merge(settingsIssues, "planning.");
    if (!settingsIssues.ok()) return;
    // Each point reachable in the working mode, in the assembly mode, and clear of the margins.
    auto reachable = [&](const Eigen::VectorXd& q, const std::string& key) {
        const FiveBarMargins m = fiveBarMargins(bar, Point2(q[0], q[1]));
        if (!std::isfinite(m.type1[0]) || !std::isfinite(m.type1[1])) {
            // The numbers, so a user who typed a length sees which one: |P - A_i| against the ring
            // the leg's two links reach.
            const int leg = std::isfinite(m.type1[0]) ? 1 : 0;
            const Point2 a = bar.base(leg);
            const double distance = std::hypot(q[0] - a.x(), q[1] - a.y());
            const double l1 = bar.proximalLength, l2 = bar.distalLength;
            report.add(key, key + " is out of leg " + std::to_string(leg + 1) + "'s reach: |P - A" + std::to_string(leg + 1) +
                                "| = " + issueNumber(distance) + " m must lie within |l1 - l2| = " + issueNumber(std::abs(l1 - l2)) +
                                " .. l1 + l2 = " + issueNumber(l1 + l2) + " m (l1, l2: the proximal and distal lengths)");
        }
        else if (!(m.type2 > 0.0))
            report.add(key, key + " lies in the other assembly mode (or on the type-2 singularity): the motion cannot pass it");
        else if (m.type1[0] < settings.type1Margin || m.type1[1] < settings.type1Margin)
            report.add(key, key + " is closer to a type-1 singularity than planning.type1_margin allows");
        else if (m.type2 < settings.type2Margin)
            report.add(key, key + " is closer to the type-2 singularity than planning.type2_margin allows");
    };
    reachable(settings.start, "planning.start");
    reachable(settings.target, "planning.target");
    for (std::size_t j = 0; j < settings.passages.size(); ++j)
        reachable(settings.passages[j].position, "planning.passages[" + std::to_string(j) + "].position");
}

}  // namespace variplan
