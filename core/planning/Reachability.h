#pragma once
// The time-optimal timing of a fixed path by reachability analysis (TOPP-RA: Pham and Pham,
// "A New Approach to Time-Optimal Path Parameterization Based on Reachability Analysis",
// IEEE T-RO 2018): a backward pass computes at every knot the interval of b = s-dot^2 from which the
// end can still be reached at rest within every limit (the controllable set), a forward pass then
// takes at every knot the largest a that stays inside the next knot's set. Each step is a
// two-variable linear program, solved exactly here by eliminating a (Fourier-Motzkin: every pair of
// rows bounding a from either side gives one bound on b). O(K rows^2) in all; no iteration.

#include "planning/PathTimingGrid.h"

#include <Eigen/Core>
#include <string>

namespace variplan {

struct ReachabilityResult {
    bool feasible = false;
    /// When not feasible: the knot where the controllable set became empty and why.
    int failedKnot = -1;
    std::string message;
    Eigen::VectorXd b;            ///< s-dot^2 at each knot, (m/s)^2: the time-optimal profile
    Eigen::VectorXd controllableLower, controllableUpper;  ///< the backward pass's sets
    /// The largest b each knot's own limits allow with some a (the maximum velocity curve, squared);
    /// +inf where nothing bounds it.
    Eigen::VectorXd maximumVelocity;
};

/// Rows at a knot whose b exceeds this are taken as unbounded (no limit on the speed there): the
/// profile is then capped, and reported, rather than infinite.
inline constexpr double kUnboundedPathSpeed = 1e6;  // (m/s)^2

ReachabilityResult timeOptimalByReachability(const PathTimingGrid& grid);

/// T = sum 2 ds_i / (sqrt b_i + sqrt b_i+1), exact for a constant a on each interval.
double pathTravelTime(const PathTimingGrid& grid, const Eigen::VectorXd& b);

}  // namespace variplan
