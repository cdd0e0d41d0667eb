#include "BenchSections.h"
#include "BenchCommon.h"

#include "dynamics/GoughStewartDynamicsT.h"
#include "io/TextFormat.h"
#include "planning/ArmPlanningCase.h"
#include "planning/FiveBarPlanningCase.h"
#include "planning/GoughStewartPlanningCase.h"
#include "planning/GoughStewartPlanningRobot.h"
#include "planning/InteriorPointSolver.h"
#include "planning/IpoptSolver.h"
#include "planning/NestedAutoDiff.h"
#include "planning/Seed001Scenarios.h"
#include "robots/RobotCase.h"
#include "robots/RobotRegistry.h"
#include "studies/Seed000Tables.h"

#include <cstdio>
#include <string>

#ifdef VARIPLAN_HAVE_NLOPT
#include "NloptPeer.h"
#endif

namespace variplan::bench {

void planning(const std::vector<int>& sizes, bool large)
{
    using Inner = AugmentedLagrangianOptions::InnerSolver;
    std::printf("4. Planning, seed001-line (and -passage): AL with the stagewise Newton (DDP) inner loop and with the\n"
                "   paper's L-BFGS vs Ipopt (exact Hessian) vs NLopt AUGLAG + LD_LBFGS (same problem, same exact\n"
                "   gradients; /ipopt = wall time over Ipopt's; gap = objective relative to Ipopt's; viol = max violation;\n"
                "   iters = outer (AL) or Ipopt iterations; ev/it = merit evaluations per inner iteration)\n");
    planningHeader();
    for (const char* scenario : {"pkm-line", "pkm-passage"}) {
        for (int n : sizes) {
            if (std::string(scenario) == "pkm-passage" && n != 30) continue;  // one passage row
            PlanarPkmPlanningCase c = seed001Case(scenario);
            c.settings.intervals = n;
            const PlanarPkmTimeEnergyProblem problem(c.pkm, c.settings);
            const PlanResult ref = solveWithIpopt(problem);
            const char* tag = std::string(scenario) == "pkm-line" ? "" : " (passage)";
            std::printf("%s", tag);
            if (*tag) std::printf("\n");
            planningRow(n, "ipopt", ref, ref);
            planningRow(n, "ipm", solveWithInteriorPoint(problem), ref);
            planningRow(n, "al-ddp", solveWithAugmentedLagrangian(problem, withInner(Inner::Stagewise)), ref);
            if (n >= 30 && n <= 100) planningRow(n, "al-ddp-c", solveContinued(problem), ref);
            if (n <= 100 || large) planningRow(n, "al-lbfgs", solveWithAugmentedLagrangian(problem, withInner(Inner::Lbfgs)), ref);
#ifdef VARIPLAN_HAVE_NLOPT
            if (n <= 100) planningRow(n, "nlopt", bench::solveWithNloptAuglag(problem, 1e-6, 200000), ref);  // N = 100: ~80 s
#endif
        }
    }
    // Large N that is not the fixed-time regime: h_min = 0.5 ms keeps N h_min below the optimal
    // T (~1.12 s) up to N = 1000, so the h_k are free again (Ipopt: ~8 s at N = 300, 77-145 s at 1000).
    bool header = false;
    for (int n : sizes) {
        if (n < 300) continue;
        if (!header) std::printf(" (seed001-line, h_min = 0.5 ms: not the fixed-time regime)\n");
        header = true;
        PlanarPkmPlanningCase c = seed001Case("pkm-line");
        c.settings.intervals = n;
        c.settings.hMin = 0.0005;
        const PlanarPkmTimeEnergyProblem problem(c.pkm, c.settings);
        const PlanResult ref = solveWithIpopt(problem);
        planningRow(n, "ipopt", ref, ref);
        planningRow(n, "ipm", solveWithInteriorPoint(problem), ref);
        planningRow(n, "al-ddp", solveWithAugmentedLagrangian(problem, withInner(Inner::Stagewise)), ref);
        planningRow(n, "al-ddp-c", solveContinued(problem), ref);
    }
    std::printf("\n");
}

/// The same problem class on the serial arm: joint space along seed000-circle's IK path.
void armPlanning(const std::vector<int>& sizes)
{
    using Inner = AugmentedLagrangianOptions::InnerSolver;
    std::printf("5. Planning, serial arm in joint space along seed000-circle's IK path (4 passage configurations):\n"
                "   AL (DDP and L-BFGS inner loops) vs Ipopt on the same TimeEnergyProblem\n");
    planningHeader();
    const ArmScenario s = loadArmScenario("arm-circle");
    const PathIkResult ik = ikAlong(s);
    for (int n : sizes) {
        ArmPlanningOptions o;
        o.intervals = n;
        const ArmPlanningCase c = armPlanningAlongIkPath(s.arm, ik, o);
        const TimeEnergyProblem problem(c.robot, c.settings);
        const PlanResult ref = solveWithIpopt(problem);
        planningRow(n, "ipopt", ref, ref);
        planningRow(n, "ipm", solveWithInteriorPoint(problem), ref);
        planningRow(n, "al-ddp", solveWithAugmentedLagrangian(problem, withInner(Inner::Stagewise)), ref);
        if (n >= 30) planningRow(n, "al-ddp-c", solveContinued(problem), ref);
        if (n <= 30) planningRow(n, "al-lbfgs", solveWithAugmentedLagrangian(problem, withInner(Inner::Lbfgs)), ref);  // N = 100: minutes
    }
    std::printf("\n");
}

/// The planar five-bar (five-bar-pick): the interior point and the AL vs Ipopt.
void fiveBarPlanning(const std::vector<int>& sizes)
{
    std::printf("6b. Planning, five-bar-pick (planar five-bar, one passage): Ipopt vs the interior point vs the AL\n"
                "    (al-ddp-c: continuation, what `plan` runs by default)\n");
    planningHeader();
    for (int n : sizes) {
        std::unique_ptr<RobotCase> c = loadRobotCase("five-bar-pick");
        c->setIntervals(n);
        const auto problem = c->planningProblem(nullptr, nullptr);
        const PlanResult ref = solveWithIpopt(*problem);
        planningRow(n, "ipopt", ref, ref);
        planningRow(n, "ipm", solveWithInteriorPoint(*problem), ref);
        planningRow(n, "al-ddp-c", solveContinued(*problem), ref);
    }
    std::printf("\n");
}

/// Seed 001's Gough-Stewart platform (seed001-hexapod): the interior point and the AL vs Ipopt, and the stage kernels' cost.
void hexapodPlanning(const std::vector<int>& sizes)
{
    using Inner = AugmentedLagrangianOptions::InnerSolver;
    std::printf("6. Planning, seed001-hexapod (6-DOF Gough-Stewart platform, one pose passage): AL (DDP inner loop) vs Ipopt\n");
    const GoughStewartPlanningCase base = goughStewartCase("hexapod-lift-and-turn");
    {
        // What one stage costs: forces, their exact Jacobian (AD) and the weighted Hessian (nested AD).
        const auto robot = base.robot();
        const Eigen::VectorXd q = base.settings.start, w = Eigen::VectorXd::Constant(6, 0.1), v = Eigen::VectorXd::Constant(6, 0.5);
        const Eigen::VectorXd c = Eigen::VectorXd::Ones(6);
        Eigen::VectorXd tau;
        Eigen::MatrixXd jac, hess;
        const double fu = microsecondsPerCall([&] { tau = robot->forces(q, w, v); });
        const double ju = microsecondsPerCall([&] { robot->forceDerivatives(q, w, v, nullptr, tau, jac, nullptr); });
        const double hu = microsecondsPerCall([&] { robot->forceDerivatives(q, w, v, &c, tau, jac, &hess); });
        const Eigen::MatrixXd closedHess = hess, closedJac = jac;
        // The nested AD these sweeps replaced (forward AD over 18 for the Jacobian, nested over
        // (q, qd) with the affine shortcut for the Hessian), in the same run: the baseline.
        const GoughStewart& h = robot->hexapod();
        using Ad18 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 18, 1>>;
        Eigen::Matrix<double, 6, 18> adJac;
        const double jAd = microsecondsPerCall([&] {
            gough_stewart_detail::Vec6<Ad18> pa, wa, va;
            for (int i = 0; i < 6; ++i) pa(i) = Ad18(q[i], 18, i), wa(i) = Ad18(w[i], 18, 6 + i), va(i) = Ad18(v[i], 18, 12 + i);
            const gough_stewart_detail::Vec6<Ad18> t = gough_stewart_detail::legForces<Ad18>(h, pa, wa, va);
            for (int i = 0; i < 6; ++i) adJac.row(i) = t(i).derivatives().transpose();
        });
        Eigen::Matrix<double, 18, 18> adHess;
        const double hAd = microsecondsPerCall([&] {
            adHess = accelerationAffineHessian<6>(Vector6d(q), Vector6d(w), Vector6d(v), [&](const auto& pose, const auto& rate, const auto& acc) {
                using S = typename std::decay_t<decltype(pose)>::Scalar;
                const gough_stewart_detail::Vec6<S> f = gough_stewart_detail::legForces<S>(h, pose, rate, acc);
                S sum(0.0);
                for (int i = 0; i < 6; ++i) sum += c[i] * f(i);
                return sum;
            });
        });
        Eigen::VectorXd m;
        Eigen::MatrixXd mj;
        const Eigen::VectorXd lambda = Eigen::VectorXd::Constant(robot->marginCount(), 0.1);
        const double mu = microsecondsPerCall([&] { robot->margins(q, m, mj); });
        const double pu = microsecondsPerCall([&] { hess = robot->positionHessian(q, 1.0, lambda); });
        std::printf("   per stage: leg forces %.2f us; + Jacobian %.2f us (nested AD %.1f us: %.1fx); + weighted Hessian %.1f us\n"
                    "   (nested AD %.0f us: %.0fx; the two agree to %.1e absolute); margins + Jacobian %.1f us, their Hessian with the singularity cost %.1f us\n",
                    fu, ju, jAd, jAd / ju, hu, hAd, hAd / hu, std::max((adHess - closedHess).cwiseAbs().maxCoeff(), (adJac - closedJac).cwiseAbs().maxCoeff()), mu, pu);
    }
    planningHeader();
    for (int n : sizes) {
        GoughStewartPlanningCase c = base;
        c.settings.intervals = n;
        const TimeEnergyProblem problem(c.robot(), c.settings);
        const PlanResult ref = solveWithIpopt(problem);
        planningRow(n, "ipopt", ref, ref);
        planningRow(n, "ipm", solveWithInteriorPoint(problem), ref);
        planningRow(n, "al-ddp", solveWithAugmentedLagrangian(problem, withInner(Inner::Stagewise)), ref);
    }
    std::printf("\n");
}

}  // namespace variplan::bench
