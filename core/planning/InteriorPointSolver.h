#pragma once
// VariPlan's primal-dual interior-point solver for an NlpProblem with exact first and second
// derivatives: the method of Wächter & Biegler (2006, "On the implementation of an interior-point
// filter line-search algorithm", Math. Programming 106) that Ipopt implements, written for the
// planning problems' stage structure instead of a general sparse indefinite solver.
//  - Inequality rows get slacks; every finite bound gets a log barrier, its multiplier a primal-dual
//    complementarity condition; start, target and the recursion are equality rows at their stages.
//  - The Newton step from the condensed KKT system, a sparse LDL^T whose pattern is analysed once
//    (InteriorPointKkt.h), with the inertia correction of Algorithm IC.
//  - Fraction to the boundary, a filter line search with second-order corrections and the watchdog,
//    the monotone (Fiacco-McCormick) barrier update, gradient-based scaling of f and of each row:
//    Ipopt's defaults, so the iteration counts compare.
//  - Where the line search finds no step, a feasibility restoration by Gauss-Newton steps on c = 0
//    in the barrier's metric (simpler than Ipopt's penalty-problem phase; it fails as Failed, saying
//    so, where it finds no point the filter accepts).

#include "common/CancelToken.h"
#include "planning/NlpProblem.h"
#include "planning/PlanProgress.h"
#include "planning/PlanResult.h"

namespace variplan {

struct InteriorPointOptions {
    double tolerance = 1e-8;            ///< on the scaled optimality error (Ipopt's "tol")
    double constraintTolerance = 1e-8;  ///< on the unscaled constraint violation ("constr_viol_tol")
    int maxIterations = 3000;
    /// A starting point (the problem's size) instead of the problem's initial point: a warm start.
    Eigen::VectorXd start;
    /// The barrier parameter to begin with (Ipopt's mu_init); below 0.1 the bound multipliers
    /// start on its central path (mu / slack) -- a warm start near the solution keeps close to it.
    double initialBarrier = 0.1;
    /// How far inside its bounds the start is moved, relative (Ipopt's bound_push = bound_frac).
    double boundPush = 1e-2;
    /// Once per iteration, in the calling thread, with the iterate.
    PlanProgressCallback progress;
    /// Checked at every iteration: the solve then returns PlanStatus::Cancelled with the last iterate.
    const CancelToken* cancel = nullptr;

    /// Throws std::invalid_argument naming the field ("interior_point.tolerance", ...).
    void validate() const;
};

/// The words a failed solve's message holds when its feasibility restoration found no better point
/// (the problem may be infeasible): the AL on the interior point tells that failure from the others.
inline constexpr const char* kRestorationFoundNoBetterPoint = "the feasibility restoration found no better point";
/// The message of a solve whose KKT matrix no shift gave the right inertia.
inline constexpr const char* kWrongInertia = "the KKT matrix could not be factorised with the right inertia";

/// Solves the problem; deterministic (no threads, a fixed elimination order): the same inputs give
/// bit-identical results.
PlanResult solveWithInteriorPoint(const NlpProblem& problem, const InteriorPointOptions& options = {});

}  // namespace variplan
