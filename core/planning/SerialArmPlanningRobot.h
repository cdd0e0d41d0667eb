#pragma once
// The parallel variational-IK paper's planar serial arm as a PlanningRobot: the planner works in joint space (q = joint
// angles within their limits, tau = joint torques with their derivatives in closed form,
// dynamics/SerialArmForceDerivatives), so the arm's IK path gives the start, target and passage
// configurations.
// No singularity rows: along an IK path the arm's Jacobian rank is the IK solver's concern.

#include "dynamics/SerialArmForceDerivatives.h"
#include "model/SerialArm.h"
#include "planning/PlanningRobot.h"

namespace variplan {

class SerialArmPlanningRobot final : public PlanningRobot {
public:
    /// The closed-form derivatives keep their work on the stack for up to this many joints.
    static constexpr int kMaxJoints = SerialArmForceDerivatives::kMaxJoints;
    /// torqueLimit: |tau_i| <= torqueLimit[i] (N m), one entry per joint.
    SerialArmPlanningRobot(SerialArm arm, Eigen::VectorXd torqueLimit);

    const SerialArm& arm() const { return arm_; }
    int dof() const override { return arm_.dof(); }
    std::string description() const override { return "the serial arm '" + arm_.name + "'"; }
    std::string boundsName() const override { return "the joint limits"; }
    std::pair<std::string, std::string> coordinateName(int i) const override
    {
        return {"q" + std::to_string(i + 1), "rad"};
    }
    void coordinateBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
    void forceLimits(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
    Eigen::VectorXd forces(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const override;
    void forcesInto(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, Eigen::VectorXd& tau) const override
    {
        closedForm_.forces(q, qd, qdd, tau);
    }
    void forceDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                          const Eigen::VectorXd* weights, Eigen::VectorXd& tau, Eigen::MatrixXd& jacobian,
                          Eigen::MatrixXd* weightedHessian) const override;

private:
    SerialArm arm_;
    Eigen::VectorXd torqueLimit_;
    SerialArmForceDerivatives closedForm_;
};

}  // namespace variplan
