#include "dynamics/TimedJointTrajectory.h"

#include <cmath>
#include <stdexcept>

namespace variplan {

TimedDynamics timedJointDynamics(const SerialArm& arm, const Eigen::MatrixXd& q, double dt)
{
    if (!(dt > 0.0) || !std::isfinite(dt)) throw std::invalid_argument("duration must be > 0 s");
    if (q.rows() != arm.dof()) throw std::invalid_argument("joint trajectory rows must match the arm's joints");
    const Eigen::Index n = q.cols();
    if (n < 2) throw std::invalid_argument("a timed trajectory needs at least 2 samples");
    if (!q.allFinite()) throw std::invalid_argument("joint trajectory has unsolved (NaN) points");
    TimedDynamics d;
    d.velocity.resize(q.rows(), n);
    d.acceleration.resize(q.rows(), n);
    d.torque.resize(q.rows(), n);
    d.power.resize(n);
    d.energy.resize(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Eigen::VectorXd prev = i > 0 ? Eigen::VectorXd(q.col(i - 1)) : Eigen::VectorXd(q.col(i));
        const Eigen::VectorXd next = i + 1 < n ? Eigen::VectorXd(q.col(i + 1)) : Eigen::VectorXd(q.col(i));
        const double span = (i > 0 && i + 1 < n) ? 2.0 * dt : dt;
        d.velocity.col(i) = (next - prev) / span;
        d.acceleration.col(i) = (next - 2.0 * Eigen::VectorXd(q.col(i)) + prev) / (dt * dt);
        d.torque.col(i) = inverseDynamics(arm, q.col(i), d.velocity.col(i), d.acceleration.col(i));
        d.power[i] = d.torque.col(i).dot(d.velocity.col(i));
        d.energy[i] = i == 0 ? 0.0 : d.energy[i - 1] + 0.5 * dt * (std::abs(d.power[i]) + std::abs(d.power[i - 1]));
    }
    return d;
}

}  // namespace variplan
