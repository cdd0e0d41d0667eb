#pragma once
// Rigid-body dynamics of the planar serial arm (uniform links + payload point mass at the tip),
// gravity along -y: M(q) qdd + N(q, qd) + G(q) = tau (joint torques, N m).
// Computed by the recursive Newton-Euler algorithm (RNEA) in the plane; M column by column.

#include "model/SerialArm.h"

#include <Eigen/Core>

namespace variplan {

/// tau = M qdd + N + G (withGravity = false drops G).
Eigen::VectorXd inverseDynamics(const SerialArm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                const Eigen::VectorXd& qdd, bool withGravity = true);
Eigen::MatrixXd serialMassMatrix(const SerialArm& arm, const Eigen::VectorXd& q);
Eigen::VectorXd serialCoriolis(const SerialArm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
Eigen::VectorXd serialGravity(const SerialArm& arm, const Eigen::VectorXd& q);
/// qdd = M^-1 (tau - N - G).
Eigen::VectorXd forwardDynamics(const SerialArm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                const Eigen::VectorXd& tau);

double serialKineticEnergy(const SerialArm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);
/// J, zero at y = 0.
double serialPotentialEnergy(const SerialArm& arm, const Eigen::VectorXd& q);

}  // namespace variplan
