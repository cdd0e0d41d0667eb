#include "model/Kinematics.h"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>

namespace variplan {

namespace {
void checkSize(const SerialArm& arm, const Eigen::VectorXd& q)
{
    if (q.size() != arm.dof())
        throw std::invalid_argument("joint vector has " + std::to_string(q.size()) +
                                    " entries, the arm has " + std::to_string(arm.dof()) + " joints");
}
}  // namespace

Point2 forwardKinematics(const SerialArm& arm, const Eigen::VectorXd& q)
{
    checkSize(arm, q);
    double phi = 0.0, x = 0.0, y = 0.0;
    for (int i = 0; i < arm.dof(); ++i) {
        phi += q[i];
        x += arm.links[i].length * std::cos(phi);
        y += arm.links[i].length * std::sin(phi);
    }
    return {x, y};
}

Point2 forwardKinematics(const SerialArm& arm, const Eigen::VectorXd& q, Jacobian2& jacobian)
{
    checkSize(arm, q);
    const int n = arm.dof();
    if (jacobian.cols() != n) jacobian.resize(2, n);
    // Column i of J is the derivative wrt q_i: the sum of the link vectors from joint i outwards,
    // rotated by 90 degrees. Accumulate link vectors first, then suffix sums from the tip.
    double phi = 0.0;
    for (int i = 0; i < n; ++i) {
        phi += q[i];
        jacobian(0, i) = arm.links[i].length * std::cos(phi);
        jacobian(1, i) = arm.links[i].length * std::sin(phi);
    }
    double sx = 0.0, sy = 0.0;
    for (int i = n - 1; i >= 0; --i) {
        sx += jacobian(0, i);
        sy += jacobian(1, i);
        jacobian(0, i) = -sy;
        jacobian(1, i) = sx;
    }
    return {sx, sy};
}

std::vector<Point2> jointPositions(const SerialArm& arm, const Eigen::VectorXd& q)
{
    checkSize(arm, q);
    std::vector<Point2> points;
    points.reserve(static_cast<std::size_t>(arm.dof()) + 1);
    Point2 p = Point2::Zero();
    points.push_back(p);
    double phi = 0.0;
    for (int i = 0; i < arm.dof(); ++i) {
        phi += q[i];
        p += arm.links[i].length * Point2(std::cos(phi), std::sin(phi));
        points.push_back(p);
    }
    return points;
}

double manipulability(const SerialArm& arm, const Eigen::VectorXd& q)
{
    Jacobian2 j;
    forwardKinematics(arm, q, j);
    const Eigen::Matrix2d jjt = j * j.transpose();
    const double det = jjt.determinant();
    return det > 0.0 ? std::sqrt(det) : 0.0;
}

bool isReachable(const SerialArm& arm, const Point2& target, double tolerance)
{
    const double r = target.norm();
    const double outer = arm.reach();
    const double inner = arm.innerRadius();
    return r <= outer * (1.0 + tolerance) && r >= inner * (1.0 - tolerance);
}

Point2 closestReachablePoint(const SerialArm& arm, const Point2& target, const Point2& towards)
{
    const double r = target.norm();
    const double outer = arm.reach();
    const double inner = arm.innerRadius();
    if (r > outer) return target * (outer / r);
    if (r < inner) {
        Point2 dir = r > 0.0 ? Point2(target / r) : towards;
        if (dir.norm() == 0.0) dir = Point2(1.0, 0.0);
        return dir.normalized() * inner;
    }
    return target;
}

}  // namespace variplan
