#include "dynamics/FiveBarForceDerivatives.h"

#include "dynamics/AffineAccelerationHessian.h"
#include "dynamics/FiveBarDynamicsT.h"

#include <array>
#include <cmath>
#include <unsupported/Eigen/AutoDiff>

namespace variplan {

namespace {
using namespace five_bar_detail;

/// One leg's intermediate values of the forward sweep, kept for the reverse sweep.
template <class S>
struct LegSweep {
    LegMotion<S> motion;  ///< u, e, the circle intersection's d, rho2, k, m; s, thetaDot, w, thetaDdot
    Vec2<S> up;          ///< u_perp
    Vec2<S> elbowAcceleration, force, relative;  ///< the distal rod's: a_B, its d'Alembert force, xdd - a_B
    S moment;
};

/// The forward sweep: every value the reverse sweep needs, and tau.
template <class S>
struct Sweep {
    std::array<LegSweep<S>, 2> legs;
    Vec2<S> fX;
    S across;    ///< e_1 x e_2
    S crossing[2];  ///< fX x e_2 and e_1 x fX
    Vec2<S> tau;
};

template <class S>
void forwardSweep(const FiveBar& bar, const Vec2<S>& x, const Vec2<S>& xd, const Vec2<S>& xdd, Sweep<S>& s)
{
    // The same operations as actuatorTorques<S> (FiveBarDynamicsT.h), in the same order: tau is
    // that function's to the last bit.
    const double l1 = bar.proximalLength, l2 = bar.distalLength, g = bar.gravity;
    const double proximalInertia = bar.proximalMass * l1 * l1 / 3.0 + bar.rotorInertia;
    const double distalInertia = bar.distalMass * l2 * l2 / 12.0;
    const Vec2<S> gravity(S(0.0), S(g));
    Vec2<S> fTheta(S(0.0), S(0.0));
    s.fX = S(bar.endEffectorMass) * Vec2<S>(xdd + gravity);
    for (int i = 0; i < 2; ++i) {
        LegSweep<S>& leg = s.legs[static_cast<std::size_t>(i)];
        leg.motion = legMotion<S>(bar, i, x, xd, xdd);
        const LegMotion<S>& m = leg.motion;
        const Vec2<S>& u = m.leg.u;
        leg.up = perp<S>(u);
        fTheta(i) += proximalInertia * m.thetaDdot + (bar.proximalMass * g * 0.5 * l1) * u(0);
        leg.elbowAcceleration = S(l1) * Vec2<S>(m.thetaDdot * leg.up - (m.thetaDot * m.thetaDot) * u);
        leg.force = S(bar.distalMass) * Vec2<S>(S(0.5) * Vec2<S>(leg.elbowAcceleration + xdd) + gravity);
        leg.relative = xdd - leg.elbowAcceleration;
        leg.moment = distalInertia * cross2<S>(m.leg.e, leg.relative) / (l2 * l2);
        fTheta(i) += S(0.5 * l1) * leg.force.dot(leg.up) - leg.moment * (l1 / (l2 * l2)) * m.leg.e.dot(u);
        s.fX += S(0.5) * leg.force + (leg.moment / S(l2 * l2)) * Vec2<S>(-m.leg.e(1), m.leg.e(0));
    }
    const Vec2<S>& e0 = s.legs[0].motion.leg.e;
    const Vec2<S>& e1 = s.legs[1].motion.leg.e;
    s.across = cross2<S>(e0, e1);
    s.crossing[0] = cross2<S>(s.fX, e1);
    s.crossing[1] = cross2<S>(e0, s.fX);
    s.tau = Vec2<S>(fTheta(0) + s.legs[0].motion.s * s.crossing[0] / s.across, fTheta(1) + s.legs[1].motion.s * s.crossing[1] / s.across);
}

/// The reverse sweep: the gradient of c^T tau over y = (x, xd, xdd). perp(a) . b = a x b, and the
/// derivative of perp(a) . b over a is -perp(b): the two identities every step below uses.
template <class S>
Eigen::Matrix<S, 6, 1> reverseSweep(const FiveBar& bar, const Vec2<S>& xd, const Vec2<S>& xdd, const Sweep<S>& s, const Vec2<S>& c)
{
    const double l1 = bar.proximalLength, l2 = bar.distalLength, g = bar.gravity;
    const double proximalInertia = bar.proximalMass * l1 * l1 / 3.0 + bar.rotorInertia;
    const double distalInertia = bar.distalMass * l2 * l2 / 12.0;
    const double l22 = l2 * l2;
    Vec2<S> xb = Vec2<S>::Zero(), xdb = Vec2<S>::Zero(), xddb = Vec2<S>::Zero();
    std::array<Vec2<S>, 2> eb = {Vec2<S>::Zero(), Vec2<S>::Zero()};
    S sb[2];

    // tau_i = F_theta_i + s_i crossing_i / across, crossing = (fX x e_2, e_1 x fX).
    const Vec2<S>& e0 = s.legs[0].motion.leg.e;
    const Vec2<S>& e1 = s.legs[1].motion.leg.e;
    const S b0 = c(0) * s.legs[0].motion.s / s.across, b1 = c(1) * s.legs[1].motion.s / s.across;
    const Vec2<S> fXb = b0 * Vec2<S>(-perp<S>(e1)) + b1 * perp<S>(e0);
    sb[0] = c(0) * s.crossing[0] / s.across;
    sb[1] = c(1) * s.crossing[1] / s.across;
    const S acrossb = -(b0 * s.crossing[0] + b1 * s.crossing[1]) / s.across;
    eb[1] += b0 * perp<S>(s.fX) + acrossb * perp<S>(e0);
    eb[0] -= b1 * perp<S>(s.fX) + acrossb * perp<S>(e1);
    // fX = m_p (xdd + g) + sum_i (force_i / 2 + moment_i / l2^2 perp(e_i)).
    xddb += S(bar.endEffectorMass) * fXb;

    for (int i = 0; i < 2; ++i) {
        const LegSweep<S>& leg = s.legs[static_cast<std::size_t>(i)];
        const LegMotion<S>& m = leg.motion;
        const Vec2<S>& u = m.leg.u;
        const Vec2<S>& e = m.leg.e;
        Vec2<S>& ebi = eb[static_cast<std::size_t>(i)];
        Vec2<S> forceb = S(0.5) * fXb;
        S momentb = fXb.dot(perp<S>(e)) / S(l22);
        ebi -= (leg.moment / S(l22)) * perp<S>(fXb);
        // F_theta_i = J_p thetaDdot + (m1 g l1 / 2) u_x + (l1 / 2) force . up - moment (l1 / l2^2) e . u.
        S thetaDdotb = c(i) * proximalInertia;
        Vec2<S> ub(c(i) * (bar.proximalMass * g * 0.5 * l1), S(0.0));
        forceb += (c(i) * (0.5 * l1)) * leg.up;
        Vec2<S> upb = (c(i) * (0.5 * l1)) * leg.force;
        const S eu = e.dot(u);
        momentb -= c(i) * (l1 / l22) * eu;
        ebi -= (c(i) * leg.moment * (l1 / l22)) * u;
        ub -= (c(i) * leg.moment * (l1 / l22)) * e;
        // moment = J_d (e x relative) / l2^2, relative = xdd - elbowAcceleration.
        const S mb = momentb * (distalInertia / l22);
        ebi -= mb * perp<S>(leg.relative);
        const Vec2<S> relativeb = mb * perp<S>(e);
        xddb += relativeb;
        Vec2<S> elbowb = -relativeb;
        // force = m2 ((elbowAcceleration + xdd) / 2 + g).
        elbowb += (0.5 * bar.distalMass) * forceb;
        xddb += (0.5 * bar.distalMass) * forceb;
        // elbowAcceleration = l1 (thetaDdot up - thetaDot^2 u).
        thetaDdotb += l1 * elbowb.dot(leg.up);
        upb += (l1 * m.thetaDdot) * elbowb;
        S thetaDotb = -2.0 * l1 * m.thetaDot * elbowb.dot(u);
        ub -= (l1 * m.thetaDot * m.thetaDot) * elbowb;
        // thetaDdot = (e . xdd + |w|^2 + l1 thetaDot^2 e . u) / s.
        const S numb = thetaDdotb / m.s;
        S sbi = sb[i] - thetaDdotb * m.thetaDdot / m.s;
        ebi += numb * Vec2<S>(xdd + (l1 * m.thetaDot * m.thetaDot) * u);
        xddb += numb * e;
        const Vec2<S> wb = (2.0 * numb) * m.w;
        thetaDotb += numb * (2.0 * l1 * m.thetaDot * eu);
        ub += (numb * l1 * m.thetaDot * m.thetaDot) * e;
        // w = xd - l1 thetaDot up.
        xdb += wb;
        thetaDotb -= l1 * wb.dot(leg.up);
        upb -= (l1 * m.thetaDot) * wb;
        // thetaDot = e . xd / s.
        ebi += (thetaDotb / m.s) * xd;
        xdb += (thetaDotb / m.s) * e;
        sbi -= thetaDotb * m.thetaDot / m.s;
        // s = l1 e . up; up = perp(u).
        ebi += (sbi * l1) * leg.up;
        upb += (sbi * l1) * e;
        ub -= perp<S>(upb);
        // e = d - toElbow, u = toElbow / l1, toElbow = k d + sigma m perp(d) (FiveBar.h).
        Vec2<S> db = ebi;
        const Vec2<S> tb = -ebi + ub / S(l1);
        const double sigma = bar.elbows[static_cast<std::size_t>(i)];
        const FiveBarLeg<S>& geometry = m.leg;
        S kb = tb.dot(geometry.d);
        db += geometry.k * tb;
        const S mbar = sigma * tb.dot(perp<S>(geometry.d));
        db -= (sigma * geometry.m) * perp<S>(tb);
        // m = sqrt(l1^2 / rho2 - k^2); k = (l1^2 - l2^2 + rho2) / (2 rho2); rho2 = |d|^2; d = x - A_i.
        const S radicandb = mbar / (2.0 * geometry.m);
        S rho2b = -radicandb * (l1 * l1) / (geometry.rho2 * geometry.rho2);
        kb -= 2.0 * radicandb * geometry.k;
        rho2b -= kb * (l1 * l1 - l22) / (2.0 * geometry.rho2 * geometry.rho2);
        db += (2.0 * rho2b) * geometry.d;
        xb += db;
    }
    Eigen::Matrix<S, 6, 1> grad;
    grad << xb, xdb, xddb;
    return grad;
}
}  // namespace

void fiveBarForceDerivatives(const FiveBar& bar, const Eigen::Vector2d& x, const Eigen::Vector2d& xd, const Eigen::Vector2d& xdd,
                             const Eigen::Vector2d* weights, FiveBarForceDerivatives& out)
{
    Sweep<double> s;
    forwardSweep<double>(bar, x, xd, xdd, s);
    out.tau = s.tau;
    for (int k = 0; k < 2; ++k) out.jacobian.row(k) = reverseSweep<double>(bar, xd, xdd, s, Eigen::Vector2d::Unit(k)).transpose();
    if (!weights) return;
    // The weighted Hessian: the gradient's sweeps on forward-mode scalars over (x, xd).
    using Ad = Eigen::AutoDiffScalar<Eigen::Vector4d>;
    Vec2<Ad> xa, xda, xdda, ca;
    for (int i = 0; i < 2; ++i) {
        xa(i) = Ad(x(i), 4, i);
        xda(i) = Ad(xd(i), 4, 2 + i);
        xdda(i) = Ad(xdd(i), Eigen::Vector4d::Zero());
        ca(i) = Ad((*weights)(i), Eigen::Vector4d::Zero());
    }
    Sweep<Ad> sa;
    forwardSweep<Ad>(bar, xa, xda, xdda, sa);
    out.weightedHessian = affineAccelerationHessian<Ad, 2>(reverseSweep<Ad>(bar, xda, xdda, sa, ca));
}

}  // namespace variplan
