// Solves the arm's IK along seed 000's circle and plans seed 001's line case with both planners,
// through the same core API as variplan-cli. Prints one status line per run; exits 1 if one failed.
#include "project/Project.h"
#include "run/ProjectRuns.h"

#include <QCoreApplication>
#include <iostream>

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);  // the IK's thread pool and the built-in scenarios are Qt's
    using namespace variplan;
    const Project arm = loadProject("arm-circle");
    const IkRun ik = runIk(arm);
    std::cout << ikStatusLine(ik) << "\n";

    Project pkm = loadProject("pkm-line");
    pkm.active().setIntervals(10);
    bool ok = ik.result.solvedCount() == ik.result.size();
    for (PlannerKind solver : {PlannerKind::AugmentedLagrangian, PlannerKind::Ipopt}) {
        const PlanRun plan = runPlan(pkm, solver);
        std::cout << planStatusLine(plan) << "\n";
        ok = ok && plan.succeeded();
    }
    return ok ? 0 : 1;
}
