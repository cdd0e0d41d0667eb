#pragma once
// The planar PKM's actuator forces tau(p, pd, pdd) with their exact Jacobian and the Hessian of
// c^T tau in closed form: what the planner evaluates at every stage of every iteration. The model is
// PlanarPkmDynamicsT.h's (that generic-scalar code stays the reference the tests differentiate by AD).
//
// Why it has a short closed form: every coefficient depends on the EE's x alone (the legs' terms
// s_i, a_i = -dx_i / s_i), the forces are affine in the accelerations, quadratic in xd through the
// Coriolis terms (N = xd^2 (m00' / 2, m01'): the ones in yd cancel because m11 is constant), and
// the friction sees the slider speeds l_i = a_i(x) xd + yd. So
//   tau_i = P_i(x) xdd + Q_i(x) ydd + R_i(x) xd^2 + T_i(x) + f(l_i),
// where P_i .. T_i are 1-D functions of x known with their first and second derivatives from a_i and
// its derivatives (a' = -L^2 / s^3, a'' = 3 L^2 a / s^4, a''' = 3 L^2 (a' / s^4 - 4 a^2 / s^5)); and
// the Hessian over (x, y, xd, yd, xdd, ydd) has the few nonzeros these give (y appears nowhere).

#include "model/PlanarPkm.h"

#include <Eigen/Core>

namespace variplan {

struct PlanarPkmForceDerivatives {
    Eigen::Vector2d tau;
    Eigen::Matrix<double, 2, 6> jacobian;         ///< d tau / d (x, y, xd, yd, xdd, ydd)
    Eigen::Matrix<double, 6, 6> weightedHessian;  ///< d^2 (c^T tau), when weights were given
};

/// tau and its Jacobian; the weighted Hessian too when weights (c) is not null. Allocation-free.
void planarPkmForceDerivatives(const PlanarPkm& pkm, const Eigen::Vector2d& position, const Eigen::Vector2d& rate,
                         const Eigen::Vector2d& acceleration, const Eigen::Vector2d* weights, PlanarPkmForceDerivatives& out);

}  // namespace variplan
