#include "dynamics/SerialArmDynamics.h"

#include "dynamics/SerialArmDynamicsT.h"

#include <Eigen/Cholesky>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace variplan {

namespace {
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
    return serial_detail::inverseDynamics<double>(arm, q, qd, qdd, withGravity);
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
