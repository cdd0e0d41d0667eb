#include "BenchSections.h"
#include "BenchCommon.h"

#include "planning/ArmPlanningCase.h"
#include "planning/FiveBarPlanningCase.h"
#include "planning/GoughStewartPlanningCase.h"
#include "planning/LagrangianModel.h"
#include "planning/Seed001Scenarios.h"
#include "studies/Seed000Tables.h"

#include <cstdio>

namespace variplan::bench {

namespace {

/// What one interval of a problem costs in the kernels every solver shares (issue 8's target: a full
/// stage expansion <= 3 us per interval), at the problem's initial point and a mid-solve multiplier.
void kernelRow(const char* name, const TimeEnergyProblem& problem)
{
    const int n = problem.stageCount(), d = problem.stageDof();
    const Eigen::VectorXd z = problem.initialPoint();
    double f = 0.0;
    Eigen::VectorXd grad, rows, jac, hess;
    const Eigen::VectorXd lambda = Eigen::VectorXd::Constant(problem.constraintCount(), 0.1);
    const double evalUs = microsecondsPerCall([&] { problem.evaluateWithDerivatives(z, f, grad, rows, jac); }) / n;
    const double hessUs = microsecondsPerCall([&] { problem.hessianValues(z, 1.0, lambda, hess); }) / n;
    LagrangianModel model(problem, &problem);
    const Eigen::VectorXd u = model.initialPoint();
    const double meritUs = microsecondsPerCall([&] { f += model.meritOnly(u, 10.0); }) / n;
    StageExpansion e;
    const double expandUs = microsecondsPerCall([&] {
        model.invalidate();  // a new point each time: the merit evaluation is part of the expansion
        model.stageExpansion(u, 10.0, e);
    }) / n;
    const PlanningRobot& robot = problem.robot();
    const Eigen::VectorXd q = z.segment(problem.stageOffset(n / 2), d), w = z.segment(problem.stageOffset(n / 2) + d, d);
    const Eigen::VectorXd v = z.segment(problem.stageOffset(n / 2) + 2 * d, d), c = Eigen::VectorXd::Constant(d, 0.1);
    Eigen::VectorXd tau;
    Eigen::MatrixXd fj, fh;
    const double jacUs = microsecondsPerCall([&] { robot.forceDerivatives(q, w, v, nullptr, tau, fj, nullptr); });
    const double forceHessUs = microsecondsPerCall([&] { robot.forceDerivatives(q, w, v, &c, tau, fj, &fh); });
    std::printf("%-34s %5d %9.2f %9.2f %9.2f %11.2f %12.2f %13.2f\n", name, n, meritUs, evalUs, hessUs, expandUs, jacUs, forceHessUs);
}

}  // namespace

void kernels()
{
    std::printf("9. Stage kernels, us per interval: the AL merit alone (a DDP line-search trial), one evaluation with\n"
                "   derivatives (f, gradient, rows, Jacobian), the Lagrangian Hessian callback (what Ipopt calls), the\n"
                "   DDP's full stage expansion (merit, gradient and dense stage blocks); and per stage: the robot's\n"
                "   forces + Jacobian, + weighted Hessian (closed forms)\n");
    std::printf("%-34s %5s %9s %9s %9s %11s %12s %13s\n", "problem", "N", "merit", "eval", "hessian", "expansion", "tau+jac", "tau+jac+hess");
    for (int n : {30, 100}) {
        PlanarPkmPlanningCase c = seed001Case("pkm-line");
        c.settings.intervals = n;
        kernelRow("seed001-line (PKM, 2 dof)", PlanarPkmTimeEnergyProblem(c.pkm, c.settings));
    }
    const ArmScenario s = loadArmScenario("arm-circle");
    const PathIkResult ik = ikAlong(s);
    ArmPlanningOptions o;
    o.intervals = 100;
    const ArmPlanningCase arm = armPlanningAlongIkPath(s.arm, ik, o);
    kernelRow("seed000-circle arm (joint space)", TimeEnergyProblem(arm.robot, arm.settings));
    GoughStewartPlanningCase hexapod = goughStewartCase("hexapod-lift-and-turn");
    hexapod.settings.intervals = 30;
    kernelRow("seed001-hexapod (6 dof)", TimeEnergyProblem(hexapod.robot(), hexapod.settings));
    FiveBarPlanningCase fiveBar = fiveBarCase("five-bar-pick");
    fiveBar.settings.intervals = 30;
    kernelRow("five-bar-pick (2 dof)", TimeEnergyProblem(fiveBar.robot(), fiveBar.settings));
    std::printf("\n");
}

}  // namespace variplan::bench
