#pragma once
// Cartesian-space dynamics of the planar PKM, derived with the Lagrange formalism:
//   M(x) xdd + N(x, xd) + G(x) = Jinv(x)^T (tau - f(ldot)),   ldot = Jinv(x) xd,
// with x the EE position and tau the two actuator forces (N) on the sliders.
//
// Derivation (see also docs/design.md "The planar PKM", Dynamics). Slider i sits at height y_i = y + s_i(x),
// s_i = sqrt(L^2 - dx_i^2), so ydot_i = u_i^T xd with u_i = (a_i, 1), a_i = ds_i/dx = -dx_i / s_i.
// Kinetic energy: EE (m_p) translating; sliders (m_s, plus the actuator's reflected inertia m_a)
// moving along y; each parallelogram leg of mass m_l is two uniform rods whose end points move with
// the platform joint (v_A = xd) and the slider (v_B = (0, ydot_i)); a uniform rod has
// T = m/6 (|v_A|^2 + v_A . v_B + |v_B|^2). Hence T = 1/2 xd^T M xd with
//   M = m_p I + sum_i [ (m_s + m_a) u_i u_i^T + m_l/3 (I + sym(e_y u_i^T) + u_i u_i^T) ].
// (At xd = (0, ydot) every body moves with ydot, so M22 is the whole moving mass m_p + 2 m_s + 2 m_l.)
// Potential: V = g [ m_p y + sum_i (m_s y_i + m_l (y + y_i)/2) ].
// M depends on x only (through a_i), da_i/dx = -L^2 / s_i^3, so the Coriolis/centrifugal vector is
//   N = (dM/dx xdot) xd - 1/2 (xd^T dM/dx xd) e_x, and G = dV/dx = g (sum_i (m_s + m_l/2) a_i, m_p + 2 m_s + 2 m_l).
// Friction and actuator damping act on the slider velocities: f_i = (F_v + b_a) ldot_i + F_c tanh(ldot_i / eps).

#include "model/PlanarPkm.h"

namespace variplan {

struct CartesianDynamics {
    Eigen::Matrix2d M;
    Eigen::Vector2d N;
    Eigen::Vector2d G;
};

Eigen::Matrix2d planarPkmMassMatrix(const PlanarPkm& pkm, const Point2& x);
/// dM/dx (M does not depend on y).
Eigen::Matrix2d planarPkmMassMatrixDerivative(const PlanarPkm& pkm, const Point2& x);
Eigen::Vector2d planarPkmCoriolis(const PlanarPkm& pkm, const Point2& x, const Eigen::Vector2d& xd);
Eigen::Vector2d planarPkmGravity(const PlanarPkm& pkm, const Point2& x);
CartesianDynamics pkmDynamics(const PlanarPkm& pkm, const Point2& x, const Eigen::Vector2d& xd);

double planarPkmKineticEnergy(const PlanarPkm& pkm, const Point2& x, const Eigen::Vector2d& xd);
double planarPkmPotentialEnergy(const PlanarPkm& pkm, const Point2& x);

/// Slider friction plus actuator damping forces (N) for slider velocities ldot (zero when both off).
Eigen::Vector2d planarPkmDissipativeForces(const PlanarPkm& pkm, const Eigen::Vector2d& sliderVelocities);

/// Inverse dynamics: actuator forces (N) that produce acceleration xdd at (x, xd).
Eigen::Vector2d planarPkmActuatorForces(const PlanarPkm& pkm, const Point2& x, const Eigen::Vector2d& xd,
                                  const Eigen::Vector2d& xdd);
/// Forward dynamics: EE acceleration under actuator forces tau.
Eigen::Vector2d planarPkmAcceleration(const PlanarPkm& pkm, const Point2& x, const Eigen::Vector2d& xd,
                                const Eigen::Vector2d& tau);

}  // namespace variplan
