#include "dynamics/SerialArmDynamics.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace variplan {

namespace {
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
Eigen::Vector2d perp(const Eigen::Vector2d& a) { return {-a.y(), a.x()}; }  // z x a

void checkSizes(const SerialArm& arm, const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& c)
{
    const auto n = arm.dof();
    if (a.size() != n || b.size() != n || c.size() != n)
        throw std::invalid_argument("dynamics: joint vectors must have " + std::to_string(n) + " entries");
}
}  // namespace

Eigen::VectorXd inverseDynamics(const SerialArm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                const Eigen::VectorXd& qdd, bool withGravity)
{
    checkSizes(arm, q, qd, qdd);
    const int n = arm.dof();
    // Forward pass: absolute angle, rate and acceleration of each link; acceleration of each joint
    // origin. Gravity enters as an upward acceleration of the base.
    std::vector<Eigen::Vector2d> link(n), com(n), comAcc(n);
    std::vector<double> omega(n), alpha(n);
    Eigen::Vector2d jointAcc(0.0, withGravity ? arm.gravity : 0.0);
    double phi = 0.0, w = 0.0, a = 0.0;
    for (int i = 0; i < n; ++i) {
        phi += q[i];
        w += qd[i];
        a += qdd[i];
        const Eigen::Vector2d dir(std::cos(phi), std::sin(phi));
        link[i] = arm.links[i].length * dir;
        com[i] = arm.links[i].comDistance * dir;
        omega[i] = w;
        alpha[i] = a;
        comAcc[i] = jointAcc + a * perp(com[i]) - w * w * com[i];
        jointAcc += a * perp(link[i]) - w * w * link[i];
    }
    // Backward pass: force and moment each link receives at its proximal joint.
    Eigen::Vector2d force = arm.payloadMass * jointAcc;  // the payload at the tip
    double moment = 0.0;
    Eigen::VectorXd tau(n);
    for (int i = n - 1; i >= 0; --i) {
        const ArmLink& l = arm.links[i];
        const Eigen::Vector2d inertial = l.mass * comAcc[i];
        moment = moment + cross(link[i], force) + cross(com[i], inertial) + l.inertia * alpha[i];
        force = force + inertial;
        tau[i] = moment;
    }
    return tau;
}

Eigen::MatrixXd serialMassMatrix(const SerialArm& arm, const Eigen::VectorXd& q)
{
    const int n = arm.dof();
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    Eigen::MatrixXd m(n, n);
    for (int j = 0; j < n; ++j) m.col(j) = inverseDynamics(arm, q, zero, Eigen::VectorXd::Unit(n, j), false);
    return 0.5 * (m + m.transpose());  // symmetric by construction; remove rounding asymmetry
}

Eigen::VectorXd serialCoriolis(const SerialArm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd)
{
    return inverseDynamics(arm, q, qd, Eigen::VectorXd::Zero(arm.dof()), false);
}

Eigen::VectorXd serialGravity(const SerialArm& arm, const Eigen::VectorXd& q)
{
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(arm.dof());
    return inverseDynamics(arm, q, zero, zero, true);
}

Eigen::VectorXd forwardDynamics(const SerialArm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                const Eigen::VectorXd& tau)
{
    const Eigen::VectorXd bias = inverseDynamics(arm, q, qd, Eigen::VectorXd::Zero(arm.dof()), true);
    return serialMassMatrix(arm, q).ldlt().solve(tau - bias);
}

double serialKineticEnergy(const SerialArm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd)
{
    return 0.5 * qd.dot(serialMassMatrix(arm, q) * qd);
}

double serialPotentialEnergy(const SerialArm& arm, const Eigen::VectorXd& q)
{
    if (q.size() != arm.dof()) throw std::invalid_argument("dynamics: joint vector size mismatch");
    double phi = 0.0, yJoint = 0.0, u = 0.0;
    for (int i = 0; i < arm.dof(); ++i) {
        phi += q[i];
        const ArmLink& l = arm.links[i];
        u += l.mass * (yJoint + l.comDistance * std::sin(phi));
        yJoint += l.length * std::sin(phi);
    }
    u += arm.payloadMass * yJoint;
    return arm.gravity * u;
}

}  // namespace variplan
