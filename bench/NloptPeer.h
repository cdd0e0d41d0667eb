#pragma once
// NLopt's AUGLAG with LD_LBFGS as inner solver, on the same decoupled planning problem with the
// same exact gradients (constraint Jacobians wrt the controls by forward sensitivities): the
// benchmark peer of our augmented Lagrangian. Bench-only code.

#include "planning/PlanResult.h"
#include "planning/TimeEnergyProblem.h"

namespace variplan::bench {

PlanResult solveWithNloptAuglag(const PlanarPkmTimeEnergyProblem& problem, double tolerance, int maxEvaluations);

}  // namespace variplan::bench
