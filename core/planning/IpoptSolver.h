#pragma once
// Ipopt (interior point, MUMPS) on an NlpProblem, with exact sparse first derivatives and, where the
// problem has one, its exact Hessian (otherwise a limited-memory approximation): the reference solution the augmented Lagrangian is checked against.

#include "planning/NlpProblem.h"
#include "planning/PlanResult.h"

namespace variplan {

struct IpoptOptions {
    double tolerance = 1e-8;           ///< Ipopt "tol"
    double constraintTolerance = 1e-8; ///< Ipopt "constr_viol_tol"
    int maxIterations = 3000;
    int printLevel = 0;
    bool limitedMemoryHessian = false;  ///< ignore the problem's exact Hessian (quasi-Newton instead)
};

/// Thread-safe, but solves run one at a time (MUMPS keeps global state).
PlanResult solveWithIpopt(const NlpProblem& problem, const IpoptOptions& options = {});

}  // namespace variplan
