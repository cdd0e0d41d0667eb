#pragma once
// What the time-energy planner needs to know about a robot, whatever its kind: the planning
// coordinates q (Cartesian EE position for the PKM, joint angles for the serial arm), their
// bounds, the actuator forces tau(q, qd, qdd) of its inverse dynamics with exact first and
// second derivatives, the force limits, and optional singularity terms. The same
// TimeEnergyProblem is posed on any implementation.

#include <Eigen/Core>
#include <string>

namespace variplan {

class PlanningRobot {
public:
    virtual ~PlanningRobot() = default;
    /// Number of planning coordinates = number of actuators.
    virtual int dof() const = 0;
    /// "the planar PKM 'seed001-pkm'": how error messages name the robot.
    virtual std::string description() const = 0;
    /// "the workspace box", "the joint limits": how error messages name the coordinate bounds.
    virtual std::string boundsName() const = 0;
    virtual void coordinateBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const = 0;
    /// Coordinate i as messages name it, with its SI unit: {"z", "m"}, {"yaw", "rad"}, {"q2", "rad"}
    /// ("coordinate 3 = 5 not in 0.75 .. 1.35" said neither).
    virtual std::pair<std::string, std::string> coordinateName(int i) const { return {"coordinate " + std::to_string(i + 1), ""}; }
    /// Actuator force (N) or torque (N m) limits.
    virtual void forceLimits(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const = 0;

    /// tau(q, qd, qdd).
    virtual Eigen::VectorXd forces(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd) const = 0;
    /// The same into tau, which keeps its storage when its size is right (the planner's evaluations
    /// call it per stage); by default a copy of forces().
    virtual void forcesInto(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, Eigen::VectorXd& tau) const
    {
        tau = forces(q, qd, qdd);
    }
    /// tau, its Jacobian d x 3d with respect to (q, qd, qdd), and, when weights is not null,
    /// the Hessian of weights^T tau (3d x 3d).
    virtual void forceDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                  const Eigen::VectorXd* weights, Eigen::VectorXd& tau, Eigen::MatrixXd& jacobian,
                                  Eigen::MatrixXd* weightedHessian) const = 0;
    /// The Hessian of weights^T tau alone (3d x 3d), where tau and its Jacobian are known already (the
    /// Lagrangian's Hessian at the point of the last evaluation). By default forceDerivatives', its tau
    /// and Jacobian put aside; a robot whose Jacobian costs much (the hexapod's six sweeps) skips it.
    virtual void weightedForceHessian(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                      const Eigen::VectorXd& weights, Eigen::MatrixXd& hessian) const
    {
        thread_local Eigen::VectorXd tau;  // kept: no allocation per stage (their sizes stay)
        thread_local Eigen::MatrixXd jacobian;
        forceDerivatives(q, qd, qdd, &weights, tau, jacobian, &hessian);
    }

    /// Velocities of the actuators (slider speeds, joint rates) for coordinate rates qd: what the
    /// forces do work along (power = tau . actuatorVelocities). The coordinates themselves by default.
    virtual Eigen::VectorXd actuatorVelocities(const Eigen::VectorXd& /*q*/, const Eigen::VectorXd& qd) const { return qd; }

    /// Position-only rows m(q) >= lower (singularity margins); none by default.
    virtual int marginCount() const { return 0; }
    virtual Eigen::VectorXd marginLowerBounds() const { return {}; }
    virtual void margins(const Eigen::VectorXd& /*q*/, Eigen::VectorXd& values, Eigen::MatrixXd& jacobian) const
    {
        values.resize(0);
        jacobian.resize(0, dof());
    }
    /// Cost that grows without bound at a singularity (Khoukhi et al.'s (2005) varpi), with gradient, and
    /// the Hessian of costWeight varpi + lambda^T m(q). None by default.
    virtual bool hasSingularityCost() const { return false; }
    virtual double singularityCost(const Eigen::VectorXd& /*q*/, Eigen::VectorXd* gradient) const
    {
        if (gradient) gradient->setZero(dof());
        return 0.0;
    }
    virtual Eigen::MatrixXd positionHessian(const Eigen::VectorXd& /*q*/, double /*costWeight*/,
                                            const Eigen::VectorXd& /*marginLambda*/) const
    {
        return Eigen::MatrixXd::Zero(dof(), dof());
    }
};

}  // namespace variplan
