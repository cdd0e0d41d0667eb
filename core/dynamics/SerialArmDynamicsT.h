#pragma once
// The serial arm's recursive Newton-Euler inverse dynamics written once on a generic scalar S:
// double for evaluation, Eigen::AutoDiffScalar for the planner's exact derivatives.
// SerialArmDynamics.h documents the model (uniform links, tip payload, gravity along -y).

#include "model/SerialArm.h"

#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace variplan::serial_detail {

template <class S>
using VecX = Eigen::Matrix<S, Eigen::Dynamic, 1>;
template <class S>
using Vec2 = Eigen::Matrix<S, 2, 1>;

template <class S>
S cross(const Vec2<S>& a, const Vec2<S>& b)
{
    return a.x() * b.y() - a.y() * b.x();
}
template <class S>
Vec2<S> perp(const Vec2<S>& a)  // z x a
{
    return Vec2<S>(-a.y(), a.x());
}

/// tau = M(q) qdd + N(q, qd) + G(q) (gravity dropped when withGravity is false).
template <class S>
VecX<S> inverseDynamics(const SerialArm& arm, const VecX<S>& q, const VecX<S>& qd, const VecX<S>& qdd, bool withGravity)
{
    using std::cos;
    using std::sin;
    const int n = arm.dof();
    // Forward pass: absolute angle, rate and acceleration of each link; acceleration of each joint
    // origin. Gravity enters as an upward acceleration of the base.
    std::vector<Vec2<S>> link(static_cast<std::size_t>(n)), com(link.size()), comAcc(link.size());
    std::vector<S> alpha(link.size());
    Vec2<S> jointAcc(S(0.0), S(withGravity ? arm.gravity : 0.0));
    S phi(0.0), w(0.0), a(0.0);
    for (int i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        phi += q[i];
        w += qd[i];
        a += qdd[i];
        const Vec2<S> dir(cos(phi), sin(phi));
        link[k] = dir * S(arm.links[k].length);
        com[k] = dir * S(arm.links[k].comDistance);
        alpha[k] = a;
        comAcc[k] = jointAcc + perp<S>(com[k]) * a - com[k] * (w * w);
        jointAcc += perp<S>(link[k]) * a - link[k] * (w * w);
    }
    // Backward pass: force and moment each link receives at its proximal joint.
    Vec2<S> force = jointAcc * S(arm.payloadMass);  // the payload at the tip
    S moment(0.0);
    VecX<S> tau(n);
    for (int i = n - 1; i >= 0; --i) {
        const auto k = static_cast<std::size_t>(i);
        const ArmLink& l = arm.links[k];
        const Vec2<S> inertial = comAcc[k] * S(l.mass);
        moment = moment + cross<S>(link[k], force) + cross<S>(com[k], inertial) + alpha[k] * S(l.inertia);
        force = force + inertial;
        tau[i] = moment;
    }
    return tau;
}

}  // namespace variplan::serial_detail
