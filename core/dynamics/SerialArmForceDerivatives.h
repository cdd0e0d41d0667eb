#pragma once
// The planar serial arm's joint torques tau(q, qd, qdd) with their exact Jacobian and the Hessian of
// c^T tau in closed form: what the planner evaluates at every stage of every iteration (the
// recursive Newton-Euler code of SerialArmDynamicsT.h stays the reference the tests differentiate).
//
// Why it is short: in absolute link angles phi_a = q_0 + ... + q_a the arm's kinetic energy is
// 1/2 sum_ab mu_ab cos(phi_a - phi_b) phid_a phid_b (mu_ab constant: link masses times the distances
// each angle moves a centre of mass or the payload by, plus each link's inertia on the diagonal), so
// Lagrange's equations give, per absolute angle,
//   tau_abs_a = sum_b mu_ab [cos(phi_a - phi_b) phidd_b + sin(phi_a - phi_b) phid_b^2] + g nu_a cos phi_a,
// nu_a = the mass whose height phi_a lifts times its lever. The joint torques are tau = U tau_abs
// (tau_i = sum over a >= i: a joint carries every link beyond it), so every derivative is a sum of
// cos / sin terms of angle differences, mapped to joint coordinates by cumulative sums.

#include "model/SerialArm.h"

#include <Eigen/Core>

namespace variplan {

class SerialArmForceDerivatives {
public:
    static constexpr int kMaxJoints = 6;
    using Square = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, kMaxJoints>;
    using Column = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;

    /// Throws std::invalid_argument above kMaxJoints joints.
    explicit SerialArmForceDerivatives(const SerialArm& arm);
    int dof() const { return static_cast<int>(nu_.size()); }

    /// Joint torques (gravity included).
    void forces(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, Eigen::VectorXd& tau) const;
    /// tau, its Jacobian dof x 3 dof over (q, qd, qdd) and, when weights is not null, the Hessian of
    /// weights^T tau (3 dof x 3 dof). Allocation-free once the outputs have their sizes.
    void derivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, const Eigen::VectorXd* weights,
                     Eigen::VectorXd& tau, Eigen::MatrixXd& jacobian, Eigen::MatrixXd* weightedHessian) const;

private:
    /// Absolute angles, rates and accelerations, their cos / sin, and the angle-difference terms.
    struct State;
    void prepare(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd, State& s) const;
    /// tau = U tau_abs: each joint carries the absolute-angle torques of every link beyond it.
    void jointTorques(const State& s, Eigen::VectorXd& tau) const;

    Square mu_;   ///< mu_ab, link inertias on the diagonal
    Column nu_;   ///< gravity lever of each absolute angle, kg m
    double gravity_ = 0.0;
};

}  // namespace variplan
