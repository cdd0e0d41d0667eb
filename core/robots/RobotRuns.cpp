#include "robots/RobotRuns.h"

#include <QJsonDocument>

namespace variplan {

void solveIkPath(const ArmScenario& scenario, IkRun& run, PathIkSolver& trajectory, const ProgressCallback& progress,
                 const CancelToken* cancel)
{
    run.path = scenario.buildPath();
    const auto solver = scenario.makeSolver();
    run.solverName = solver->name();
    run.options = scenario.resolvedTrajectory();
    run.inputs = ikInputsFingerprint(scenario);
    trajectory.solveInto(scenario.arm, run.path, *solver, run.options, run.result, progress, cancel);
}

std::string ikInputsFingerprint(const ArmScenario& scenario)
{
    ArmScenario s = scenario;
    s.name.clear();
    s.description.clear();
    s.arm.name.clear();
    for (ArmLink& l : s.arm.links) l.mass = l.comDistance = l.inertia = 0.0;
    s.arm.payloadMass = s.arm.gravity = 0.0;
    s.trajectory.threads = 0;
    return QJsonDocument(armScenarioToJson(s)).toJson(QJsonDocument::Compact).toStdString();
}

std::string solverLabel(const PlanRun& run)
{
    // Along the arm's path: what timed it (the barrier method in the AL's place, Ipopt, or TOPP-RA alone).
    return run.alongPath() ? toString(run.pathTiming->solver) : toString(run.solver);
}

std::string solverDisplayName(const PlanRun& run)
{
    if (!run.alongPath()) return displayName(run.solver);
    switch (run.pathTiming->solver) {
    case PathSolver::Ipopt: return "Ipopt";
    case PathSolver::Reachability: return "TOPP-RA";
    case PathSolver::Barrier: break;
    }
    return "barrier";
}

}  // namespace variplan
