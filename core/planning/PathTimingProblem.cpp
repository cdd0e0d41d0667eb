#include "planning/PathTimingProblem.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace variplan {

PathTimingProblem::PathTimingProblem(std::shared_ptr<const PathTimingGrid> grid, Eigen::MatrixXd U, double iota, Eigen::VectorXd start)
    : grid_(std::move(grid)), U_(std::move(U)), iota_(iota), start_(std::move(start))
{
    const int n = grid_->knots();
    if (n < 3) throw std::invalid_argument("timing along the path needs at least three path points");
    if (U_.rows() != grid_->dof() || U_.cols() != grid_->dof()) throw std::invalid_argument("u: the weight U must be dof x dof");
    if (start_.size() != n) throw std::invalid_argument("the starting profile needs one value per path point");
    // Variable k - 1 is b_k (1 <= k <= n - 2); a row of knot i touches b_j and b_j+1 of its interval j.
    auto variable = [n](int k) { return k >= 1 && k <= n - 2 ? k - 1 : -1; };
    // Interval j's rows act on (a_j, b_j) (PathTimingGrid.h).
    for (int j = 0; j + 1 < n; ++j)
        for (std::size_t r = 0; r < grid_->intervalRows[static_cast<std::size_t>(j)].size(); ++r) {
            const int row = static_cast<int>(rowInterval_.size());
            rowInterval_.push_back(j);
            rowIndex_.push_back(static_cast<int>(r));
            for (int k : {j, j + 1})
                if (variable(k) >= 0) jacobianStructure_.push_back({row, variable(k)});
        }
    for (int i = 0; i + 1 < n; ++i) {
        const double twoDs = 2.0 * grid_->ds(i);
        const Eigen::VectorXd R = grid_->m.col(i) / twoDs, P = grid_->c.col(i) - R, g = grid_->g.col(i);
        const Eigen::VectorXd UP = U_ * P, UR = U_ * R, Ug = U_ * g;
        terms_.push_back({P.dot(UP), P.dot(UR), R.dot(UR), P.dot(Ug), R.dot(Ug), g.dot(Ug)});
    }
    for (int k = 0; k < n - 2; ++k) {
        hessianStructure_.push_back({k, k});
        if (k + 1 < n - 2) hessianStructure_.push_back({k + 1, k});
    }
}

void PathTimingProblem::variableBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const
{
    lower = Eigen::VectorXd::Zero(variableCount());
    upper = Eigen::VectorXd::Constant(variableCount(), std::numeric_limits<double>::infinity());
}

void PathTimingProblem::constraintBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const
{
    lower.resize(constraintCount());
    upper.resize(constraintCount());
    for (int r = 0; r < constraintCount(); ++r) {
        const PathRow& row = rowAt(r);
        lower[r] = row.lower;
        upper[r] = row.upper;
    }
}

Eigen::VectorXd PathTimingProblem::profile(const Eigen::VectorXd& x) const
{
    Eigen::VectorXd b = Eigen::VectorXd::Zero(grid_->knots());
    b.segment(1, grid_->knots() - 2) = x;
    return b;
}

Eigen::VectorXd PathTimingProblem::torques(const Eigen::VectorXd& b, int i) const
{
    const int j = grid_->sampleInterval(i);
    const double a = (b[j + 1] - b[j]) / (2.0 * grid_->ds(j));
    return grid_->m.col(i) * a + grid_->c.col(i) * b[i] + grid_->g.col(i);
}

double PathTimingProblem::term(int i, double b0, double b1, double* gradient, double* hessian) const
{
    const double twoDs = 2.0 * grid_->ds(i);
    // tau = P b0 + R b1 + g on this interval, so tau^T U tau is a quadratic in (b0, b1) whose
    // coefficients (TermCoefficients) are fixed by the grid: computed once, in the constructor.
    const TermCoefficients& k = terms_[static_cast<std::size_t>(i)];
    const double E = iota_ + b0 * b0 * k.pp + 2.0 * b0 * b1 * k.pr + b1 * b1 * k.rr + 2.0 * b0 * k.pg + 2.0 * b1 * k.rg + k.gg;
    const double r0 = std::sqrt(b0), r1 = std::sqrt(b1), D = r0 + r1;
    const double f = twoDs * E / D;
    if (!gradient) return f;
    // An end at rest (b = 0) is no variable: its derivatives are never asked for, and 1/sqrt(0) is not taken.
    const double D0 = b0 > 0 ? 0.5 / r0 : 0.0, D1 = b1 > 0 ? 0.5 / r1 : 0.0;
    const double E0 = 2.0 * (b0 * k.pp + b1 * k.pr + k.pg), E1 = 2.0 * (b0 * k.pr + b1 * k.rr + k.rg);
    gradient[0] = twoDs * (E0 / D - E * D0 / (D * D));
    gradient[1] = twoDs * (E1 / D - E * D1 / (D * D));
    if (hessian) {
        const double E00 = 2.0 * k.pp, E01 = 2.0 * k.pr, E11 = 2.0 * k.rr;
        const double D00 = b0 > 0 ? -0.25 / (b0 * r0) : 0.0, D11 = b1 > 0 ? -0.25 / (b1 * r1) : 0.0;
        const double D2 = D * D, D3 = D2 * D;
        hessian[0] = twoDs * (E00 / D - 2.0 * E0 * D0 / D2 - E * D00 / D2 + 2.0 * E * D0 * D0 / D3);
        hessian[1] = twoDs * (E01 / D - (E0 * D1 + E1 * D0) / D2 + 2.0 * E * D0 * D1 / D3);
        hessian[2] = twoDs * (E11 / D - 2.0 * E1 * D1 / D2 - E * D11 / D2 + 2.0 * E * D1 * D1 / D3);
    }
    return f;
}

double PathTimingProblem::objective(const Eigen::VectorXd& x) const
{
    if (!(x.minCoeff() > 0.0)) return std::numeric_limits<double>::infinity();  // no motion there: no finite time
    const Eigen::VectorXd b = profile(x);
    double f = 0.0;
    for (int i = 0; i + 1 < grid_->knots(); ++i) f += term(i, b[i], b[i + 1], nullptr, nullptr);
    return f;
}

void PathTimingProblem::objectiveGradient(const Eigen::VectorXd& x, Eigen::VectorXd& gradient) const
{
    const Eigen::VectorXd b = profile(x.cwiseMax(0.0));
    const int n = grid_->knots();
    gradient = Eigen::VectorXd::Zero(n - 2);
    for (int i = 0; i + 1 < n; ++i) {
        double g[2];
        term(i, b[i], b[i + 1], g, nullptr);
        if (i >= 1) gradient[i - 1] += g[0];
        if (i + 1 <= n - 2) gradient[i] += g[1];
    }
}

void PathTimingProblem::constraints(const Eigen::VectorXd& x, Eigen::VectorXd& values) const
{
    const Eigen::VectorXd b = profile(x);
    values.resize(constraintCount());
    for (int r = 0; r < constraintCount(); ++r) {
        const int j = rowInterval_[static_cast<std::size_t>(r)];
        const PathRow& row = rowAt(r);
        values[r] = row.aCoefficient * (b[j + 1] - b[j]) / (2.0 * grid_->ds(j)) + row.bCoefficient * b[j];
    }
}

void PathTimingProblem::jacobianValues(const Eigen::VectorXd&, Eigen::VectorXd& values) const
{
    // Linear rows on (a_j, b_j): d/db_j = -p / 2ds + r, d/db_j+1 = p / 2ds, in the structure's order.
    const int n = grid_->knots();
    values.resize(static_cast<Eigen::Index>(jacobianStructure_.size()));
    Eigen::Index e = 0;
    for (int r = 0; r < constraintCount(); ++r) {
        const int j = rowInterval_[static_cast<std::size_t>(r)];
        const PathRow& row = rowAt(r);
        const double slope = row.aCoefficient / (2.0 * grid_->ds(j));
        for (int k : {j, j + 1})
            if (k >= 1 && k <= n - 2) values[e++] = (k == j ? -slope + row.bCoefficient : slope);
    }
}

void PathTimingProblem::hessianValues(const Eigen::VectorXd& x, double sigma, const Eigen::VectorXd&, Eigen::VectorXd& values) const
{
    const Eigen::VectorXd b = profile(x.cwiseMax(0.0));
    const int n = grid_->knots(), vars = n - 2;
    Eigen::VectorXd diagonal = Eigen::VectorXd::Zero(vars), lower = Eigen::VectorXd::Zero(std::max(vars - 1, 0));
    for (int i = 0; i + 1 < n; ++i) {
        double g[2], h[3];
        term(i, b[i], b[i + 1], g, h);
        // Term i couples b_i (variable i - 1) and b_i+1 (variable i).
        if (i >= 1) diagonal[i - 1] += h[0];
        if (i + 1 <= n - 2) diagonal[i] += h[2];
        if (i >= 1 && i + 1 <= n - 2) lower[i - 1] += h[1];
    }
    values.resize(static_cast<Eigen::Index>(hessianStructure_.size()));
    Eigen::Index e = 0;
    for (int k = 0; k < vars; ++k) {
        values[e++] = sigma * diagonal[k];
        if (k + 1 < vars) values[e++] = sigma * lower[k];
    }
}

std::vector<PlannedSample> pathTimingSamples(const PathTimingGrid& grid, const Eigen::VectorXd& b, const Eigen::MatrixXd& U)
{
    const int n = grid.knots();
    std::vector<PlannedSample> samples(static_cast<std::size_t>(n));
    double t = 0.0, cost = 0.0, work = 0.0;
    for (int i = 0; i < n; ++i) {
        PlannedSample& s = samples[static_cast<std::size_t>(i)];
        const int j = grid.sampleInterval(i);
        const double a = (b[j + 1] - b[j]) / (2.0 * grid.ds(j)), sd = std::sqrt(std::max(b[i], 0.0));
        s.p = grid.joints.q.col(i);
        s.w = grid.joints.firstDerivative.col(i) * sd;
        s.v = grid.joints.firstDerivative.col(i) * a + grid.joints.secondDerivative.col(i) * b[i];
        s.tau = grid.m.col(i) * a + grid.c.col(i) * b[i] + grid.g.col(i);
        s.power = s.tau.dot(s.w);
        s.t = t;
        if (i > 0) {
            const PlannedSample& before = samples[static_cast<std::size_t>(i - 1)];
            if (std::isfinite(before.h)) work += 0.5 * before.h * (std::abs(before.power) + std::abs(s.power));
        }
        s.cost = cost;
        s.work = work;
        if (i + 1 < n) {
            // At rest at both ends of an interval (the zero profile of a timing that does not
            // exist) the interval takes forever: said as +inf, and nothing is added for it.
            const double speeds = sd + std::sqrt(std::max(b[i + 1], 0.0));
            s.h = speeds > 0 ? 2.0 * grid.ds(i) / speeds : std::numeric_limits<double>::infinity();
            t += s.h;
            if (std::isfinite(s.h)) cost += s.h * s.tau.dot(U * s.tau);
        }
    }
    return samples;
}

}  // namespace variplan
