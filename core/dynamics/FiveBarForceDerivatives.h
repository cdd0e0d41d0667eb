#pragma once
// The five-bar's actuator torques tau(x, xd, xdd) with their exact Jacobian and the exact Hessian of
// c^T tau: what the planner evaluates at every stage of every iteration. The model is FiveBarDynamicsT.h's
// (that generic-scalar code stays the reference the tests differentiate by nested AD).
//
// How: phi = c^T tau is one forward sweep (each leg's elbow by circle intersection, its joint rate and
// acceleration, the bodies' d'Alembert forces, tau = F_theta + J_theta^-T F_x with J_theta^-T written out
// by cross products) and one reverse sweep of hand-written adjoint code over the same steps: grad phi in
// about three times the operations of tau. The Jacobian is two sweeps (c = e_1, e_2); the Hessian is the
// reverse sweep on forward-mode AD scalars over (x, xd) (4 directions: tau is affine in xdd with a
// coefficient of x alone, so the (xd, xdd) and (xdd, xdd) blocks vanish and the (x, xdd) block is the
// xdd rows of the differentiated gradient). Reverse over forward, written once on a scalar type; it
// replaced nested forward AD over (x, xd) (docs/benchmarks.md, "The stage kernels").

#include "model/FiveBar.h"

#include <Eigen/Core>

namespace variplan {

struct FiveBarForceDerivatives {
    Eigen::Vector2d tau;
    Eigen::Matrix<double, 2, 6> jacobian;         ///< d tau / d (x, xd, xdd)
    Eigen::Matrix<double, 6, 6> weightedHessian;  ///< d^2 (c^T tau), when weights were given
};

/// tau and its Jacobian; the weighted Hessian too when weights (c) is not null. Allocation-free.
void fiveBarForceDerivatives(const FiveBar& bar, const Eigen::Vector2d& x, const Eigen::Vector2d& xd, const Eigen::Vector2d& xdd,
                             const Eigen::Vector2d* weights, FiveBarForceDerivatives& out);

}  // namespace variplan
