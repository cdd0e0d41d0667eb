#include "BenchCommon.h"

#include "io/TextFormat.h"
#include "parallel/PathIkSolver.h"
#include "planning/Continuation.h"

#include <cmath>
#include <cstdio>
#include <string>

namespace variplan::bench {

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

void planningRow(int n, const char* name, const PlanResult& r, const PlanResult& ref)
{
    int evaluations = 0;
    for (const OuterIterationRecord& h : r.history) evaluations += h.evaluations;
    const bool al = r.innerIterations > 0;
    std::printf("%6d  %-9s %-14s %9.3f %7.2fx %+9.3f %9.1e %6d %7s %6s %9s\n", n, name, toString(r.status).c_str(), r.seconds,
                r.seconds / std::max(1e-12, ref.seconds), 100.0 * (r.objective - ref.objective) / std::abs(ref.objective),
                std::max(r.equalityViolation, r.inequalityViolation), r.iterations,
                al ? std::to_string(r.innerIterations).c_str() : "",
                al ? format("%.2f", static_cast<double>(evaluations) / r.innerIterations).c_str() : "",
                al ? format("%.1f", r.seconds * 1e6 / r.innerIterations / n).c_str() : "");
}

void planningHeader()
{
    std::printf("%6s  %-9s %-14s %9s %8s %9s %9s %6s %7s %6s %9s\n", "N", "solver", "status", "seconds", "/ipopt", "gap %",
                "viol", "iters", "inner", "ev/it", "us/it/N");
}

AugmentedLagrangianOptions withInner(AugmentedLagrangianOptions::InnerSolver inner)
{
    AugmentedLagrangianOptions o;
    o.innerSolver = inner;
    return o;
}

PlanResult solveContinued(const TimeEnergyProblem& problem)
{
    AugmentedLagrangianOptions o = withInner(AugmentedLagrangianOptions::InnerSolver::Stagewise);  // the continuation is the DDP's
    o.continuationIntervals = 10;
    return solveTimeEnergy(problem, o);
}

PathIkResult ikAlong(const ArmScenario& s)
{
    PathIkSolver trajectory;
    return trajectory.solve(s.arm, s.buildPath(), *s.makeSolver(), s.resolvedTrajectory());
}

}  // namespace variplan::bench
