#pragma once
// Khoukhi et al.'s (2005) planar PKM as a PlanningRobot: coordinates are the EE position (x, y) in the
// workspace box, forces the two slider forces of PlanarPkmDynamics (written once on a generic scalar and
// differentiated by AD), margins the type-1 (leg elevation sine >= m1) and type-2 (sine of the
// angle between the legs, squared, >= m2^2; or the paper's leg-vertical measure squared) singularity
// rows, varpi = 1 / det(Jinv Jinv^T).

#include "model/PlanarPkm.h"
#include "planning/PlanningRobot.h"

namespace variplan {

class PlanarPkmPlanningRobot final : public PlanningRobot {
public:
    /// type1Margin / type2Margin: 0 switches the rows off. condition: which type-2 measure the row
    /// bounds (LegVertical: the paper's ((|x| + r - R) / L)^2 >= type2Margin^2, eq. 112).
    PlanarPkmPlanningRobot(PlanarPkm pkm, double type1Margin, double type2Margin,
                     Type2Condition condition = Type2Condition::LegsParallel);

    const PlanarPkm& pkm() const { return pkm_; }
    int dof() const override { return 2; }
    std::string description() const override { return "the planar PKM '" + pkm_.name + "'"; }
    std::string boundsName() const override { return "the workspace box"; }
    std::pair<std::string, std::string> coordinateName(int i) const override
    {
        return {i == 0 ? "x" : "y", "m"};
    }
    void coordinateBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
    void forceLimits(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
    Eigen::VectorXd forces(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const override;
    void forcesInto(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, Eigen::VectorXd& tau) const override;
    void forceDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                          const Eigen::VectorXd* weights, Eigen::VectorXd& tau, Eigen::MatrixXd& jacobian,
                          Eigen::MatrixXd* weightedHessian) const override;
    /// Slider speeds: the inverse Jacobian times the EE velocity.
    Eigen::VectorXd actuatorVelocities(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const override;
    int marginCount() const override;
    Eigen::VectorXd marginLowerBounds() const override;
    void margins(const Eigen::VectorXd& q, Eigen::VectorXd& values, Eigen::MatrixXd& jacobian) const override;
    bool hasSingularityCost() const override { return true; }
    double singularityCost(const Eigen::VectorXd& q, Eigen::VectorXd* gradient) const override;
    Eigen::MatrixXd positionHessian(const Eigen::VectorXd& q, double costWeight,
                                    const Eigen::VectorXd& marginLambda) const override;

private:
    PlanarPkm pkm_;
    double type1Margin_, type2Margin_;
    Type2Condition condition_;
};

}  // namespace variplan
