#pragma once
// Joint trajectory for a whole path: one column of joint angles and one record per path point.
// Stored flat (a dof x N matrix) so 10^6 points cost tens of bytes each (docs/benchmarks.md, scaling).

#include "ik/IkResult.h"
#include "model/Kinematics.h"

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace variplan {

struct PointRecord {
    Point2 reached{0.0, 0.0};  ///< m, x(q) actually reached
    double error = 0.0;        ///< m, distance to the reference point
    std::int32_t iterations = 0;
    std::int16_t worker = -1;  ///< index of the worker that solved the point, -1 if none
    IkStatus status = IkStatus::NotSolved;
};

struct PathIkResult {
    Eigen::MatrixXd joints;           ///< dof x N, rad; NaN columns where not solved
    std::vector<PointRecord> points;  ///< N records
    int threads = 1;                  ///< workers used
    bool cancelled = false;
    /// Stopped because the points used up the solve's iteration budget (PathIkOptions::
    /// iterationBudgetPerPoint x points): the points not reached are not solved.
    bool budgetExhausted = false;
    long long iterationBudget = 0;  ///< the budget the solve ran under
    /// m, the positional error the solver iterated to (IkSolver::tolerance()): a point within it
    /// converged. 0 when not known.
    double tolerance = 0.0;
    double wallSeconds = 0.0;         ///< wall time of the solve (not part of any output file)

    std::size_t size() const { return points.size(); }
    std::size_t count(IkStatus status) const;
    std::size_t solvedCount() const { return size() - count(IkStatus::NotSolved); }
    long long totalIterations() const;
    /// Points solved (converged or at the iteration cap) whose error is over 100 x the tolerance: they
    /// stopped far from their path point (a gain too small for the budget), though "solved".
    std::size_t countOffThePath() const;
    /// A point farther from its path point than the off-the-path margin, 100 x the tolerance (every
    /// point without a tolerance): the one criterion of countOffThePath and whyNotOnThePath.
    bool beyondTheMargin(const PointRecord& point) const { return tolerance <= 0.0 || point.error > 100.0 * tolerance; }
    /// Solved (converged or at the iteration cap) and beyond the margin, with a tolerance set.
    bool isOffThePath(const PointRecord& point) const
    {
        return tolerance > 0.0 && (point.status == IkStatus::Converged || point.status == IkStatus::MaxIterations) &&
               beyondTheMargin(point);
    }
    /// Why the joint path does not follow the path, with `consequence` and what to do ("29 of the IK
    /// path's 1000 points are out of the arm's reach (the first: point 971, 6.2e-02 m off):
    /// CONSEQUENCE; bring the path within reach first"): points not solved, out of reach or off the path
    /// by over 100 x the tolerance; "" when every point is on the path.
    std::string whyNotOnThePath(const std::string& consequence) const;
    /// Largest error over solved points (m), 0 for none.
    double worstError() const;
    /// Largest |q_i - q_{i-1}| over any joint and any consecutive pair of solved points (rad),
    /// and the index i where it happens (-1 when fewer than two consecutive points are solved).
    double largestJointStep(std::ptrdiff_t* atIndex = nullptr) const;
};

}  // namespace variplan
