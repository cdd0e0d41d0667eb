#pragma once
// The hexapod's leg forces tau(q, qd, qdd) with their exact Jacobian and the exact Hessian of c^T tau:
// what the planner evaluates at every stage of every iteration. The model is GoughStewartDynamicsT.h's
// (that generic-scalar code stays the reference the tests differentiate by nested AD).
//
// Why it is cheap: tau = A^-1 W(y) + a(y), with A = J^-T (columns (e_i; r_i x e_i)), W the bodies'
// inertia wrench at the platform and a the legs' actuator and friction terms. For weights c,
//   phi(y) = c^T tau = lambda^T W(y) - lambda^T A(y) tau_bar + c^T a(y) + const,
// with lambda = A^-T c and tau_bar = A^-1 W held fixed (the adjoint identity: the terms from the
// dependence of lambda and tau_bar cancel at first order). So grad phi is one reverse sweep of
// hand-written adjoint code over W, A and a -- no linear solve inside any derivative, about three times
// the operations of tau itself -- and the Jacobian is six such sweeps (c = e_k, lambda = row k of A^-1).
// The identity holds for every y with lambda(y) and tau_bar(y) as defined, so its derivative is the
// Hessian: the same sweep on forward-mode AD scalars over (q, qd) (12 directions; qdd enters affinely
// with a coefficient of q alone, so the (qd, qdd) and (qdd, qdd) blocks vanish and the (q, qdd) block is
// the transpose of the rows of the qdd components). Reverse over forward, written once on a scalar type.

#include "model/GoughStewart.h"

#include <Eigen/Core>

namespace variplan {

struct GoughStewartForceDerivatives {
    Vector6d tau;
    Eigen::Matrix<double, 6, 18> jacobian;          ///< d tau / d (q, qd, qdd)
    Eigen::Matrix<double, 18, 18> weightedHessian;  ///< d^2 (c^T tau), when weights were given
};

/// tau and its Jacobian; the weighted Hessian too when weights (c) is not null. Allocation-free.
void goughStewartForceDerivatives(const GoughStewart& hexapod, const Vector6d& q, const Vector6d& qd, const Vector6d& qdd,
                                  const Vector6d* weights, GoughStewartForceDerivatives& out);

/// The Hessian of c^T tau alone (18 x 18): the same values as goughStewartForceDerivatives' weighted
/// Hessian without its six sweeps of the Jacobian (the planner's Hessian has tau and the Jacobian from
/// the evaluation at the same point).
Eigen::Matrix<double, 18, 18> goughStewartWeightedForceHessian(const GoughStewart& hexapod, const Vector6d& q, const Vector6d& qd,
                                                               const Vector6d& qdd, const Vector6d& weights);
/// The gradient of c^T tau alone (one forward and one reverse sweep): what the Jacobian's rows are.
Eigen::Matrix<double, 18, 1> goughStewartWeightedForceGradient(const GoughStewart& hexapod, const Vector6d& q, const Vector6d& qd,
                                                               const Vector6d& qdd, const Vector6d& weights);

}  // namespace variplan
