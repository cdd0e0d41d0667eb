#include "planning/SerialArmPlanningRobot.h"

#include "dynamics/SerialArmDynamicsT.h"
#include "planning/NestedAutoDiff.h"

#include <stdexcept>
#include <string>

namespace variplan {

SerialArmPlanningRobot::SerialArmPlanningRobot(SerialArm arm, Eigen::VectorXd torqueLimit)
    : arm_(std::move(arm)), torqueLimit_(std::move(torqueLimit))
{
    arm_.validate();
    if (arm_.dof() > kMaxJoints)
        throw std::invalid_argument("links: the planner handles arms of up to " + std::to_string(kMaxJoints) + " joints");
    if (torqueLimit_.size() != arm_.dof())
        throw std::invalid_argument("torque_limits must have " + std::to_string(arm_.dof()) + " entries (one per joint)");
    for (Eigen::Index i = 0; i < torqueLimit_.size(); ++i)
        if (!(torqueLimit_[i] > 0) || !std::isfinite(torqueLimit_[i]))
            throw std::invalid_argument("torque_limits[" + std::to_string(i) + "] must be > 0 and finite");
}

void SerialArmPlanningRobot::coordinateBounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const
{
    lo.resize(dof());
    hi.resize(dof());
    for (int i = 0; i < dof(); ++i) {
        lo[i] = arm_.links[static_cast<std::size_t>(i)].jointMin;
        hi[i] = arm_.links[static_cast<std::size_t>(i)].jointMax;
    }
}

void SerialArmPlanningRobot::forceLimits(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const
{
    lo = -torqueLimit_;
    hi = torqueLimit_;
}

Eigen::VectorXd SerialArmPlanningRobot::forces(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                               const Eigen::VectorXd& qdd) const
{
    return serial_detail::inverseDynamics<double>(arm_, q, qd, qdd, true);
}

void SerialArmPlanningRobot::forceDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                              const Eigen::VectorXd& qdd, const Eigen::VectorXd* weights,
                                              Eigen::VectorXd& tau, Eigen::MatrixXd& jac,
                                              Eigen::MatrixXd* weightedHessian) const
{
    const int n = dof();
    using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3 * kMaxJoints, 1>>;
    serial_detail::VecX<Ad> qa(n), wa(n), va(n);
    for (int i = 0; i < n; ++i) {
        qa[i] = Ad(q[i], 3 * n, i);
        wa[i] = Ad(qd[i], 3 * n, n + i);
        va[i] = Ad(qdd[i], 3 * n, 2 * n + i);
    }
    const serial_detail::VecX<Ad> t = serial_detail::inverseDynamics<Ad>(arm_, qa, wa, va, true);
    tau.resize(n);
    jac = Eigen::MatrixXd::Zero(n, 3 * n);
    for (int i = 0; i < n; ++i) {
        tau[i] = t[i].value();
        if (t[i].derivatives().size() == 3 * n) jac.row(i) = t[i].derivatives().transpose();
    }
    if (!weightedHessian || !weights) return;
    Eigen::VectorXd y(3 * n);
    y << q, qd, qdd;
    const Eigen::VectorXd c = *weights;
    *weightedHessian = nestedHessianBounded<3 * kMaxJoints>(y, [&](const auto& x) {
        using S = typename std::decay_t<decltype(x)>::Scalar;
        const serial_detail::VecX<S> f = serial_detail::inverseDynamics<S>(arm_, x.head(n), x.segment(n, n), x.tail(n), true);
        S value(0.0);
        for (int i = 0; i < n; ++i) value += c[i] * f[i];
        return value;
    });
}

}  // namespace variplan
