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

/// The same for a dimension known at run time, at most MaxDim (the serial arm's 3n stage
/// variables): bounded-size derivative vectors live on the stack, no allocation per operation.
template <int MaxDim, class F>
Eigen::MatrixXd nestedHessianBounded(const Eigen::VectorXd& x, F&& f)
{
    const auto n = x.size();
    using InnerDer = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, MaxDim, 1>;
    using Inner = Eigen::AutoDiffScalar<InnerDer>;
    using OuterDer = Eigen::Matrix<Inner, Eigen::Dynamic, 1, 0, MaxDim, 1>;
    using Outer = Eigen::AutoDiffScalar<OuterDer>;
    Eigen::Matrix<Outer, Eigen::Dynamic, 1, 0, MaxDim, 1> xa(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        xa(i).value() = Inner(x(i), n, i);
        xa(i).derivatives() = OuterDer(n);
        for (Eigen::Index j = 0; j < n; ++j) xa(i).derivatives()(j) = Inner(i == j ? 1.0 : 0.0, InnerDer::Zero(n));
    }
    const Outer out = f(xa);
    Eigen::MatrixXd hess = Eigen::MatrixXd::Zero(n, n);
    if (out.derivatives().size() == n)
        for (Eigen::Index i = 0; i < n; ++i)
            if (out.derivatives()(i).derivatives().size() == n) hess.row(i) = out.derivatives()(i).derivatives().transpose();
    return hess;
}

}  // namespace variplan
