#include "planning/GoughStewartPlanningRobot.h"

#include "dynamics/GoughStewartDynamicsT.h"
#include "model/GenericLinearSolve.h"
#include "planning/NestedAutoDiff.h"

#include <Eigen/LU>
#include <stdexcept>

namespace variplan {

namespace {
using Ad6 = Eigen::AutoDiffScalar<Vector6d>;
using Ad18 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 18, 1>>;

/// costWeight varpi + lambda^T m(q) on a generic scalar (for the nested-AD Hessian).
template <class S>
S positionTerms(const GoughStewart& h, double homeDet, bool singularityRow, const gough_stewart_detail::Vec6<S>& q, double costWeight,
                const Eigen::VectorXd& lambda)
{
    const gough_stewart_detail::Vec6<S> l = gough_stewart_detail::legLengths<S>(h, q);
    S value(0.0);
    for (int i = 0; i < 6; ++i) value += lambda[2 * i] * l(i) - lambda[2 * i + 1] * l(i);
    if (costWeight != 0.0 || singularityRow) {
        const S rel = GenericLu<S, 6>(gough_stewart_detail::inverseJacobian<S>(h, q)).determinant() / homeDet;
        if (costWeight != 0.0) value += costWeight / (rel * rel);
        if (singularityRow) value += lambda[12] * rel;
    }
    return value;
}
}  // namespace

GoughStewartPlanningRobot::GoughStewartPlanningRobot(GoughStewart hexapod, double singularityMargin)
    : hexapod_(std::move(hexapod)), singularityMargin_(singularityMargin),
      homeDeterminant_(inverseJacobian(hexapod_, hexapod_.homePose).determinant())
{
    // 0 switches the row off; a negative margin means nothing (the project's validation says the same).
    if (!(singularityMargin_ >= 0.0 && singularityMargin_ < 1.0))
        throw std::invalid_argument("planning.singularity_margin must be in [0, 1) (0: the row is off)");
}

void GoughStewartPlanningRobot::coordinateBounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const
{
    lo = hexapod_.poseMin;
    hi = hexapod_.poseMax;
}

void GoughStewartPlanningRobot::forceLimits(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const
{
    lo = hexapod_.forceMin;
    hi = hexapod_.forceMax;
}

Eigen::VectorXd GoughStewartPlanningRobot::forces(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const
{
    return gough_stewart_detail::legForces<double>(hexapod_, Vector6d(q), Vector6d(qd), Vector6d(qdd));
}

void GoughStewartPlanningRobot::forceDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                                 const Eigen::VectorXd* weights, Eigen::VectorXd& tau, Eigen::MatrixXd& jac,
                                                 Eigen::MatrixXd* weightedHessian) const
{
    gough_stewart_detail::Vec6<Ad18> pa, wa, va;
    for (int i = 0; i < 6; ++i) {
        pa(i) = Ad18(q[i], 18, i);
        wa(i) = Ad18(qd[i], 18, 6 + i);
        va(i) = Ad18(qdd[i], 18, 12 + i);
    }
    const gough_stewart_detail::Vec6<Ad18> t = gough_stewart_detail::legForces<Ad18>(hexapod_, pa, wa, va);
    tau.resize(6);
    jac.resize(6, 18);
    for (int i = 0; i < 6; ++i) {
        tau[i] = t(i).value();
        jac.row(i) = t(i).derivatives().transpose();
    }
    if (!weightedHessian || !weights) return;
    // phi = c^T tau is affine in qdd (accelerations enter linearly; friction sees only l_dot), and
    // d tau / d qdd depends on q alone: nested AD over (q, qd) only (2.4x fewer operations than over 18).
    const Vector6d c = *weights;
    *weightedHessian = accelerationAffineHessian<6>(Vector6d(q), Vector6d(qd), Vector6d(qdd), [&](const auto& pose, const auto& rate, const auto& acc) {
        using S = typename std::decay_t<decltype(pose)>::Scalar;
        const gough_stewart_detail::Vec6<S> tau = gough_stewart_detail::legForces<S>(hexapod_, pose, rate, acc);
        S sum(0.0);
        for (int i = 0; i < 6; ++i) sum += c[i] * tau(i);
        return sum;
    });
}

Eigen::VectorXd GoughStewartPlanningRobot::actuatorVelocities(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const
{
    return legLengthJacobian(hexapod_, Vector6d(q)) * Vector6d(qd);
}

Eigen::VectorXd GoughStewartPlanningRobot::marginLowerBounds() const
{
    Eigen::VectorXd lo(marginCount());
    for (int i = 0; i < 6; ++i) {
        lo[2 * i] = hexapod_.legMin;
        lo[2 * i + 1] = -hexapod_.legMax;
    }
    if (singularityMargin_ > 0) lo[12] = singularityMargin_;
    return lo;
}

void GoughStewartPlanningRobot::margins(const Eigen::VectorXd& q, Eigen::VectorXd& values, Eigen::MatrixXd& jac) const
{
    const Vector6d pose(q);
    const Vector6d l = legLengths(hexapod_, pose);
    const Matrix6d dl = legLengthJacobian(hexapod_, pose);
    values.resize(marginCount());
    jac.resize(marginCount(), 6);
    for (int i = 0; i < 6; ++i) {
        values[2 * i] = l[i];
        values[2 * i + 1] = -l[i];
        jac.row(2 * i) = dl.row(i);
        jac.row(2 * i + 1) = -dl.row(i);
    }
    if (singularityMargin_ > 0) {
        gough_stewart_detail::Vec6<Ad6> qa;
        for (int i = 0; i < 6; ++i) qa(i) = Ad6(q[i], 6, i);
        const Ad6 rel = GenericLu<Ad6, 6>(gough_stewart_detail::inverseJacobian<Ad6>(hexapod_, qa)).determinant() / homeDeterminant_;
        values[12] = rel.value();
        jac.row(12) = rel.derivatives().transpose();
    }
}

double GoughStewartPlanningRobot::singularityCost(const Eigen::VectorXd& q, Eigen::VectorXd* gradient) const
{
    gough_stewart_detail::Vec6<Ad6> qa;
    for (int i = 0; i < 6; ++i) qa(i) = Ad6(q[i], 6, i);
    const Ad6 rel = GenericLu<Ad6, 6>(gough_stewart_detail::inverseJacobian<Ad6>(hexapod_, qa)).determinant() / homeDeterminant_;
    const Ad6 cost = 1.0 / (rel * rel);
    if (gradient) *gradient = cost.derivatives();
    return cost.value();
}

Eigen::MatrixXd GoughStewartPlanningRobot::positionHessian(const Eigen::VectorXd& q, double costWeight,
                                                           const Eigen::VectorXd& marginLambda) const
{
    if (costWeight == 0.0 && marginLambda.size() == 0) return Eigen::MatrixXd::Zero(6, 6);
    Eigen::VectorXd lambda = marginLambda;
    if (lambda.size() == 0) lambda = Eigen::VectorXd::Zero(marginCount());
    return nestedHessian<6>(Vector6d(q), [&](const auto& x) {
        return positionTerms(hexapod_, homeDeterminant_, singularityMargin_ > 0, x, costWeight, lambda);
    });
}

}  // namespace variplan
