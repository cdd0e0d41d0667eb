#pragma once
// The hexapod's inverse dynamics written once on a generic scalar S (double for evaluation,
// Eigen::AutoDiffScalar for the planner's exact derivatives). GoughStewartDynamics.h documents the
// model; this is d'Alembert's principle on the bodies the paper's Lagrangian sums (eq. 15-21), which
// gives the same generalised forces as eq. 26 without differentiating M(q) (the tests check the two
// against each other by finite differences of the energies).
//
// Worked in twist space, where it is cheapest to differentiate: every body's inertia force is
// carried to the platform as a wrench W = (force, moment about the platform origin, in B), a strut
// part's through its leg's platform joint (J_c^T f = J_A^T (l1 / l) P f, P = I - e e^T, for the
// cylinder; J_A^T (e e^T + (l - l2) / l P) f for the piston), and the legs balance it:
// J^-T tau = W (eq. 11-12; the generalised forces are diag(I, E^T) W, and E cancels).

#include "model/GenericLinearSolve.h"
#include "model/GoughStewartKinematicsT.h"
#include "model/StableMath.h"

#include <cmath>

namespace variplan::gough_stewart_detail {

inline double effectiveLegMass(const GoughStewart& h)
{
    return h.actuator.enabled ? h.actuator.reflectedMass() : 0.0;
}

/// Leg forces tau (N, positive pushing the platform away from the base) for (q, qd, qdd), with
/// an optional external wrench (force, moment) done BY the environment ON the platform (eq. 41).
template <class S>
Vec6<S> legForces(const GoughStewart& h, const Vec6<S>& q, const Vec6<S>& qd, const Vec6<S>& qdd, const Vector6d* wrench = nullptr)
{
    const PlatformMotion<S> m = platformMotion<S>(q, qd, qdd);
    const Vec3<S> g(S(0.0), S(0.0), S(-h.gravity));
    Vec3<S> force, moment;
    // Platform: translation of its centre of mass, rotation about it (eq. 15-16); I omega_dot +
    // omega x I omega evaluated in A, where the inertia tensor is constant.
    {
        const Vec3<S> rc = m.o.R * h.platformCentreOfMass.template cast<S>();
        const Vec3<S> ac = m.pdd + m.omegaDot.cross(rc) + m.omega.cross(m.omega.cross(rc));
        force = (ac - g) * S(h.platformMass);
        const Mat3<S> inertia = h.platformInertia.template cast<S>();
        const Vec3<S> wA = m.o.R.transpose() * m.omega, wdA = m.o.R.transpose() * m.omegaDot;
        moment = rc.cross(force) + m.o.R * (inertia * wdA + wA.cross(inertia * wA));
    }
    Eigen::Matrix<S, 6, 6> jinvT;  // columns (e_i; r_i x e_i): J^-T
    std::array<LegRates<S>, 6> legs;
    for (int i = 0; i < 6; ++i) {
        const LegRates<S>& leg = legs[i] = legRates<S>(h, i, m);
        Vec3<S> atJoint = Vec3<S>::Zero();  // the strut's inertia force carried to its platform joint
        if (h.cylinderMass > 0.0) {
            const Vec3<S> f = (leg.edd * S(h.cylinderOffset) - g) * S(h.cylinderMass);
            atJoint += (f - leg.e * leg.e.dot(f)) * (S(h.cylinderOffset) / leg.l);
        }
        if (h.pistonMass > 0.0) {
            const S arm = leg.l - S(h.pistonOffset);
            const Vec3<S> a = leg.e * leg.ldd + leg.ed * (S(2.0) * leg.ld) + leg.edd * arm;
            const Vec3<S> f = (a - g) * S(h.pistonMass);
            const S along = leg.e.dot(f);
            atJoint += leg.e * along + (f - leg.e * along) * (arm / leg.l);
        }
        force += atJoint;
        moment += leg.r.cross(atJoint);
        jinvT.template block<3, 1>(0, i) = leg.e;
        jinvT.template block<3, 1>(3, i) = leg.r.cross(leg.e);
    }
    if (wrench) {
        force -= wrench->head<3>().template cast<S>();
        moment -= wrench->tail<3>().template cast<S>();
    }
    Vec6<S> w;
    w << force, moment;
    Vec6<S> tau = GenericLu<S, 6>(jinvT).solve(w);
    const double ma = effectiveLegMass(h);
    for (int i = 0; i < 6; ++i) {
        const S ld = legs[i].ld;
        if (h.actuator.enabled) tau(i) += S(ma) * legs[i].ldd + S(h.actuator.reflectedDamping()) * ld;
        if (h.friction.enabled)
            tau(i) += S(h.friction.viscous) * ld + S(h.friction.coulomb) * stableTanh(ld / S(h.friction.smoothing));
    }
    return tau;
}

}  // namespace variplan::gough_stewart_detail
