#pragma once
// The weighted force Hessian over y = (q, qd, qdd) from the derivative of its gradient along (q, qd)
// alone: the reverse sweeps of c^T tau (GoughStewartForceDerivatives, FiveBarForceDerivatives) run on
// forward AD scalars over (q, qd) give the 3 Dof x 2 Dof columns d grad / d(q, qd). tau is affine in qdd
// with a coefficient of q alone, so the (qd, qdd) and (qdd, qdd) blocks vanish and the (q, qdd) block is
// the qdd rows of those columns.

#include <Eigen/Core>

namespace variplan {

template <class AdScalar, int Dof>
Eigen::Matrix<double, 3 * Dof, 3 * Dof> affineAccelerationHessian(const Eigen::Matrix<AdScalar, 3 * Dof, 1>& gradient)
{
    Eigen::Matrix<double, 3 * Dof, 2 * Dof> columns;  // d grad / d (q, qd)
    for (int i = 0; i < 3 * Dof; ++i) columns.row(i) = gradient(i).derivatives().transpose();
    Eigen::Matrix<double, 3 * Dof, 3 * Dof> h = Eigen::Matrix<double, 3 * Dof, 3 * Dof>::Zero();
    // Symmetric in exact arithmetic; the mean of the two triangles, so it is so in floating point too.
    h.template topLeftCorner<2 * Dof, 2 * Dof>() =
        0.5 * (columns.template topRows<2 * Dof>() + columns.template topRows<2 * Dof>().transpose());
    h.template block<Dof, 2 * Dof>(2 * Dof, 0) = columns.template bottomRows<Dof>();
    h.template block<2 * Dof, Dof>(0, 2 * Dof) = columns.template bottomRows<Dof>().transpose();
    return h;
}

}  // namespace variplan
