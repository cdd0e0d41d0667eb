#include "planning/PlanarPkmPlanningRobot.h"

#include "dynamics/PlanarPkmDynamicsT.h"
#include "dynamics/PlanarPkmForceDerivatives.h"
#include "model/GenericLinearSolve.h"
#include "planning/NestedAutoDiff.h"

#include <limits>

namespace variplan {

namespace {
/// Geometry terms that depend on the EE's x only: s_i, a_i = ds_i/dx, da_i/dx, dx_i.
struct Geometry {
    Eigen::Vector2d s, a, da, dx;
};
Geometry geometry(const PlanarPkm& pkm, double x)
{
    const auto t = planar_pkm_detail::legTerms<double>(pkm, Eigen::Vector2d(x, 0.0));
    return {t.s, t.a, t.da, legOffsets(pkm, {x, 0.0})};
}

/// costWeight varpi(x) + lambda^T m(x) on a generic scalar (for the nested-AD Hessian).
/// The paper's type-2 measure squared, ((|x| + r - R) / L)^2 (|x| by the sign of the plain value:
/// the row is never near its bound at x = 0, where |x| has no derivative).
template <class S>
S paperType2Squared(const PlanarPkm& pkm, const S& x)
{
    const S ax = plainValue(x) >= 0.0 ? x : S(-x);
    const S m = (ax + S(pkm.platformHalfWidth - pkm.baseHalfWidth)) / S(pkm.legLength);
    return m * m;
}

template <class S>
S positionTerms(const PlanarPkm& pkm, double type1, double type2, Type2Condition condition, const planar_pkm_detail::Vec2<S>& pos,
                double costWeight, const Eigen::VectorXd& lambda)
{
    const auto t = planar_pkm_detail::legTerms<S>(pkm, pos);
    const double L = pkm.legLength;
    S value(0.0);
    if (costWeight != 0.0) {
        const S d = t.a(0) - t.a(1);
        value += costWeight / (d * d);
    }
    Eigen::Index r = 0;
    if (type1 > 0)
        for (int i = 0; i < 2; ++i) value += lambda[r++] * t.s(i) / L;
    if (type2 > 0 && condition == Type2Condition::LegVertical) value += lambda[r++] * paperType2Squared(pkm, pos(0));
    else if (type2 > 0) {
        const double off = pkm.platformHalfWidth - pkm.baseHalfWidth;
        const S q = (pos(0) + off) * t.s(1) - (pos(0) - off) * t.s(0);
        value += lambda[r++] * q * q / (L * L * L * L);
    }
    return value;
}
}  // namespace

PlanarPkmPlanningRobot::PlanarPkmPlanningRobot(PlanarPkm pkm, double type1Margin, double type2Margin, Type2Condition condition)
    : pkm_(std::move(pkm)), type1Margin_(type1Margin), type2Margin_(type2Margin), condition_(condition)
{
}

void PlanarPkmPlanningRobot::coordinateBounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const
{
    const WorkspaceBox& b = pkm_.workspace;
    lo = Eigen::Vector2d(b.xMin, b.yMin);
    hi = Eigen::Vector2d(b.xMax, b.yMax);
}

void PlanarPkmPlanningRobot::forceLimits(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const
{
    lo = Eigen::Vector2d(pkm_.forceMin[0], pkm_.forceMin[1]);
    hi = Eigen::Vector2d(pkm_.forceMax[0], pkm_.forceMax[1]);
}

Eigen::VectorXd PlanarPkmPlanningRobot::forces(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const
{
    return planar_pkm_detail::actuatorForces<double>(pkm_, Eigen::Vector2d(q), Eigen::Vector2d(qd), Eigen::Vector2d(qdd));
}

void PlanarPkmPlanningRobot::forcesInto(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, Eigen::VectorXd& tau) const
{
    tau = planar_pkm_detail::actuatorForces<double>(pkm_, Eigen::Vector2d(q), Eigen::Vector2d(qd), Eigen::Vector2d(qdd));
}

void PlanarPkmPlanningRobot::forceDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                        const Eigen::VectorXd* weights, Eigen::VectorXd& tau, Eigen::MatrixXd& jac,
                                        Eigen::MatrixXd* weightedHessian) const
{
    // Closed form (dynamics/PlanarPkmForceDerivatives): 40-50x faster than the nested AD of PlanarPkmDynamicsT.h,
    // which the tests keep as its oracle.
    const bool withHessian = weightedHessian && weights;
    const Eigen::Vector2d c = withHessian ? Eigen::Vector2d(*weights) : Eigen::Vector2d::Zero();
    PlanarPkmForceDerivatives d;
    planarPkmForceDerivatives(pkm_, Eigen::Vector2d(q), Eigen::Vector2d(qd), Eigen::Vector2d(qdd), withHessian ? &c : nullptr, d);
    tau = d.tau;
    jac = d.jacobian;
    if (withHessian) *weightedHessian = d.weightedHessian;
}

int PlanarPkmPlanningRobot::marginCount() const { return (type1Margin_ > 0 ? 2 : 0) + (type2Margin_ > 0 ? 1 : 0); }

Eigen::VectorXd PlanarPkmPlanningRobot::marginLowerBounds() const
{
    Eigen::VectorXd lo(marginCount());
    Eigen::Index r = 0;
    if (type1Margin_ > 0) lo[r++] = type1Margin_, lo[r++] = type1Margin_;
    if (type2Margin_ > 0) lo[r++] = type2Margin_ * type2Margin_;
    return lo;
}

void PlanarPkmPlanningRobot::margins(const Eigen::VectorXd& q, Eigen::VectorXd& values, Eigen::MatrixXd& jac) const
{
    values.resize(marginCount());
    jac = Eigen::MatrixXd::Zero(marginCount(), 2);  // the margins depend on x only
    if (marginCount() == 0) return;
    const double L = pkm_.legLength;
    const Geometry g = geometry(pkm_, q[0]);
    Eigen::Index r = 0;
    if (type1Margin_ > 0)
        for (int i = 0; i < 2; ++i, ++r) {
            values[r] = g.s[i] / L;
            jac(r, 0) = g.a[i] / L;
        }
    if (type2Margin_ > 0 && condition_ == Type2Condition::LegVertical) {
        Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>> x(q[0], 1, 0);
        const auto m = paperType2Squared(pkm_, x);
        values[r] = m.value();
        jac(r, 0) = m.derivatives()[0];
    } else if (type2Margin_ > 0) {
        const double m = g.dx[0] * g.s[1] - g.dx[1] * g.s[0];
        const double dm = g.s[1] + g.dx[0] * g.a[1] - g.s[0] - g.dx[1] * g.a[0];
        values[r] = m * m / (L * L * L * L);
        jac(r, 0) = 2 * m * dm / (L * L * L * L);
    }
}

double PlanarPkmPlanningRobot::singularityCost(const Eigen::VectorXd& q, Eigen::VectorXd* gradient) const
{
    // varpi = 1 / det(Jinv)^2 = 1 / (a1 - a2)^2.
    const Geometry g = geometry(pkm_, q[0]);
    const double d = g.a[0] - g.a[1];
    if (gradient) *gradient = Eigen::Vector2d(-2.0 * (g.da[0] - g.da[1]) / (d * d * d), 0.0);
    return 1.0 / (d * d);
}

Eigen::MatrixXd PlanarPkmPlanningRobot::positionHessian(const Eigen::VectorXd& q, double costWeight,
                                                  const Eigen::VectorXd& marginLambda) const
{
    if (costWeight == 0.0 && marginLambda.size() == 0) return Eigen::MatrixXd::Zero(2, 2);
    return nestedHessian<2>(Eigen::Vector2d(q), [&](const auto& x) {
        return positionTerms(pkm_, type1Margin_, type2Margin_, condition_, x, costWeight, marginLambda);
    });
}

Eigen::VectorXd PlanarPkmPlanningRobot::actuatorVelocities(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const
{
    return planarPkmInverseJacobian(pkm_, Point2(q[0], q[1])) * qd;
}

}  // namespace variplan
