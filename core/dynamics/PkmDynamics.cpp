#include "dynamics/PkmDynamics.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>

namespace variplan {

namespace {
struct LegTerms {
    Eigen::Vector2d a;   ///< a_i = ds_i/dx
    Eigen::Vector2d da;  ///< da_i/dx
    Eigen::Vector2d s;   ///< s_i
};
LegTerms legTerms(const PlanarPkm& pkm, const Point2& x)
{
    const Eigen::Vector2d dx = legOffsets(pkm, x);
    const double l2 = pkm.legLength * pkm.legLength;
    LegTerms t;
    for (int i = 0; i < 2; ++i) {
        t.s[i] = std::sqrt(std::max(0.0, l2 - dx[i] * dx[i]));
        t.a[i] = -dx[i] / t.s[i];
        t.da[i] = -l2 / (t.s[i] * t.s[i] * t.s[i]);
    }
    return t;
}
double sliderMass(const PlanarPkm& pkm)
{
    return pkm.sliderMass + (pkm.actuator.enabled ? pkm.actuator.reflectedMass() : 0.0);
}
}  // namespace

Eigen::Matrix2d pkmMassMatrix(const PlanarPkm& pkm, const Point2& x)
{
    const LegTerms t = legTerms(pkm, x);
    const double ms = sliderMass(pkm), ml = pkm.legMass;
    Eigen::Matrix2d m = pkm.endEffectorMass * Eigen::Matrix2d::Identity();
    for (int i = 0; i < 2; ++i) {
        const Eigen::Vector2d u(t.a[i], 1.0);
        Eigen::Matrix2d eyU = Eigen::Matrix2d::Zero();  // sym(e_y u^T)
        eyU(0, 1) = eyU(1, 0) = 0.5 * t.a[i];
        eyU(1, 1) = 1.0;
        m += ms * u * u.transpose() + ml / 3.0 * (Eigen::Matrix2d::Identity() + eyU + u * u.transpose());
    }
    return m;
}

Eigen::Matrix2d pkmMassMatrixDerivative(const PlanarPkm& pkm, const Point2& x)
{
    const LegTerms t = legTerms(pkm, x);
    const double ms = sliderMass(pkm), ml = pkm.legMass;
    Eigen::Matrix2d dm = Eigen::Matrix2d::Zero();
    for (int i = 0; i < 2; ++i) {
        const Eigen::Vector2d u(t.a[i], 1.0), du(t.da[i], 0.0);
        const Eigen::Matrix2d uu = du * u.transpose() + u * du.transpose();
        Eigen::Matrix2d eyU = Eigen::Matrix2d::Zero();
        eyU(0, 1) = eyU(1, 0) = 0.5 * t.da[i];
        dm += (ms + ml / 3.0) * uu + ml / 3.0 * eyU;
    }
    return dm;
}

Eigen::Vector2d pkmCoriolis(const PlanarPkm& pkm, const Point2& x, const Eigen::Vector2d& xd)
{
    // N = Mdot xd - 1/2 d(xd^T M xd)/dx, with Mdot = dM/dx * xdot and no y dependence.
    const Eigen::Matrix2d dm = pkmMassMatrixDerivative(pkm, x);
    Eigen::Vector2d n = xd.x() * (dm * xd);
    n.x() -= 0.5 * xd.dot(dm * xd);
    return n;
}

Eigen::Vector2d pkmGravity(const PlanarPkm& pkm, const Point2& x)
{
    const LegTerms t = legTerms(pkm, x);
    const double g = pkm.gravity;
    return {g * (pkm.sliderMass + 0.5 * pkm.legMass) * (t.a[0] + t.a[1]),
            g * (pkm.endEffectorMass + 2.0 * pkm.sliderMass + 2.0 * pkm.legMass)};
}

CartesianDynamics pkmDynamics(const PlanarPkm& pkm, const Point2& x, const Eigen::Vector2d& xd)
{
    return {pkmMassMatrix(pkm, x), pkmCoriolis(pkm, x, xd), pkmGravity(pkm, x)};
}

double pkmKineticEnergy(const PlanarPkm& pkm, const Point2& x, const Eigen::Vector2d& xd)
{
    return 0.5 * xd.dot(pkmMassMatrix(pkm, x) * xd);
}

double pkmPotentialEnergy(const PlanarPkm& pkm, const Point2& x)
{
    const LegTerms t = legTerms(pkm, x);
    double v = pkm.endEffectorMass * x.y();
    for (int i = 0; i < 2; ++i) {
        const double yi = x.y() + t.s[i];
        v += pkm.sliderMass * yi + pkm.legMass * 0.5 * (x.y() + yi);
    }
    return pkm.gravity * v;
}

Eigen::Vector2d pkmDissipativeForces(const PlanarPkm& pkm, const Eigen::Vector2d& ldot)
{
    Eigen::Vector2d f = Eigen::Vector2d::Zero();
    if (pkm.actuator.enabled) f += pkm.actuator.reflectedDamping() * ldot;
    if (pkm.friction.enabled)
        for (int i = 0; i < 2; ++i)
            f[i] += pkm.friction.viscous * ldot[i] + pkm.friction.coulomb * std::tanh(ldot[i] / pkm.friction.smoothing);
    return f;
}

Eigen::Vector2d pkmActuatorForces(const PlanarPkm& pkm, const Point2& x, const Eigen::Vector2d& xd,
                                  const Eigen::Vector2d& xdd)
{
    const CartesianDynamics d = pkmDynamics(pkm, x, xd);
    const Eigen::Matrix2d jinv = pkmInverseJacobian(pkm, x);
    // Virtual work: the Cartesian force is Jinv^T tau, so tau = Jinv^-T (M xdd + N + G) + f.
    const Eigen::Vector2d cartesian = d.M * xdd + d.N + d.G;
    return jinv.transpose().partialPivLu().solve(cartesian) + pkmDissipativeForces(pkm, jinv * xd);
}

Eigen::Vector2d pkmAcceleration(const PlanarPkm& pkm, const Point2& x, const Eigen::Vector2d& xd,
                                const Eigen::Vector2d& tau)
{
    const CartesianDynamics d = pkmDynamics(pkm, x, xd);
    const Eigen::Matrix2d jinv = pkmInverseJacobian(pkm, x);
    const Eigen::Vector2d net = jinv.transpose() * (tau - pkmDissipativeForces(pkm, jinv * xd)) - d.N - d.G;
    return d.M.ldlt().solve(net);
}

}  // namespace variplan
