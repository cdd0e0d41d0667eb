#include "path/JointPathSpline.h"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

namespace variplan {

namespace {
/// Slope at x[0] of the polynomial through the first `count` (2 .. 4) knots x[0], x[1], ... with
/// values y (Newton's divided differences): an end slope as accurate as the interior's.
Eigen::VectorXd endSlope(const double* x, const Eigen::VectorXd* const* y, int count)
{
    // d1 = [x0,x1], d2 = [x0,x1,x2], d3 = [x0..x3]; p'(x0) = d1 + d2 (x0 - x1) + d3 (x0 - x1)(x0 - x2).
    const Eigen::VectorXd d01 = (*y[1] - *y[0]) / (x[1] - x[0]);
    if (count == 2) return d01;
    const Eigen::VectorXd d12 = (*y[2] - *y[1]) / (x[2] - x[1]);
    const Eigen::VectorXd d012 = (d12 - d01) / (x[2] - x[0]);
    Eigen::VectorXd slope = d01 + d012 * (x[0] - x[1]);
    if (count == 3) return slope;
    const Eigen::VectorXd d23 = (*y[3] - *y[2]) / (x[3] - x[2]);
    const Eigen::VectorXd d123 = (d23 - d12) / (x[3] - x[1]);
    const Eigen::VectorXd d0123 = (d123 - d012) / (x[3] - x[0]);
    return slope + d0123 * (x[0] - x[1]) * (x[0] - x[2]);
}
}  // namespace

JointPathSpline JointPathSpline::through(const Eigen::VectorXd& s, const Eigen::MatrixXd& q)
{
    const Eigen::Index n = s.size();
    if (n < 2) throw std::invalid_argument("a joint path needs at least two points");
    if (q.cols() != n) throw std::invalid_argument("a joint path needs one configuration per path parameter");
    for (Eigen::Index i = 1; i < n; ++i)
        if (!(s[i] > s[i - 1]))
            throw std::invalid_argument("path points " + std::to_string(i - 1) + " and " + std::to_string(i) +
                                        " coincide (zero path length between them)");
    JointPathSpline spline;
    spline.s = s;
    spline.q = q;
    const Eigen::Index dof = q.rows();
    Eigen::VectorXd h = s.tail(n - 1) - s.head(n - 1);
    Eigen::MatrixXd delta(dof, n - 1);
    for (Eigen::Index i = 0; i + 1 < n; ++i) delta.col(i) = (q.col(i + 1) - q.col(i)) / h[i];

    Eigen::MatrixXd m(dof, n);  // slopes at the knots
    if (n == 2) {
        m.col(0) = m.col(1) = delta.col(0);
    } else {
        // Interior: continuity of q'' at each knot, h_i m_{i-1} + 2 (h_{i-1} + h_i) m_i + h_{i-1} m_{i+1}
        // = 3 (h_i delta_{i-1} + h_{i-1} delta_i); the end slopes fixed (clamped).
        // The end slopes of the cubic through the first (last) four knots: O(h^3), so q'' keeps its
        // O(h^2) up to the ends.
        const int count = static_cast<int>(std::min<Eigen::Index>(n, 4));
        double xs[4], xe[4];
        Eigen::VectorXd cols[8];
        const Eigen::VectorXd* ys[4];
        const Eigen::VectorXd* ye[4];
        for (int k = 0; k < count; ++k) {
            xs[k] = s[k];
            xe[k] = s[n - 1 - k];
            cols[k] = q.col(k);
            cols[4 + k] = q.col(n - 1 - k);
            ys[k] = &cols[k];
            ye[k] = &cols[4 + k];
        }
        const Eigen::VectorXd startSlope = endSlope(xs, ys, count), endSlopeValue = endSlope(xe, ye, count);
        std::vector<Eigen::Triplet<double>> entries;
        entries.reserve(static_cast<std::size_t>(3 * n));
        Eigen::MatrixXd rhs(n, dof);
        entries.emplace_back(0, 0, 1.0);
        rhs.row(0) = startSlope.transpose();
        entries.emplace_back(static_cast<int>(n - 1), static_cast<int>(n - 1), 1.0);
        rhs.row(n - 1) = endSlopeValue.transpose();
        for (Eigen::Index i = 1; i + 1 < n; ++i) {
            const int r = static_cast<int>(i);
            entries.emplace_back(r, r - 1, h[i]);
            entries.emplace_back(r, r, 2.0 * (h[i - 1] + h[i]));
            entries.emplace_back(r, r + 1, h[i - 1]);
            rhs.row(i) = 3.0 * (h[i] * delta.col(i - 1) + h[i - 1] * delta.col(i)).transpose();
        }
        Eigen::SparseMatrix<double> a(n, n);
        a.setFromTriplets(entries.begin(), entries.end());
        // Tridiagonal and diagonally dominant: LU without pivoting trouble, O(n).
        Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
        lu.compute(a);
        if (lu.info() != Eigen::Success) throw std::invalid_argument("the joint path's spline system is singular");
        m = lu.solve(rhs).transpose();
    }
    spline.firstDerivative = m;
    spline.secondDerivative.resize(dof, n);
    for (Eigen::Index i = 0; i + 1 < n; ++i)
        spline.secondDerivative.col(i) = (6.0 * delta.col(i) - 4.0 * m.col(i) - 2.0 * m.col(i + 1)) / h[i];
    spline.secondDerivative.col(n - 1) = (-6.0 * delta.col(n - 2) + 2.0 * m.col(n - 2) + 4.0 * m.col(n - 1)) / h[n - 2];
    return spline;
}

void JointPathSpline::evaluate(double x, Eigen::VectorXd& value, Eigen::VectorXd* first, Eigen::VectorXd* second) const
{
    const Eigen::Index n = s.size();
    x = std::clamp(x, s[0], s[n - 1]);
    const double* begin = s.data();
    Eigen::Index i = static_cast<Eigen::Index>(std::upper_bound(begin, begin + n, x) - begin) - 1;
    i = std::clamp<Eigen::Index>(i, 0, n - 2);
    const double h = s[i + 1] - s[i], t = (x - s[i]) / h;
    // Cubic Hermite form on [s_i, s_i+1] from the values and slopes at both ends.
    const double h00 = (1 + 2 * t) * (1 - t) * (1 - t), h10 = t * (1 - t) * (1 - t), h01 = t * t * (3 - 2 * t), h11 = t * t * (t - 1);
    value = h00 * q.col(i) + h10 * h * firstDerivative.col(i) + h01 * q.col(i + 1) + h11 * h * firstDerivative.col(i + 1);
    if (first) {
        const double d00 = 6 * t * t - 6 * t, d10 = 3 * t * t - 4 * t + 1, d01 = -d00, d11 = 3 * t * t - 2 * t;
        *first = (d00 * q.col(i) + d01 * q.col(i + 1)) / h + d10 * firstDerivative.col(i) + d11 * firstDerivative.col(i + 1);
    }
    if (second) {
        const double e00 = 12 * t - 6, e10 = 6 * t - 4, e01 = -e00, e11 = 6 * t - 2;
        *second = (e00 * q.col(i) + e01 * q.col(i + 1)) / (h * h) + (e10 * firstDerivative.col(i) + e11 * firstDerivative.col(i + 1)) / h;
    }
}

}  // namespace variplan
