#pragma once
// The hexapod's kinematics written once on a generic scalar S (double, or Eigen::AutoDiffScalar for
// the planner's exact derivatives): rotation and angular-velocity map of the roll-pitch-yaw
// coordinates, and per leg the platform joint, the leg's length and axis, their rates and
// accelerations, and their Jacobians with respect to the pose rates. GoughStewart.h documents the
// conventions; the dynamics (GoughStewartDynamicsT.h) build on these.

#include "model/GoughStewart.h"
#include "model/StableMath.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>

namespace variplan::gough_stewart_detail {

template <class S>
using Vec3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using Vec6 = Eigen::Matrix<S, 6, 1>;
template <class S>
using Mat3 = Eigen::Matrix<S, 3, 3>;
template <class S>
using Mat36 = Eigen::Matrix<S, 3, 6>;

template <class S>
Mat3<S> skew(const Vec3<S>& v)
{
    Mat3<S> m;
    m << S(0.0), -v(2), v(1), v(2), S(0.0), -v(0), -v(1), v(0), S(0.0);
    return m;
}

/// Rotation and angular-velocity map of q(3..5) = (roll, pitch, yaw), with dE/dt for the rates.
template <class S>
struct Orientation {
    Mat3<S> R;     ///< Rz(yaw) Ry(pitch) Rx(roll)
    Mat3<S> E;     ///< omega = E rpy_dot (omega in B)
    Mat3<S> Edot;  ///< dE/dt along rpy_dot
};

template <class S>
Orientation<S> orientation(const Vec3<S>& rpy, const Vec3<S>& rpyRate)
{
    using std::cos;
    using std::sin;
    const S cr = cos(rpy(0)), sr = sin(rpy(0)), cp = cos(rpy(1)), sp = sin(rpy(1)), cy = cos(rpy(2)), sy = sin(rpy(2));
    Orientation<S> o;
    o.R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
        sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,     //
        -sp, cp * sr, cp * cr;
    // omega = yaw_dot z + pitch_dot Rz(yaw) y + roll_dot Rz(yaw) Ry(pitch) x.
    o.E << cy * cp, -sy, S(0.0),  //
        sy * cp, cy, S(0.0),      //
        -sp, S(0.0), S(1.0);
    const S pd = rpyRate(1), yd = rpyRate(2);
    o.Edot << -sy * cp * yd - cy * sp * pd, -cy * yd, S(0.0),  //
        cy * cp * yd - sy * sp * pd, -sy * yd, S(0.0),         //
        -cp * pd, S(0.0), S(0.0);
    return o;
}

/// dR/droll, dR/dpitch, dR/dyaw of R = Rz(yaw) Ry(pitch) Rx(roll): the exact derivatives' chain rule
/// through the orientation (GoughStewartForceDerivatives, the planner's position Hessian).
template <class S>
std::array<Mat3<S>, 3> rotationDerivatives(const Vec3<S>& rpy)
{
    using std::cos;
    using std::sin;
    const S cr = cos(rpy(0)), sr = sin(rpy(0)), cp = cos(rpy(1)), sp = sin(rpy(1)), cy = cos(rpy(2)), sy = sin(rpy(2));
    const S zero(0.0);
    std::array<Mat3<S>, 3> d;
    d[0] << zero, cy * sp * cr + sy * sr, -cy * sp * sr + sy * cr,  //
        zero, sy * sp * cr - cy * sr, -sy * sp * sr - cy * cr,      //
        zero, cp * cr, -cp * sr;
    d[1] << -cy * sp, cy * cp * sr, cy * cp * cr,  //
        -sy * sp, sy * cp * sr, sy * cp * cr,      //
        -cp, -sp * sr, -sp * cr;
    d[2] << -sy * cp, -sy * sp * sr - cy * cr, -sy * sp * cr + cy * sr,  //
        cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,         //
        zero, zero, zero;
    return d;
}

/// The platform's motion at (q, qd, qdd): angular velocity and acceleration in B.
template <class S>
struct PlatformMotion {
    Orientation<S> o;
    Vec3<S> p, pd, pdd, omega, omegaDot;
};

template <class S>
PlatformMotion<S> platformMotion(const Vec6<S>& q, const Vec6<S>& qd, const Vec6<S>& qdd)
{
    PlatformMotion<S> m;
    m.o = orientation<S>(q.template tail<3>(), qd.template tail<3>());
    m.p = q.template head<3>();
    m.pd = qd.template head<3>();
    m.pdd = qdd.template head<3>();
    m.omega = m.o.E * qd.template tail<3>();
    m.omegaDot = m.o.E * qdd.template tail<3>() + m.o.Edot * qd.template tail<3>();
    return m;
}

/// Velocity Jacobian (3 x 6, w.r.t. the pose rates) and acceleration of a point fixed on the
/// platform at r = R r_A from the platform origin.
template <class S>
void platformPointMotion(const PlatformMotion<S>& m, const Vec3<S>& r, Mat36<S>& jacobian, Vec3<S>& acceleration)
{
    jacobian.template leftCols<3>().setIdentity();
    jacobian.template rightCols<3>() = -skew<S>(r) * m.o.E;
    acceleration = m.pdd + m.omegaDot.cross(r) + m.omega.cross(m.omega.cross(r));
}

/// One leg at (q, qd, qdd): length, axis and their rates.
template <class S>
struct LegRates {
    Vec3<S> r;       ///< R a_i
    Vec3<S> e;       ///< unit axis b_i -> A_i
    S l, ld, ldd;    ///< length and its rates
    Vec3<S> ed, edd; ///< axis rates
};

template <class S>
LegRates<S> legRates(const GoughStewart& h, int i, const PlatformMotion<S>& m)
{
    LegRates<S> g;
    g.r = m.o.R * h.platformPoints[i].template cast<S>();
    const Vec3<S> leg = m.p + g.r - h.basePoints[i].template cast<S>();
    g.l = stableSqrt(leg.squaredNorm());
    g.e = leg / g.l;
    const Vec3<S> v = m.pd + m.omega.cross(g.r);  // the platform joint's velocity and acceleration
    const Vec3<S> a = m.pdd + m.omegaDot.cross(g.r) + m.omega.cross(m.omega.cross(g.r));
    g.ld = g.e.dot(v);
    g.ldd = g.e.dot(a) + (v.squaredNorm() - g.ld * g.ld) / g.l;
    g.ed = (v - g.ld * g.e) / g.l;
    g.edd = (a - g.ldd * g.e - S(2.0) * g.ld * g.ed) / g.l;
    return g;
}

/// The same with the Jacobians w.r.t. the pose rates (for the mass matrix).
template <class S>
struct LegMotion : LegRates<S> {
    Mat36<S> jA;     ///< d(A_i velocity)/d qd
    Eigen::Matrix<S, 1, 6> jl;  ///< d l_dot / d qd (row i of dl/dq)
    Mat36<S> je;     ///< d e_dot / d qd
};

template <class S>
LegMotion<S> legMotion(const GoughStewart& h, int i, const PlatformMotion<S>& m)
{
    LegMotion<S> g;
    static_cast<LegRates<S>&>(g) = legRates<S>(h, i, m);
    Vec3<S> unused;
    platformPointMotion<S>(m, g.r, g.jA, unused);
    g.jl = g.e.transpose() * g.jA;
    g.je = (g.jA - g.e * g.jl) / g.l;
    return g;
}

/// J^-1 (rows (e_i^T, (R a_i x e_i)^T), eq. 10-12) at pose q, on S.
template <class S>
Eigen::Matrix<S, 6, 6> inverseJacobian(const GoughStewart& h, const Vec6<S>& q)
{
    const Mat3<S> R = orientation<S>(q.template tail<3>(), Vec3<S>::Zero()).R;
    Eigen::Matrix<S, 6, 6> j;
    for (int i = 0; i < 6; ++i) {
        const Vec3<S> r = R * h.platformPoints[i].template cast<S>();
        const Vec3<S> leg = q.template head<3>() + r - h.basePoints[i].template cast<S>();
        const Vec3<S> e = leg / stableSqrt(leg.squaredNorm());
        j.template block<1, 3>(i, 0) = e.transpose();
        j.template block<1, 3>(i, 3) = r.cross(e).transpose();
    }
    return j;
}

/// Leg lengths at pose q, on S.
template <class S>
Vec6<S> legLengths(const GoughStewart& h, const Vec6<S>& q)
{
    const Mat3<S> R = orientation<S>(q.template tail<3>(), Vec3<S>::Zero()).R;
    Vec6<S> l;
    for (int i = 0; i < 6; ++i)
        l(i) = stableSqrt((q.template head<3>() + R * h.platformPoints[i].template cast<S>() - h.basePoints[i].template cast<S>()).squaredNorm());
    return l;
}

}  // namespace variplan::gough_stewart_detail
