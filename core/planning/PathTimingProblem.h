#pragma once
// The time-energy optimal timing of a fixed path as a convex NLP (Verscheure, Demeulenaere,
// Swevers, De Schutter and Diehl, ICAR 2008 / IEEE TAC 2009), on the grid of PathTimingGrid.h:
// the variables are b_i = s-dot^2 at the inner knots (b_0 = b_K = 0: rest at both ends), a_i follows
// as (b_i+1 - b_i) / (2 ds_i), and
//   min  sum_i dt_i (iota + tau_i^T U tau_i),   dt_i = 2 ds_i / (sqrt b_i + sqrt b_i+1)
//   s.t. every row of every interval (torque, joint speed and acceleration limits where the
//        discretisation puts them; PathTimingGrid.h), b >= 0.
// dt_i is exact for the constant a of the interval. Each term is a convex quadratic over a concave
// positive function of (b_i, b_i+1), so the objective is convex; the rows are linear: any local
// optimum is the global one. Hessian tridiagonal, Jacobian two entries per row.
// The planner's Q term (joint rates) is left out on purpose: along a fixed path it is
// sum q'^T Q q' sqrt(b) ds, concave in b, and would make the problem non-convex.

#include "planning/NlpProblem.h"
#include "planning/PathTimingGrid.h"
#include "planning/TimeEnergyProblem.h"

#include <memory>
#include <vector>

namespace variplan {

class PathTimingProblem final : public NlpProblem {
public:
    /// U: dof x dof, symmetric positive semi-definite (N^-2 m^-2 s^-1); iota >= 0 (per second).
    /// start: b at every knot (size K + 1), strictly inside the limits, e.g. a fraction of the
    /// time-optimal profile (the static load strictly inside the limits makes any fraction < 1 so).
    PathTimingProblem(std::shared_ptr<const PathTimingGrid> grid, Eigen::MatrixXd U, double iota, Eigen::VectorXd start);

    int variableCount() const override { return grid_->knots() - 2; }
    int constraintCount() const override { return static_cast<int>(rowInterval_.size()); }
    void variableBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
    void constraintBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
    Eigen::VectorXd initialPoint() const override { return start_.segment(1, grid_->knots() - 2); }
    double objective(const Eigen::VectorXd& x) const override;
    void objectiveGradient(const Eigen::VectorXd& x, Eigen::VectorXd& gradient) const override;
    void constraints(const Eigen::VectorXd& x, Eigen::VectorXd& values) const override;
    const std::vector<JacobianEntry>& jacobianStructure() const override { return jacobianStructure_; }
    void jacobianValues(const Eigen::VectorXd& x, Eigen::VectorXd& values) const override;
    bool hasHessian() const override { return true; }
    const std::vector<JacobianEntry>& hessianStructure() const override { return hessianStructure_; }
    void hessianValues(const Eigen::VectorXd& x, double sigma, const Eigen::VectorXd& lambda, Eigen::VectorXd& values) const override;

    const PathTimingGrid& grid() const { return *grid_; }
    /// b at every knot from the variables (zeros at both ends).
    Eigen::VectorXd profile(const Eigen::VectorXd& x) const;
    /// The torques at knot i for the profile b (every knot).
    Eigen::VectorXd torques(const Eigen::VectorXd& b, int i) const;

private:
    /// Term i of the objective at (b_i, b_i+1) with its gradient and Hessian (d00, d01, d11) when asked.
    double term(int i, double b0, double b1, double* gradient, double* hessian) const;

    std::shared_ptr<const PathTimingGrid> grid_;
    Eigen::MatrixXd U_;
    double iota_;
    Eigen::VectorXd start_;
    const PathRow& rowAt(int r) const
    {
        return grid_->intervalRows[static_cast<std::size_t>(rowInterval_[static_cast<std::size_t>(r)])][static_cast<std::size_t>(rowIndex_[static_cast<std::size_t>(r)])];
    }
    /// tau^T U tau = b0^2 pp + 2 b0 b1 pr + b1^2 rr + 2 b0 pg + 2 b1 rg + gg on an interval (tau = P b0 + R b1 + g).
    struct TermCoefficients {
        double pp, pr, rr, pg, rg, gg;
    };
    std::vector<TermCoefficients> terms_;
    std::vector<int> rowInterval_, rowIndex_;  ///< per constraint row: its interval and its row there
    std::vector<JacobianEntry> jacobianStructure_, hessianStructure_;
};

/// The plan of a timing b along the grid: one sample per knot (t, q, q-dot, q-ddot, tau, the
/// weighted cost sum dt tau^T U tau so far, power tau . q-dot, and work so far, trapezoidal in |power|).
std::vector<PlannedSample> pathTimingSamples(const PathTimingGrid& grid, const Eigen::VectorXd& b, const Eigen::MatrixXd& U);

}  // namespace variplan
