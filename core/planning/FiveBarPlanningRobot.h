#pragma once
// The planar five-bar as a PlanningRobot: coordinates are the end effector's position (x, y) in its
// box, forces the two actuator torques of dynamics/FiveBarDynamicsT.h (differentiated by AD),
// margins each leg's link sine (type 1) and the sine between the distal links in the assembly mode
// (type 2), varpi = 1 / (type-2 sine)^2, unbounded at the parallel singularity.

#include "model/FiveBar.h"
#include "planning/PlanningRobot.h"

namespace variplan {

class FiveBarPlanningRobot final : public PlanningRobot {
public:
    /// type1Margin / type2Margin: lower bounds of the sines (0 switches the rows off).
    FiveBarPlanningRobot(FiveBar bar, double type1Margin, double type2Margin);

    const FiveBar& bar() const { return bar_; }
    int dof() const override { return 2; }
    std::string description() const override { return "the planar five-bar '" + bar_.name + "'"; }
    std::string boundsName() const override { return "the workspace box"; }
    std::pair<std::string, std::string> coordinateName(int i) const override
    {
        return {i == 0 ? "x" : "y", "m"};
    }
    void coordinateBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
    void forceLimits(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
    Eigen::VectorXd forces(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const override;
    void forceDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                          const Eigen::VectorXd* weights, Eigen::VectorXd& tau, Eigen::MatrixXd& jacobian,
                          Eigen::MatrixXd* weightedHessian) const override;
    /// The actuated joints' rates (rad/s): what the torques do work along.
    Eigen::VectorXd actuatorVelocities(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const override;
    int marginCount() const override { return (type1Margin_ > 0 ? 2 : 0) + (type2Margin_ > 0 ? 1 : 0); }
    Eigen::VectorXd marginLowerBounds() const override;
    void margins(const Eigen::VectorXd& q, Eigen::VectorXd& values, Eigen::MatrixXd& jacobian) const override;
    bool hasSingularityCost() const override { return true; }
    double singularityCost(const Eigen::VectorXd& q, Eigen::VectorXd* gradient) const override;
    Eigen::MatrixXd positionHessian(const Eigen::VectorXd& q, double costWeight, const Eigen::VectorXd& marginLambda) const override;

private:
    FiveBar bar_;
    double type1Margin_, type2Margin_;
};

}  // namespace variplan
