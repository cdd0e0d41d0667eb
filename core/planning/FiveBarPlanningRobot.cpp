#include "planning/FiveBarPlanningRobot.h"

#include "dynamics/FiveBarDynamicsT.h"
#include "dynamics/FiveBarForceDerivatives.h"
#include "planning/NestedAutoDiff.h"

namespace variplan {

namespace {
using Ad2 = Eigen::AutoDiffScalar<Eigen::Vector2d>;

/// The margin rows on a generic scalar: each leg's link sine, then the type-2 sine.
template <class S>
void marginRows(const FiveBar& bar, bool type1, bool type2, const Eigen::Matrix<S, 2, 1>& x, S* out)
{
    const FiveBarLeg<S> a = fiveBarLeg<S>(bar, 0, x), b = fiveBarLeg<S>(bar, 1, x);
    int r = 0;
    if (type1) out[r++] = a.linkSine, out[r++] = b.linkSine;
    if (type2) out[r++] = (bar.assembly / (bar.distalLength * bar.distalLength)) * cross2<S>(a.e, b.e);
}

template <class S>
S type2Sine(const FiveBar& bar, const Eigen::Matrix<S, 2, 1>& x)
{
    S rows[1];
    marginRows<S>(bar, false, true, x, rows);
    return rows[0];
}
}  // namespace

FiveBarPlanningRobot::FiveBarPlanningRobot(FiveBar bar, double type1Margin, double type2Margin)
    : bar_(std::move(bar)), type1Margin_(type1Margin), type2Margin_(type2Margin)
{
}

void FiveBarPlanningRobot::coordinateBounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const
{
    lo = Eigen::Vector2d(bar_.xMin, bar_.yMin);
    hi = Eigen::Vector2d(bar_.xMax, bar_.yMax);
}

void FiveBarPlanningRobot::forceLimits(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const
{
    lo = bar_.torqueMin;
    hi = bar_.torqueMax;
}

Eigen::VectorXd FiveBarPlanningRobot::forces(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const
{
    return five_bar_detail::actuatorTorques<double>(bar_, Eigen::Vector2d(q), Eigen::Vector2d(qd), Eigen::Vector2d(qdd));
}

void FiveBarPlanningRobot::forceDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                            const Eigen::VectorXd* weights, Eigen::VectorXd& tau, Eigen::MatrixXd& jac,
                                            Eigen::MatrixXd* weightedHessian) const
{
    // Reverse sweeps by hand, the Hessian by forward AD over them (dynamics/FiveBarForceDerivatives.h).
    const bool withHessian = weightedHessian && weights;
    const Eigen::Vector2d c = withHessian ? Eigen::Vector2d(*weights) : Eigen::Vector2d::Zero();
    FiveBarForceDerivatives d;
    fiveBarForceDerivatives(bar_, q, qd, qdd, withHessian ? &c : nullptr, d);
    tau = d.tau;
    jac = d.jacobian;
    if (withHessian) *weightedHessian = d.weightedHessian;
}

Eigen::VectorXd FiveBarPlanningRobot::actuatorVelocities(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const
{
    return five_bar_detail::jointRates<double>(bar_, Eigen::Vector2d(q), Eigen::Vector2d(qd));
}

Eigen::VectorXd FiveBarPlanningRobot::marginLowerBounds() const
{
    Eigen::VectorXd lo(marginCount());
    Eigen::Index r = 0;
    if (type1Margin_ > 0) lo[r++] = type1Margin_, lo[r++] = type1Margin_;
    if (type2Margin_ > 0) lo[r++] = type2Margin_;
    return lo;
}

void FiveBarPlanningRobot::margins(const Eigen::VectorXd& q, Eigen::VectorXd& values, Eigen::MatrixXd& jac) const
{
    values.resize(marginCount());
    jac.resize(marginCount(), 2);
    if (marginCount() == 0) return;
    const Eigen::Matrix<Ad2, 2, 1> x(Ad2(q[0], 2, 0), Ad2(q[1], 2, 1));
    Ad2 rows[3];
    marginRows<Ad2>(bar_, type1Margin_ > 0, type2Margin_ > 0, x, rows);
    for (int r = 0; r < marginCount(); ++r) {
        values[r] = rows[r].value();
        jac.row(r) = rows[r].derivatives().transpose();
    }
}

double FiveBarPlanningRobot::singularityCost(const Eigen::VectorXd& q, Eigen::VectorXd* gradient) const
{
    const Eigen::Matrix<Ad2, 2, 1> x(Ad2(q[0], 2, 0), Ad2(q[1], 2, 1));
    const Ad2 sine = type2Sine<Ad2>(bar_, x);
    const Ad2 cost = 1.0 / (sine * sine);
    if (gradient) *gradient = cost.derivatives();
    return cost.value();
}

Eigen::MatrixXd FiveBarPlanningRobot::positionHessian(const Eigen::VectorXd& q, double costWeight, const Eigen::VectorXd& marginLambda) const
{
    if (costWeight == 0.0 && marginLambda.size() == 0) return Eigen::MatrixXd::Zero(2, 2);
    return nestedHessian<2>(Eigen::Vector2d(q), [&](const auto& x) {
        using S = typename std::decay_t<decltype(x)>::Scalar;
        S value(0.0);
        if (costWeight != 0.0) {
            const S sine = type2Sine<S>(bar_, x);
            value += costWeight / (sine * sine);
        }
        if (marginLambda.size() > 0) {
            S rows[3];
            marginRows<S>(bar_, type1Margin_ > 0, type2Margin_ > 0, x, rows);
            for (Eigen::Index r = 0; r < marginLambda.size(); ++r) value += marginLambda[r] * rows[r];
        }
        return value;
    });
}

}  // namespace variplan
