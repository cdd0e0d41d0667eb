#include "planning/SerialArmPlanningRobot.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace variplan {

SerialArmPlanningRobot::SerialArmPlanningRobot(SerialArm arm, Eigen::VectorXd torqueLimit)
    : arm_((arm.validate(), std::move(arm))), torqueLimit_(std::move(torqueLimit)), closedForm_(arm_)
{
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
    Eigen::VectorXd tau;
    closedForm_.forces(q, qd, qdd, tau);
    return tau;
}

void SerialArmPlanningRobot::forceDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                              const Eigen::VectorXd& qdd, const Eigen::VectorXd* weights,
                                              Eigen::VectorXd& tau, Eigen::MatrixXd& jac,
                                              Eigen::MatrixXd* weightedHessian) const
{
    closedForm_.derivatives(q, qd, qdd, weights, tau, jac, weightedHessian);
}

}  // namespace variplan
