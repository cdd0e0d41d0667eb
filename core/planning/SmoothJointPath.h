#pragma once
// The IK's joint path made smooth enough to differentiate twice, still exactly on the path.
// An IK solution is accurate in task space (1e-6 m) but its self-motion (the redundant arm's
// null-space coordinate) carries noise of ~1e-5 rad from point to point, which q'' = O(noise / ds^2)
// turns into torque jitter along a timed path (docs/notebook/2026-12-18-path-timing.md). So the
// joints are smoothed by the Whittaker smoother (Eilers, "A perfect smoother", Anal. Chem. 2003:
// min |z - q|^2 + lambda |D3 z|^2 over the point index, one banded solve), then each point is put
// back on its path point by minimum-norm Gauss-Newton steps (q += J^+ (p - FK(q))): the task-space
// error returns to round-off, the smoothed self-motion stays.

#include "model/SerialArm.h"
#include "path/Path.h"

#include <Eigen/Core>

namespace variplan {

struct SmoothedJointPath {
    Eigen::MatrixXd joints;         ///< dof x points
    double largestChange = 0.0;     ///< rad, largest |result - given| over joints and points
    double largestError = 0.0;      ///< m, largest |FK(q_i) - p_i| after the projection
};

/// lambda: the smoother's weight (0: the joints as given, only projected). 1e3 removes wavelengths
/// below ~20 points and keeps those above ~60 (third differences). Throws std::invalid_argument
/// when sizes differ or lambda < 0.
SmoothedJointPath smoothJointPathOnPath(const SerialArm& arm, const Path& path, const Eigen::MatrixXd& joints, double lambda);

}  // namespace variplan
