#pragma once
// A log-barrier interior-point method (Boyd and Vandenberghe, Convex Optimization, 2004, 11.3) for
// a convex NLP with linear constraints and a sparse, banded Hessian: the path-timing problem
// (PathTimingProblem.h), whose Newton systems are tridiagonal. From a strictly feasible start it
// minimises t f(x) - sum log(slacks) by Newton's method for t = t0, mu t0, mu^2 t0, ..., each step
// one sparse LDL^T (Eigen's SimplicialLDLT, no fill on a band); at the end f is within
// m / t of the optimum (m: the number of barrier terms), a certificate reported as the gap.
// Requires what it says: a convex f with an exact Hessian, linear rows (their Hessian is not
// asked for), and a start strictly inside every bound. Ipopt is the reference for the same problem.

#include "common/CancelToken.h"
#include "planning/NlpProblem.h"
#include "planning/PlanResult.h"

namespace variplan {

struct BarrierOptions {
    double relativeGap = 1e-9;  ///< stop when m / t <= relativeGap max(1, |f|)
    double barrierIncrease = 50.0;  ///< mu
    /// A centring step ends when the Newton decrement lambda^2 is below this: lambda^2 / 2 bounds
    /// the distance to the central point in barrier units, so the gap stays m / t + O(lambda^2) / t.
    double centring = 1e-3;
    int maxNewtonIterations = 500;
    const CancelToken* cancel = nullptr;
};

/// Status Optimal with the gap reached; Failed when the start is not strictly feasible or a
/// Newton step cannot be taken (the message says which); MaxIterations; Cancelled.
/// PlanResult::iterations counts Newton steps; `objective` is f at the result.
PlanResult solveByBarrier(const NlpProblem& problem, const BarrierOptions& options = {});

}  // namespace variplan
