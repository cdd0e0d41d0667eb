#pragma once
// Khoukhi et al.'s (2005) Gough-Stewart platform as a PlanningRobot: coordinates the pose (x, y, z, roll, pitch,
// yaw) in the pose box, forces the six leg forces of GoughStewartDynamics (written once on a generic
// scalar and differentiated by AD), margins the leg strokes (l_i - leg_min >= 0, leg_max - l_i >= 0)
// and the singularity row det J^-1 / det J^-1(home) >= singularity margin, varpi = (det J^-1(home) /
// det J^-1)^2 (the planar PKM's 1 / det^2, made unit-free: J^-1 mixes unit and metre columns).

#include "model/GoughStewart.h"
#include "planning/PlanningRobot.h"

namespace variplan {

class GoughStewartPlanningRobot final : public PlanningRobot {
public:
    /// singularityMargin: 0 switches the singularity row off; the stroke rows are always on.
    GoughStewartPlanningRobot(GoughStewart hexapod, double singularityMargin);

    const GoughStewart& hexapod() const { return hexapod_; }
    int dof() const override { return 6; }
    std::string description() const override { return "the Gough-Stewart platform '" + hexapod_.name + "'"; }
    std::string boundsName() const override { return "the pose box"; }
    std::pair<std::string, std::string> coordinateName(int i) const override
    {
        static const char* names[] = {"x", "y", "z", "roll", "pitch", "yaw"};
        return {names[i], i < 3 ? "m" : "rad"};
    }
    void coordinateBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
    void forceLimits(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
    Eigen::VectorXd forces(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const override;
    void forceDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                          const Eigen::VectorXd* weights, Eigen::VectorXd& tau, Eigen::MatrixXd& jacobian,
                          Eigen::MatrixXd* weightedHessian) const override;
    void weightedForceHessian(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                              const Eigen::VectorXd& weights, Eigen::MatrixXd& hessian) const override;
    /// Leg rates: what the leg forces do work along.
    Eigen::VectorXd actuatorVelocities(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const override;
    int marginCount() const override { return 12 + (singularityMargin_ > 0 ? 1 : 0); }
    Eigen::VectorXd marginLowerBounds() const override;
    void margins(const Eigen::VectorXd& q, Eigen::VectorXd& values, Eigen::MatrixXd& jacobian) const override;
    bool hasSingularityCost() const override { return true; }
    double singularityCost(const Eigen::VectorXd& q, Eigen::VectorXd* gradient) const override;
    Eigen::MatrixXd positionHessian(const Eigen::VectorXd& q, double costWeight,
                                    const Eigen::VectorXd& marginLambda) const override;

private:
    GoughStewart hexapod_;
    double singularityMargin_;
    double homeDeterminant_;
};

}  // namespace variplan
