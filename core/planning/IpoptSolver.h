#pragma once
// Ipopt (interior point, MUMPS) on an NlpProblem, with exact sparse first derivatives and, where the
// problem has one, its exact Hessian (otherwise a limited-memory approximation): the reference solution the augmented Lagrangian is checked against.

#include "common/CancelToken.h"
#include "planning/NlpProblem.h"
#include "planning/PlanProgress.h"
#include "planning/PlanResult.h"

namespace variplan {

struct IpoptOptions {
    double tolerance = 1e-8;           ///< Ipopt "tol"
    double constraintTolerance = 1e-8; ///< Ipopt "constr_viol_tol"
    int maxIterations = 3000;
    int printLevel = 0;
    bool limitedMemoryHessian = false;  ///< ignore the problem's exact Hessian (quasi-Newton instead)
    /// Once per Ipopt iteration (intermediate_callback), in the calling thread: scalars only
    /// (objective, primal infeasibility, barrier parameter; Ipopt 3.11 exposes no iterate there).
    PlanProgressCallback progress;
    /// Checked at every Ipopt iteration and while waiting for another solve to finish: the solve
    /// then returns PlanStatus::Cancelled (with the last iterate when Ipopt had one).
    const CancelToken* cancel = nullptr;

    /// Throws std::invalid_argument naming the field (tolerances > 0, iterations >= 1).
    void validate() const;
};

/// Thread-safe, but solves run one at a time (MUMPS keeps global state).
PlanResult solveWithIpopt(const NlpProblem& problem, const IpoptOptions& options = {});

}  // namespace variplan
