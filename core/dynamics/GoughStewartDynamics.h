#pragma once
// Dynamics of the 6-DOF Gough-Stewart platform (Khoukhi et al. 2005, section 3.2) in the planner's coordinates
// q = (x, y, z, roll, pitch, yaw):
//   M(q) qdd + N(q, qd) + G(q) = (dl/dq)^T (tau - f_a(l_ddot, l_dot) - f_friction(l_dot)) + (wrench terms),
// with tau the six leg forces (N).
// Bodies, as the paper's kinetic and potential energies sum them (eq. 15-21): the platform (mass m_E,
// inertia tensor I_A about its centre of mass r_A, eq. 15-16), and per leg a cylinder (point mass m1
// at l1 from the base joint, turning with the leg) and a piston (point mass m2 at l2 from the platform
// joint, turning and sliding), so T = 1/2 qd^T M(q) qd with M = sum_b J_b^T m_b J_b + J_w^T I J_w (eq. 18-19),
// V = g (m_E z_G + sum_i m1 z_ci + m2 z_di) (eq. 20-21).
// The actuator model (eq. 34-39: screw and motor inertia and damping reflected to the leg through
// 2 pi / pitch) and the friction (eq. 42-44, Coulomb smoothed by tanh) act along each leg; both
// switchable (BallscrewActuator, PrismaticFriction). External contact wrench (eq. 41): force and moment on the
// platform, in B, at its origin.
// The forces are computed by d'Alembert's principle on the same bodies (GoughStewartDynamicsT.h);
// M, T and V here are the Lagrangian side, which the tests differentiate by finite differences to
// check the forces independently.

#include "model/GoughStewart.h"

namespace variplan {

/// Inertia matrix in the coordinates q (6 x 6, symmetric positive definite).
Matrix6d hexapodMassMatrix(const GoughStewart& h, const Vector6d& q);
/// Kinetic energy (J) summed over the bodies from their velocities (eq. 15, 17).
double hexapodKineticEnergy(const GoughStewart& h, const Vector6d& q, const Vector6d& qd);
/// Potential energy (J), zero with every body at z = 0 (eq. 20-21).
double hexapodPotentialEnergy(const GoughStewart& h, const Vector6d& q);

/// The bodies' positions, for drawing and for the tests' finite differences: the platform's centre
/// of mass and rotation, and per leg the cylinder's and the piston's centres of mass.
struct HexapodBodies {
    Eigen::Vector3d platformCentre;
    Eigen::Matrix3d rotation;
    std::array<Eigen::Vector3d, 6> cylinderCentres, pistonCentres;
};
HexapodBodies hexapodBodies(const GoughStewart& h, const Vector6d& q);

/// Inverse dynamics: leg forces (N) that produce qdd at (q, qd), under an optional external wrench
/// (force, moment on the platform in B, N and N m).
Vector6d hexapodLegForces(const GoughStewart& h, const Vector6d& q, const Vector6d& qd, const Vector6d& qdd,
                          const Vector6d* wrench = nullptr);
/// Forward dynamics: qdd under leg forces tau (the forces are affine in qdd: solved exactly).
Vector6d hexapodAcceleration(const GoughStewart& h, const Vector6d& q, const Vector6d& qd, const Vector6d& tau,
                             const Vector6d* wrench = nullptr);
/// Leg rates l_dot = (dl/dq) qd (m/s).
Vector6d hexapodLegRates(const GoughStewart& h, const Vector6d& q, const Vector6d& qd);
/// Power dissipated by friction and actuator damping at leg rates l_dot (W, >= 0).
double hexapodDissipatedPower(const GoughStewart& h, const Vector6d& legRates);

}  // namespace variplan
