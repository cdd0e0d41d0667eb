#pragma once
// Continuation in N for seed 001's time-energy problem: the problem is solved first on about
// N/3^j intervals (down to AugmentedLagrangianOptions::continuationIntervals), and each solution
// is prolonged to the next level by cutting intervals into pieces of equal duration under the
// same acceleration, which keeps the trajectory, its states and so its feasibility exactly.
// The finer level then starts next to its optimum (measured: seed001-line N = 90, 487 inner DDP
// iterations cold, 109 + 124 warm after N = 10 and 30). A level whose pieces would fall below
// h_min (the fixed-time regime N h_min > T, where every h sits at h_min) starts cold.
// Multipliers are not carried over: each level's outer loop starts from zero.

#include "planning/AugmentedLagrangian.h"
#include "planning/TimeEnergyProblem.h"

#include <vector>

namespace variplan {

/// Controls of `coarse` intervals cut into `fineIntervals` pieces of equal duration under the same
/// acceleration, the longest intervals cut the most and none into pieces below hMin (an interval at
/// h_min stays whole). Empty when no such cut exists (or a piece would exceed hMax).
Eigen::VectorXd prolongControls(const Eigen::VectorXd& coarse, int dof, int fineIntervals, double hMin, double hMax);

/// The levels from the finest (N) down: N, ceil(N/3), ... while >= coarsest (coarsest 0: N only).
std::vector<int> continuationLevels(int intervals, int coarsest);

/// The AL on `problem` with continuation in N (o.continuationIntervals); the result is the finest
/// level's, with the coarse levels' inner iterations and wall time added and the levels named in
/// PlanResult::method. Progress, cancel and describe reach the finest level; cancel every level.
PlanResult solveTimeEnergy(const TimeEnergyProblem& problem, const AugmentedLagrangianOptions& o = {});

}  // namespace variplan
