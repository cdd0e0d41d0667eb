#pragma once
// The PKM's dynamic model written once on a generic scalar type S: double for evaluation,
// Eigen::AutoDiffScalar for the planner's exact derivatives. PlanarPkmDynamics.h documents the derivation.

#include "model/PlanarPkm.h"
#include "model/StableMath.h"

#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <numbers>

namespace variplan::planar_pkm_detail {

template <class S>
using Vec2 = Eigen::Matrix<S, 2, 1>;
template <class S>
using Mat2 = Eigen::Matrix<S, 2, 2>;

/// Per-leg terms at the EE position: s_i, a_i = ds_i/dx, da_i/dx.
template <class S>
struct LegTerms {
    Vec2<S> s, a, da;
};

template <class S>
LegTerms<S> legTerms(const PlanarPkm& pkm, const Vec2<S>& x)
{
    const double d = pkm.platformHalfWidth - pkm.baseHalfWidth;
    const double l2 = pkm.legLength * pkm.legLength;
    LegTerms<S> t;
    for (int i = 0; i < 2; ++i) {
        const S dx = x(0) + (i == 0 ? d : -d);
        t.s(i) = stableSqrt(S(l2) - dx * dx);
        t.a(i) = -dx / t.s(i);
        t.da(i) = S(-l2) / (t.s(i) * t.s(i) * t.s(i));
    }
    return t;
}

inline double effectiveSliderMass(const PlanarPkm& pkm)
{
    return pkm.sliderMass + (pkm.actuator.enabled ? pkm.actuator.reflectedMass() : 0.0);
}

template <class S>
Mat2<S> massMatrix(const PlanarPkm& pkm, const LegTerms<S>& t)
{
    const double ms = effectiveSliderMass(pkm), ml = pkm.legMass;
    Mat2<S> m = Mat2<S>::Identity() * S(pkm.endEffectorMass);
    for (int i = 0; i < 2; ++i) {
        const S a = t.a(i);
        // ms u u^T + ml/3 (I + sym(e_y u^T) + u u^T), u = (a, 1)
        m(0, 0) += ms * a * a + ml / 3.0 * (1.0 + a * a);
        m(0, 1) += ms * a + ml / 3.0 * (0.5 * a + a);
        m(1, 1) += ms + ml / 3.0 * (1.0 + 1.0 + 1.0);
    }
    m(1, 0) = m(0, 1);
    return m;
}

template <class S>
Mat2<S> massMatrixDerivative(const PlanarPkm& pkm, const LegTerms<S>& t)
{
    const double ms = effectiveSliderMass(pkm), ml = pkm.legMass;
    Mat2<S> dm = Mat2<S>::Zero();
    for (int i = 0; i < 2; ++i) {
        const S a = t.a(i), da = t.da(i);
        dm(0, 0) += (ms + ml / 3.0) * 2.0 * a * da;
        dm(0, 1) += (ms + ml / 3.0) * da + ml / 6.0 * da;
    }
    dm(1, 0) = dm(0, 1);
    return dm;
}

template <class S>
Vec2<S> coriolis(const PlanarPkm& pkm, const LegTerms<S>& t, const Vec2<S>& xd)
{
    const Mat2<S> dm = massMatrixDerivative(pkm, t);
    Vec2<S> n = (dm * xd) * xd(0);
    n(0) -= 0.5 * xd.dot(dm * xd);
    return n;
}

template <class S>
Vec2<S> gravity(const PlanarPkm& pkm, const LegTerms<S>& t)
{
    const double g = pkm.gravity;
    return Vec2<S>(S(g * (pkm.sliderMass + 0.5 * pkm.legMass)) * (t.a(0) + t.a(1)),
                   S(g * (pkm.endEffectorMass + 2.0 * pkm.sliderMass + 2.0 * pkm.legMass)));
}

/// Rows (a_i, 1): slider velocities = Jinv xd.
template <class S>
Mat2<S> inverseJacobian(const LegTerms<S>& t)
{
    Mat2<S> j;
    j << t.a(0), S(1.0), t.a(1), S(1.0);
    return j;
}

template <class S>
Vec2<S> dissipative(const PlanarPkm& pkm, const Vec2<S>& ldot)
{
    Vec2<S> f = Vec2<S>::Zero();
    if (pkm.actuator.enabled) f += ldot * S(pkm.actuator.reflectedDamping());
    if (pkm.friction.enabled)
        for (int i = 0; i < 2; ++i)
            f(i) += pkm.friction.viscous * ldot(i) + pkm.friction.coulomb * stableTanh(ldot(i) / pkm.friction.smoothing);
    return f;
}

/// Actuator forces tau = Jinv^-T (M xdd + N + G) + f(Jinv xd), closed-form 2x2 inverse.
template <class S>
Vec2<S> actuatorForces(const PlanarPkm& pkm, const Vec2<S>& x, const Vec2<S>& xd, const Vec2<S>& xdd)
{
    const LegTerms<S> t = legTerms(pkm, x);
    const Vec2<S> cart = massMatrix(pkm, t) * xdd + coriolis(pkm, t, xd) + gravity(pkm, t);
    const Mat2<S> j = inverseJacobian(t);
    // Solve J^T tau = cart with J^T = [[a1, a2], [1, 1]].
    const S det = j(0, 0) - j(1, 0);  // a1 - a2
    const Vec2<S> tau((cart(0) - j(1, 0) * cart(1)) / det, (j(0, 0) * cart(1) - cart(0)) / det);
    return tau + dissipative(pkm, Vec2<S>(j * xd));
}

}  // namespace variplan::planar_pkm_detail
