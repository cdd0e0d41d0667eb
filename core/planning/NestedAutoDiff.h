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

/// Hessian over y = (q, qd, qdd) (3 Dof entries) of phi(q, qd, qdd) = c^T tau for inverse dynamics,
/// which are affine in the accelerations with a coefficient that depends on the positions alone
/// (M(q) qdd + ...; friction sees only the rates): the (qd, qdd) and (qdd, qdd) blocks vanish, the
/// (q, qdd) block is d/dq [phi(qdd + e_j) - phi(qdd)] (exact for an affine function) by first-order AD
/// over q, and only the (q, qd) block needs nested AD, over 2 Dof variables instead of 3 Dof: about
/// (2/3)^2 of the nested operations. phi is generic: phi(q, qd, qdd) on fixed-size vectors of any scalar.
template <int Dof, class Phi>
Eigen::Matrix<double, 3 * Dof, 3 * Dof> accelerationAffineHessian(const Eigen::Matrix<double, Dof, 1>& q,
                                                                   const Eigen::Matrix<double, Dof, 1>& qd,
                                                                   const Eigen::Matrix<double, Dof, 1>& qdd, Phi&& phi)
{
    Eigen::Matrix<double, 2 * Dof, 1> y;
    y << q, qd;
    const Eigen::Matrix<double, 2 * Dof, 2 * Dof> top = nestedHessian<2 * Dof>(y, [&](const auto& x) {
        using S = typename std::decay_t<decltype(x)>::Scalar;
        const Eigen::Matrix<S, Dof, 1> qs = x.template head<Dof>(), qds = x.template tail<Dof>();
        return phi(qs, qds, Eigen::Matrix<S, Dof, 1>(qdd.template cast<S>()));
    });
    using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, Dof, 1>>;
    Eigen::Matrix<Ad, Dof, 1> qa;
    for (int i = 0; i < Dof; ++i) qa(i) = Ad(q(i), Dof, i);
    const Eigen::Matrix<Ad, Dof, 1> rate = qd.template cast<Ad>();
    const Ad base = phi(qa, rate, Eigen::Matrix<Ad, Dof, 1>(qdd.template cast<Ad>()));
    Eigen::Matrix<double, Dof, Dof> mixed;  // d^2 phi / dq dqdd_j, column j
    for (int j = 0; j < Dof; ++j) {
        const Eigen::Matrix<double, Dof, 1> stepped = qdd + Eigen::Matrix<double, Dof, 1>::Unit(j);
        mixed.col(j) = phi(qa, rate, Eigen::Matrix<Ad, Dof, 1>(stepped.template cast<Ad>())).derivatives() - base.derivatives();
    }
    Eigen::Matrix<double, 3 * Dof, 3 * Dof> hessian = Eigen::Matrix<double, 3 * Dof, 3 * Dof>::Zero();
    hessian.template topLeftCorner<2 * Dof, 2 * Dof>() = top;
    hessian.template block<Dof, Dof>(0, 2 * Dof) = mixed;
    hessian.template block<Dof, Dof>(2 * Dof, 0) = mixed.transpose();
    return hessian;
}

}  // namespace variplan
