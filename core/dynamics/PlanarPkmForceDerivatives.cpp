#include "dynamics/PlanarPkmForceDerivatives.h"

#include "dynamics/PlanarPkmDynamicsT.h"

#include <cmath>

namespace variplan {

namespace {
/// A function of the EE's x with its first and second derivatives at the current x: the product
/// and quotient rules are all the closed form needs.
struct XJet {
    double v = 0.0, d = 0.0, dd = 0.0;
};
XJet operator+(XJet a, XJet b) { return {a.v + b.v, a.d + b.d, a.dd + b.dd}; }
XJet operator-(XJet a, XJet b) { return {a.v - b.v, a.d - b.d, a.dd - b.dd}; }
XJet operator*(double s, XJet a) { return {s * a.v, s * a.d, s * a.dd}; }
XJet operator*(XJet a, XJet b) { return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + 2.0 * a.d * b.d + a.v * b.dd}; }
XJet constant(double c) { return {c, 0.0, 0.0}; }
XJet reciprocal(XJet a)
{
    const double r = 1.0 / a.v;
    return {r, -a.d * r * r, 2.0 * a.d * a.d * r * r * r - a.dd * r * r};
}

/// One leg's a(x) = -dx / s and its derivatives up to the third (the Coriolis terms hold a').
struct LegJets {
    XJet a;       ///< a, a', a''
    XJet aPrime;  ///< a', a'', a'''
};
LegJets legJets(double dx, double l2)
{
    const double s = std::sqrt(l2 - dx * dx);
    const double s2 = s * s, s4 = s2 * s2;
    const double a = -dx / s;
    const double a1 = -l2 / (s2 * s);
    const double a2 = 3.0 * l2 * a / s4;
    const double a3 = 3.0 * l2 * (a1 / s4 - 4.0 * a * a / (s4 * s));
    return {{a, a1, a2}, {a1, a2, a3}};
}

/// Slider force of the dissipative terms at slider speed l, with its first and second derivatives.
struct Dissipation {
    double f = 0.0, df = 0.0, d2f = 0.0;
};
Dissipation dissipation(const PlanarPkm& pkm, double l)
{
    Dissipation out;
    const double linear = (pkm.actuator.enabled ? pkm.actuator.reflectedDamping() : 0.0) +
                          (pkm.friction.enabled ? pkm.friction.viscous : 0.0);
    out.f = linear * l;
    out.df = linear;
    if (pkm.friction.enabled) {
        const double sm = pkm.friction.smoothing, c = pkm.friction.coulomb;
        const double t = std::tanh(l / sm), sech2 = 1.0 - t * t;
        out.f += c * t;
        out.df += c * sech2 / sm;
        out.d2f = -2.0 * c * t * sech2 / (sm * sm);
    }
    return out;
}
}  // namespace

void planarPkmForceDerivatives(const PlanarPkm& pkm, const Eigen::Vector2d& position, const Eigen::Vector2d& rate,
                         const Eigen::Vector2d& acceleration, const Eigen::Vector2d* weights, PlanarPkmForceDerivatives& out)
{
    const double x = position.x(), xd = rate.x(), yd = rate.y(), xdd = acceleration.x(), ydd = acceleration.y();
    const double offset = pkm.platformHalfWidth - pkm.baseHalfWidth, l2 = pkm.legLength * pkm.legLength;
    const LegJets leg[2] = {legJets(x + offset, l2), legJets(x - offset, l2)};

    // Mass matrix entries and the Coriolis and gravity coefficients as functions of x (PlanarPkmDynamicsT.h).
    const double ms = planar_pkm_detail::effectiveSliderMass(pkm), ml = pkm.legMass, mp = pkm.endEffectorMass;
    const double k1 = ms + ml / 3.0, k2 = ms + ml / 2.0;
    XJet m00 = constant(mp + 2.0 * ml / 3.0), m00Prime, m01, m01Prime, sumA;
    for (const LegJets& l : leg) {
        m00 = m00 + k1 * (l.a * l.a);
        m00Prime = m00Prime + (2.0 * k1) * (l.a * l.aPrime);
        m01 = m01 + k2 * l.a;
        m01Prime = m01Prime + k2 * l.aPrime;
        sumA = sumA + l.a;
    }
    const XJet m11 = constant(mp + 2.0 * (ms + ml));
    const XJet gravityX = (pkm.gravity * (pkm.sliderMass + 0.5 * pkm.legMass)) * sumA;
    const XJet gravityY = constant(pkm.gravity * (mp + 2.0 * pkm.sliderMass + 2.0 * pkm.legMass));
    // cart = M pdd + N + G, cart_j = A_j xdd + B_j ydd + C_j xd^2 + D_j.
    const XJet A[2] = {m00, m01}, B[2] = {m01, m11}, C[2] = {0.5 * m00Prime, m01Prime}, D[2] = {gravityX, gravityY};
    // tau_rigid = Jinv^-T cart: tau_0 = (cart_0 - a_1 cart_1) / det, tau_1 = (a_0 cart_1 - cart_0) / det.
    const XJet inv = reciprocal(leg[0].a - leg[1].a);
    const XJet alpha[2] = {inv, constant(0.0) - inv}, beta[2] = {constant(0.0) - leg[1].a * inv, leg[0].a * inv};

    out.jacobian.setZero();
    const bool hessian = weights != nullptr;
    if (hessian) out.weightedHessian.setZero();
    auto& H = out.weightedHessian;
    enum { X = 0, XD = 2, YD = 3, XDD = 4, YDD = 5 };  // column of each variable (y = 1 appears nowhere)
    for (int i = 0; i < 2; ++i) {
        const XJet P = alpha[i] * A[0] + beta[i] * A[1], Q = alpha[i] * B[0] + beta[i] * B[1];
        const XJet R = alpha[i] * C[0] + beta[i] * C[1], T = alpha[i] * D[0] + beta[i] * D[1];
        // Slider speed l = a x' + y' and its derivatives: dl/dx = a' xd, d2l/dx2 = a'' xd, d2l/dx dxd = a'.
        const XJet& a = leg[i].a;
        const double l = a.v * xd + yd, lx = a.d * xd;
        const Dissipation f = dissipation(pkm, l);
        out.tau[i] = P.v * xdd + Q.v * ydd + R.v * xd * xd + T.v + f.f;
        out.jacobian(i, X) = P.d * xdd + Q.d * ydd + R.d * xd * xd + T.d + f.df * lx;
        out.jacobian(i, XD) = 2.0 * R.v * xd + f.df * a.v;
        out.jacobian(i, YD) = f.df;
        out.jacobian(i, XDD) = P.v;
        out.jacobian(i, YDD) = Q.v;
        if (!hessian) continue;
        const double c = (*weights)[i];
        H(X, X) += c * (P.dd * xdd + Q.dd * ydd + R.dd * xd * xd + T.dd + f.d2f * lx * lx + f.df * a.dd * xd);
        H(X, XD) += c * (2.0 * R.d * xd + f.d2f * lx * a.v + f.df * a.d);
        H(X, YD) += c * f.d2f * lx;
        H(XD, XD) += c * (2.0 * R.v + f.d2f * a.v * a.v);
        H(XD, YD) += c * f.d2f * a.v;
        H(YD, YD) += c * f.d2f;
        H(X, XDD) += c * P.d;
        H(X, YDD) += c * Q.d;
    }
    if (!hessian) return;
    for (int r = 0; r < 6; ++r)
        for (int col = r + 1; col < 6; ++col) H(col, r) = H(r, col);
}

}  // namespace variplan
