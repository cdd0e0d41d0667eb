#pragma once
// Forward kinematics of the planar serial arm: x = sum l_i cos(q1+..+qi), y = sum l_i sin(q1+..+qi)
// (the parallel variational-IK paper, eq. 8-14). Free functions on the immutable SerialArm; sizes are checked at this boundary.

#include "model/SerialArm.h"

#include <Eigen/Core>

namespace variplan {

/// Planar task-space point (m).
using Point2 = Eigen::Vector2d;
/// 2 x n positional Jacobian.
using Jacobian2 = Eigen::Matrix<double, 2, Eigen::Dynamic>;

/// End-effector position (m) for joint angles q (rad). Throws std::invalid_argument on a size mismatch.
Point2 forwardKinematics(const SerialArm& arm, const Eigen::VectorXd& q);

/// End-effector position and its Jacobian in one pass (the hot path of every IK solver).
/// `jacobian` is resized to 2 x n if needed, so a reused workspace allocates nothing.
Point2 forwardKinematics(const SerialArm& arm, const Eigen::VectorXd& q, Jacobian2& jacobian);

/// Positions of the base, every joint and the end effector (n + 1 points), for drawing and tests.
std::vector<Point2> jointPositions(const SerialArm& arm, const Eigen::VectorXd& q);

/// Yoshikawa's manipulability sqrt(det(J J^T)); 0 at a singular configuration.
double manipulability(const SerialArm& arm, const Eigen::VectorXd& q);

/// True when some configuration reaches `target` (the annulus inner <= |p| <= reach, joint
/// limits ignored), with a relative slack of `tolerance` on both radii.
bool isReachable(const SerialArm& arm, const Point2& target, double tolerance = 1e-12);

/// The reachable point closest to `target`: itself when reachable, otherwise its projection on
/// the annulus. At the origin of an arm with a hole the direction is taken from `towards`.
Point2 closestReachablePoint(const SerialArm& arm, const Point2& target, const Point2& towards);

}  // namespace variplan
