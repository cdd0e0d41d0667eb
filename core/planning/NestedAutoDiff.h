#pragma once
// Exact Hessians of scalar functions by nested forward-mode automatic differentiation (Eigen's
// AutoDiffScalar of AutoDiffScalar): the planner's robot models are written once on a generic
// scalar and differentiated twice here.

#include <unsupported/Eigen/AutoDiff>

namespace variplan {

/// Hessian of f at x, f templated on its scalar (fixed dimension: no heap use, fast).
template <int Dim, class F>
Eigen::Matrix<double, Dim, Dim> nestedHessian(const Eigen::Matrix<double, Dim, 1>& x, F&& f)
{
    using Inner = Eigen::AutoDiffScalar<Eigen::Matrix<double, Dim, 1>>;
    using Outer = Eigen::AutoDiffScalar<Eigen::Matrix<Inner, Dim, 1>>;
    Eigen::Matrix<Outer, Dim, 1> xa;
    for (int i = 0; i < Dim; ++i) {
        xa(i).value() = Inner(x(i), Dim, i);
        xa(i).derivatives() = Eigen::Matrix<Inner, Dim, 1>::Unit(Dim, i);
        for (int j = 0; j < Dim; ++j) xa(i).derivatives()(j).derivatives().setZero();
    }
    const Outer out = f(xa);
    Eigen::Matrix<double, Dim, Dim> hess;
    for (int i = 0; i < Dim; ++i) hess.row(i) = out.derivatives()(i).derivatives().transpose();
    return hess;
}

}  // namespace variplan
