#pragma once
// A deliberately broken robot for the tests of the planner's error path: it forwards everything to
// the robot it wraps, except that the Hessian of the weighted forces is NaN at one state (the
// breakdown nested AD produced for the hexapod with friction). The problem's evaluation check must
// stop the solve there and name the stage; tests/test_cli.cpp checks the message and the exit
// status through the CLI, which is why the environment can switch it on:
//   VARIPLAN_INJECT_NAN_HESSIAN_AT_STAGE=K  (the force Hessian is NaN at stage K of the initial path)
// Read by buildPlanningProblem (core/run) alone; never set in normal use.

#include "planning/PlanningRobot.h"
#include "planning/TimeEnergyProblem.h"

#include <memory>
#include <optional>
#include <vector>

namespace variplan {

class NanHessianRobot final : public PlanningRobot {
public:
    /// The force Hessian is NaN whenever q is within 1e-9 (relative) of one of the `poisoned` positions.
    NanHessianRobot(std::shared_ptr<const PlanningRobot> robot, std::vector<Eigen::VectorXd> poisoned);

    int dof() const override { return robot_->dof(); }
    std::string description() const override { return robot_->description(); }
    std::string boundsName() const override { return robot_->boundsName(); }
    std::pair<std::string, std::string> coordinateName(int i) const override { return robot_->coordinateName(i); }
    void coordinateBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override { robot_->coordinateBounds(lower, upper); }
    void forceLimits(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override { robot_->forceLimits(lower, upper); }
    Eigen::VectorXd forces(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const override
    {
        return robot_->forces(q, qd, qdd);
    }
    void forcesInto(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, Eigen::VectorXd& tau) const override
    {
        robot_->forcesInto(q, qd, qdd, tau);
    }
    void forceDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, const Eigen::VectorXd* weights,
                          Eigen::VectorXd& tau, Eigen::MatrixXd& jacobian, Eigen::MatrixXd* weightedHessian) const override;
    Eigen::VectorXd actuatorVelocities(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const override
    {
        return robot_->actuatorVelocities(q, qd);
    }
    int marginCount() const override { return robot_->marginCount(); }
    Eigen::VectorXd marginLowerBounds() const override { return robot_->marginLowerBounds(); }
    void margins(const Eigen::VectorXd& q, Eigen::VectorXd& values, Eigen::MatrixXd& jacobian) const override
    {
        robot_->margins(q, values, jacobian);
    }
    bool hasSingularityCost() const override { return robot_->hasSingularityCost(); }
    double singularityCost(const Eigen::VectorXd& q, Eigen::VectorXd* gradient) const override { return robot_->singularityCost(q, gradient); }
    Eigen::MatrixXd positionHessian(const Eigen::VectorXd& q, double costWeight, const Eigen::VectorXd& marginLambda) const override
    {
        return robot_->positionHessian(q, costWeight, marginLambda);
    }

private:
    std::shared_ptr<const PlanningRobot> robot_;
    std::vector<Eigen::VectorXd> poisoned_;
};

/// The stage VARIPLAN_INJECT_NAN_HESSIAN_AT_STAGE names, if it is set (and a whole number >= 0).
std::optional<int> injectedNanHessianStage();

/// The same problem on a NanHessianRobot poisoned at stage `stage` of the initial path, where each
/// solver starts: the initial point (Ipopt) and its controls re-integrated (the AL's decoupled start).
std::shared_ptr<const TimeEnergyProblem> withNanHessianAtStage(const TimeEnergyProblem& problem, int stage);

}  // namespace variplan
