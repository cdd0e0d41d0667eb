#pragma once
// What the bench's sections share: timing loops, the planning rows' format, and the solver set-ups
// the rows compare. Every figure is a ratio against a baseline or peer measured in the same run.

#include "io/ArmScenario.h"
#include "parallel/PathIkResult.h"
#include "planning/AugmentedLagrangian.h"
#include "planning/PlanResult.h"
#include "planning/TimeEnergyProblem.h"

#include <algorithm>
#include <chrono>
#include <limits>
#include <vector>

namespace variplan::bench {

using Clock = std::chrono::steady_clock;

template <class F>
double bestSeconds(int repeats, F&& f)
{
    double best = std::numeric_limits<double>::infinity();
    for (int r = 0; r < repeats; ++r) {
        const auto t0 = Clock::now();
        f();
        best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
    }
    return best;
}

/// Microseconds per call of f, each call timed over enough repeats to last ~0.2 s, best of three.
template <class F>
double microsecondsPerCall(F&& f)
{
    int calls = 1;
    for (;;) {
        const auto t0 = Clock::now();
        for (int i = 0; i < calls; ++i) f();
        if (std::chrono::duration<double>(Clock::now() - t0).count() > 0.05) break;
        calls *= 2;
    }
    calls *= 4;
    return bestSeconds(3, [&] { for (int i = 0; i < calls; ++i) f(); }) * 1e6 / calls;
}

/// The median of v (0 when empty).
double median(std::vector<double> v);
/// One planning row: wall time, ratio to the reference (Ipopt), gap, violation, iterations and,
/// for the AL, inner iterations, merit evaluations per inner iteration and us per inner iteration
/// per interval.
void planningRow(int n, const char* name, const PlanResult& r, const PlanResult& ref);
void planningHeader();
AugmentedLagrangianOptions withInner(AugmentedLagrangianOptions::InnerSolver inner);
/// The DDP AL with continuation in N down to ~10 intervals (`plan --continuation 10`).
PlanResult solveContinued(const TimeEnergyProblem& problem);
/// The IK solution along a seed 000 scenario's path: the joint path the arm's planning rows follow.
PathIkResult ikAlong(const ArmScenario& s);

}  // namespace variplan::bench
