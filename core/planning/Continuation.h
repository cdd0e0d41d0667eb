#pragma once
// Continuation in N for Khoukhi et al.'s (2005) time-energy problem: the problem is solved first on about
// N/3^j intervals (down to AugmentedLagrangianOptions::continuationIntervals), and each solution
// is prolonged to the next level by cutting intervals into pieces of equal duration under the
// same acceleration, which keeps the trajectory, its states and so its feasibility exactly.
// The finer level then starts next to its optimum (measured: seed001-line N = 90, 487 inner DDP
// iterations cold, 109 + 124 warm after N = 10 and 30). A level whose pieces would fall below
// h_min (the fixed-time regime N h_min > T, where every h sits at h_min) starts cold.
// The multipliers are prolonged too (prolongMultipliers), so each level's outer loop starts next
// to the coarse level's multipliers, not from zero.

#include "planning/AugmentedLagrangian.h"
#include "planning/TimeEnergyProblem.h"

#include <vector>

namespace variplan {

/// A coarse sample that must become a given fine sample (a passage point's stage).
struct SamplePin {
    int coarse = 0, fine = 0;
};

/// Controls of `coarse` intervals cut into `fineIntervals` pieces of equal duration under the same
/// acceleration, the longest intervals cut the most and none into pieces below hMin (an interval at
/// h_min stays whole). Each pin's coarse sample becomes its fine sample (pins in increasing order;
/// the same pin twice counts once). Empty when no such cut exists (or a piece would exceed hMax).
Eigen::VectorXd prolongControls(const Eigen::VectorXd& coarse, int dof, int fineIntervals, double hMin, double hMax,
                                const std::vector<SamplePin>& pins = {});
/// How many pieces each coarse interval becomes in prolongControls (empty: no such cut).
std::vector<int> prolongationPieces(const Eigen::VectorXd& coarse, int dof, int fineIntervals, double hMin, double hMax,
                                    const std::vector<SamplePin>& pins = {});
/// The controls of `coarse` cut into `pieces` (from prolongationPieces).
Eigen::VectorXd cutIntervals(const Eigen::VectorXd& coarse, int dof, const std::vector<int>& pieces);

/// Multipliers of `fine` from a solve of `coarse` whose interval K became pieces[K] intervals of
/// `fine`: a pointwise row (an interval's forces, a sample's margins) inside a cut interval takes
/// the coarse row's multiplier over its pieces (the cost weighs each piece by its share of h, so
/// the forces' multipliers scale with it), one-off rows (start, target, passages, T_max, rest)
/// keep theirs, and a whole interval keeps its bound multipliers (an interval at h_min stays
/// whole). Unscaled, as PlanResult reports them.
void prolongMultipliers(const TimeEnergyProblem& coarse, const TimeEnergyProblem& fine, const std::vector<int>& pieces,
                        const PlanResult& coarseResult, Eigen::VectorXd& rows, Eigen::VectorXd& bounds);

/// The levels from the finest (N) down: N, ceil(N/3), ... while >= coarsest (coarsest 0: N only).
std::vector<int> continuationLevels(int intervals, int coarsest);

/// The AL on `problem` with continuation in N (o.continuationIntervals); the result is the finest
/// level's, with the coarse levels' inner iterations and wall time added and the levels named in
/// PlanResult::method. Progress, cancel and describe reach the finest level; cancel every level.
PlanResult solveTimeEnergy(const TimeEnergyProblem& problem, const AugmentedLagrangianOptions& o = {});

}  // namespace variplan
