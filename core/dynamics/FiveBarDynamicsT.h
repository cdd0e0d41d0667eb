#pragma once
// The five-bar's inverse dynamics in its end-effector coordinates, written once on a generic scalar
// (the planner differentiates it by AD; dynamics/FiveBarDynamics.h gives the double version).
// Derivation (docs/design.md "The planar five-bar"): leg i's closure e_i . (xd - l1 u_perp_i thd_i) = 0
// gives thd_i = e_i . xd / s_i with s_i = l1 e_i . u_perp_i, and its derivative
// thdd_i = (e_i . xdd + |w_i|^2 + l1 thd_i^2 e_i . u_i) / s_i, w_i = xd - l1 u_perp_i thd_i (P's velocity
// relative to the elbow). d'Alembert's principle over the bodies -- proximal links turning about
// A_i (J_i = m1 l1^2 / 3 + J_r), distal rods (mass m2 at their middle, m2 l2^2 / 12 about it), the
// end-effector mass at P -- splits each body's virtual work into a part along d theta (F_theta) and
// one along dx (F_x); with d theta = J_theta dx, J_theta's rows e_i^T / s_i, the actuator torques are
// tau = F_theta + J_theta^-T F_x.

#include "model/FiveBar.h"

namespace variplan::five_bar_detail {

template <class S>
using Vec2 = Eigen::Matrix<S, 2, 1>;

template <class S>
Vec2<S> perp(const Vec2<S>& v)
{
    return Vec2<S>(-v(1), v(0));
}

/// Each leg's joint rate and the motion of its bodies at (x, xd, xdd).
template <class S>
struct LegMotion {
    FiveBarLeg<S> leg;
    S s, thetaDot, thetaDdot;
    Vec2<S> w;  ///< P's velocity relative to the elbow
};

template <class S>
LegMotion<S> legMotion(const FiveBar& bar, int i, const Vec2<S>& x, const Vec2<S>& xd, const Vec2<S>& xdd)
{
    const double l1 = bar.proximalLength;
    LegMotion<S> m;
    m.leg = fiveBarLeg<S>(bar, i, x);
    const Vec2<S> up = perp<S>(m.leg.u);
    m.s = l1 * m.leg.e.dot(up);
    m.thetaDot = m.leg.e.dot(xd) / m.s;
    m.w = xd - (l1 * m.thetaDot) * up;
    m.thetaDdot = (m.leg.e.dot(xdd) + m.w.squaredNorm() + (l1 * m.thetaDot * m.thetaDot) * m.leg.e.dot(m.leg.u)) / m.s;
    return m;
}

/// The actuators' joint rates for end-effector velocity xd: J_theta xd.
template <class S>
Vec2<S> jointRates(const FiveBar& bar, const Vec2<S>& x, const Vec2<S>& xd)
{
    const Vec2<S> zero(S(0.0), S(0.0));
    return Vec2<S>(legMotion<S>(bar, 0, x, xd, zero).thetaDot, legMotion<S>(bar, 1, x, xd, zero).thetaDot);
}

/// The two actuator torques (N m).
template <class S>
Vec2<S> actuatorTorques(const FiveBar& bar, const Vec2<S>& x, const Vec2<S>& xd, const Vec2<S>& xdd)
{
    const double l1 = bar.proximalLength, l2 = bar.distalLength, g = bar.gravity;
    const double proximalInertia = bar.proximalMass * l1 * l1 / 3.0 + bar.rotorInertia;  // about A_i
    const double distalInertia = bar.distalMass * l2 * l2 / 12.0;                        // about its middle
    const Vec2<S> gravity(S(0.0), S(g));  // the weight's reaction: m (a + g e_y)
    Vec2<S> fTheta(S(0.0), S(0.0));
    Vec2<S> fX = S(bar.endEffectorMass) * Vec2<S>(xdd + gravity);
    Vec2<S> e[2];
    S s[2];
    for (int i = 0; i < 2; ++i) {
        const LegMotion<S> m = legMotion<S>(bar, i, x, xd, xdd);
        const Vec2<S>& u = m.leg.u;
        const Vec2<S> up = perp<S>(u);
        e[i] = m.leg.e;
        s[i] = m.s;
        // Proximal link: turning about A_i, its centre at l1 / 2 along u.
        fTheta(i) += proximalInertia * m.thetaDdot + (bar.proximalMass * g * 0.5 * l1) * u(0);
        // Distal rod: its centre halfway between the elbow and P; angular acceleration e x (xdd - a_B) / l2^2.
        const Vec2<S> elbowAcceleration = S(l1) * Vec2<S>(m.thetaDdot * up - (m.thetaDot * m.thetaDot) * u);
        const Vec2<S> force = S(bar.distalMass) * Vec2<S>(S(0.5) * Vec2<S>(elbowAcceleration + xdd) + gravity);
        const S moment = distalInertia * cross2<S>(m.leg.e, Vec2<S>(xdd - elbowAcceleration)) / (l2 * l2);
        // Its centre moves by (l1 u_perp d theta + dx) / 2 and it turns by e x (dx - l1 u_perp d theta) / l2^2.
        fTheta(i) += S(0.5 * l1) * force.dot(up) - moment * (l1 / (l2 * l2)) * m.leg.e.dot(u);
        fX += S(0.5) * force + (moment / S(l2 * l2)) * Vec2<S>(-m.leg.e(1), m.leg.e(0));
    }
    // tau = F_theta + J_theta^-T F_x: J_theta^T y = F_x, the columns of J_theta^T being e_i / s_i.
    const S c = cross2<S>(e[0], e[1]);
    return Vec2<S>(fTheta(0) + s[0] * cross2<S>(fX, e[1]) / c, fTheta(1) + s[1] * cross2<S>(e[0], fX) / c);
}

/// Kinetic energy from the bodies' velocities (J): the tests' independent check of the torques.
template <class S>
S kineticEnergy(const FiveBar& bar, const Vec2<S>& x, const Vec2<S>& xd)
{
    const double l1 = bar.proximalLength;
    const double proximalInertia = bar.proximalMass * l1 * l1 / 3.0 + bar.rotorInertia;
    S t = 0.5 * bar.endEffectorMass * xd.squaredNorm();
    const Vec2<S> zero(S(0.0), S(0.0));
    for (int i = 0; i < 2; ++i) {
        const LegMotion<S> m = legMotion<S>(bar, i, x, xd, zero);
        const Vec2<S> elbowVelocity = (l1 * m.thetaDot) * perp<S>(m.leg.u);
        t += 0.5 * proximalInertia * m.thetaDot * m.thetaDot;
        // A uniform rod from its ends' velocities: m/6 (|v_A|^2 + v_A . v_B + |v_B|^2), its rotation included.
        t += (bar.distalMass / 6.0) * (elbowVelocity.squaredNorm() + elbowVelocity.dot(xd) + xd.squaredNorm());
    }
    return t;
}

/// Potential energy (J), zero with every body at y = 0.
template <class S>
S potentialEnergy(const FiveBar& bar, const Vec2<S>& x)
{
    const double l1 = bar.proximalLength, g = bar.gravity;
    S v = bar.endEffectorMass * g * x(1);
    for (int i = 0; i < 2; ++i) {
        const FiveBarLeg<S> leg = fiveBarLeg<S>(bar, i, x);
        const S elbowY = l1 * leg.u(1);
        v += bar.proximalMass * g * 0.5 * elbowY + bar.distalMass * g * 0.5 * (elbowY + x(1));
    }
    return v;
}

}  // namespace variplan::five_bar_detail
