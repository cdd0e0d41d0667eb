#pragma once
// Torques, power and energy along a joint trajectory once it is timed: samples q_i at t_i = i dt,
// velocities and accelerations by central differences (one-sided at the ends, the arm at rest
// before and after), torques by inverse dynamics, actuator energy = integral of |tau . qdot| dt
// (trapezoidal rule; negative power counted as spent too, as motors do not recover it).

#include "dynamics/SerialArmDynamics.h"

#include <Eigen/Core>

namespace variplan {

struct TimedDynamics {
    Eigen::MatrixXd velocity, acceleration, torque;  ///< dof x N each (rad/s, rad/s^2, N m)
    Eigen::VectorXd power;   ///< W, tau . qdot per sample
    Eigen::VectorXd energy;  ///< J, cumulative actuator energy
};

/// Throws std::invalid_argument for dt <= 0, fewer than 2 samples, or a size mismatch.
TimedDynamics timedJointDynamics(const SerialArm& arm, const Eigen::MatrixXd& joints, double dt);

}  // namespace variplan
