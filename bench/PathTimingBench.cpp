#include "BenchSections.h"
#include "BenchCommon.h"

#include "planning/ArmPathTiming.h"
#include "planning/ArmPlanningCase.h"
#include "planning/IpoptSolver.h"
#include "studies/Seed000Tables.h"

#include <cstdio>

namespace variplan::bench {

/// The arm timed along seed000-circle's whole IK path (1000 points): TOPP-RA, the barrier method and
/// Ipopt on the same convex problem, time-optimal and time-energy; and the time-optimal T against the
/// joint-space plan through 4 passages (N = 30, AL) on the same circle.
void pathTiming()
{
    std::printf("9. Timing the arm along seed000-circle's IK path (1000 points), |tau| <= 100 N m:\n"
                "   best of 5 wall times (the grid and TOPP-RA included in every solver's); ratio = Ipopt / this\n");
    const ArmScenario s = loadArmScenario("arm-circle");
    const Path path = s.buildPath();
    const PathIkResult ik = ikAlong(s);
    std::printf("   %-13s %-13s %10s %8s %12s %10s %8s\n", "objective", "solver", "ms", "ratio", "T [s]", "objective", "iter.");
    for (const PathObjective objective : {PathObjective::TimeOptimal, PathObjective::TimeEnergy}) {
        PathTimingSettings settings;
        settings.objective = objective;
        settings.limits.torqueLower = Eigen::VectorXd::Constant(s.arm.dof(), -100.0);
        settings.limits.torqueUpper = Eigen::VectorXd::Constant(s.arm.dof(), 100.0);
        settings.U = 1e-4 * Eigen::MatrixXd::Identity(s.arm.dof(), s.arm.dof());
        double ipoptSeconds = 0.0;
        for (const PathSolver solver : {PathSolver::Ipopt, PathSolver::Barrier, PathSolver::Reachability}) {
            if (solver == PathSolver::Reachability && objective != PathObjective::TimeOptimal) continue;
            settings.solver = solver;
            PathTiming t;
            const double seconds = bestSeconds(5, [&] { t = timeArmAlongPath(s.arm, path, ik, settings); });
            if (solver == PathSolver::Ipopt) ipoptSeconds = seconds;
            const char* name = solver == PathSolver::Ipopt ? "ipopt" : solver == PathSolver::Barrier ? "barrier" : "topp-ra";
            // (The status as a %s of its own: " " + toString(...) inlined here set off GCC 12's -Wrestrict.)
            std::printf("   %-13s %-13s %10.2f %7.1fx %12.6f %10.7f %8d%s%s\n", toString(objective).c_str(), name, seconds * 1e3,
                        ipoptSeconds / seconds, t.travelTime, t.result.objective, t.result.iterations, t.result.usable() ? "" : " ",
                        t.result.usable() ? "" : toString(t.result.status).c_str());
        }
    }
    ArmPlanningOptions o;
    o.intervals = 30;
    const ArmPlanningCase c = armPlanningAlongIkPath(s.arm, ik, o);
    const TimeEnergyProblem problem(c.robot, c.settings);
    const PlanResult joint = solveContinued(problem);
    std::printf("   joint-space plan through 4 passages (N = 30, AL): T = %.6f s, %s; its end effector leaves the path\n\n",
                problem.travelTime(joint.z), toString(joint.status).c_str());
}

}  // namespace variplan::bench
