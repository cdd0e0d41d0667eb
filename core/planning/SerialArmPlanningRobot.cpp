#include "planning/SerialArmPlanningRobot.h"

#include "dynamics/SerialArmDynamicsT.h"
#include "planning/NestedAutoDiff.h"

#include <stdexcept>
#include <string>

namespace variplan {

SerialArmPlanningRobot::SerialArmPlanningRobot(SerialArm arm, Eigen::VectorXd torqueLimit)
    : arm_(std::move(arm)), torqueLimit_(std::move(torqueLimit))
{
    arm_.validate();
    if (arm_.dof() > kMaxJoints)
        throw std::invalid_argument("links: the planner handles arms of up to " + std::to_string(kMaxJoints) + " joints");
    if (torqueLimit_.size() != arm_.dof())
        throw std::invalid_argument("torque_limits must have " + std::to_string(arm_.dof()) + " entries (one per joint)");
    for (Eigen::Index i = 0; i < torqueLimit_.size(); ++i)
        if (!(torqueLimit_[i] > 0) || !std::isfinite(torqueLimit_[i]))
            throw std::invalid_argument("torque_limits[" + std::to_string(i) + "] must be > 0 and finite");
}

void SerialArmPlanningRobot::coordinateBounds(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const
{
    lo.resize(dof());
    hi.resize(dof());
    for (int i = 0; i < dof(); ++i) {
        lo[i] = arm_.links[static_cast<std::size_t>(i)].jointMin;
        hi[i] = arm_.links[static_cast<std::size_t>(i)].jointMax;
    }
}

void SerialArmPlanningRobot::forceLimits(Eigen::VectorXd& lo, Eigen::VectorXd& hi) const
{
    lo = -torqueLimit_;
    hi = torqueLimit_;
}

Eigen::VectorXd SerialArmPlanningRobot::forces(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                               const Eigen::VectorXd& qdd) const
{
    return serial_detail::inverseDynamics<double>(arm_, q, qd, qdd, true);
}

namespace {
/// Derivatives for an arm of exactly N joints: fixed-size AD vectors (3N entries) keep every
/// operation off the heap (the bounded dynamic-size ones spent most of their time copying).
template <int N>
void fixedSizeDerivatives(const SerialArm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                          const Eigen::VectorXd& qdd, const Eigen::VectorXd* weights, Eigen::VectorXd& tau,
                          Eigen::MatrixXd& jac, Eigen::MatrixXd* weightedHessian)
{
    constexpr int D = 3 * N;
    using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, D, 1>>;
    serial_detail::VecX<Ad> qa(N), wa(N), va(N);
    for (int i = 0; i < N; ++i) {
        qa[i] = Ad(q[i], D, i);
        wa[i] = Ad(qd[i], D, N + i);
        va[i] = Ad(qdd[i], D, 2 * N + i);
    }
    const serial_detail::VecX<Ad> t = serial_detail::inverseDynamics<Ad>(arm, qa, wa, va, true);
    tau.resize(N);
    jac.resize(N, D);
    for (int i = 0; i < N; ++i) {
        tau[i] = t[i].value();
        jac.row(i) = t[i].derivatives().transpose();
    }
    if (!weightedHessian || !weights) return;
    // tau = M(q) qdd + c(q, qd) + g(q): affine in the accelerations with a q-only coefficient.
    const Eigen::VectorXd c = *weights;
    using Vec = Eigen::Matrix<double, N, 1>;
    *weightedHessian = accelerationAffineHessian<N>(Vec(q), Vec(qd), Vec(qdd), [&](const auto& qs, const auto& qds, const auto& qdds) {
        using S = typename std::decay_t<decltype(qs)>::Scalar;
        const serial_detail::VecX<S> f = serial_detail::inverseDynamics<S>(arm, serial_detail::VecX<S>(qs), serial_detail::VecX<S>(qds),
                                                                           serial_detail::VecX<S>(qdds), true);
        S value(0.0);
        for (int i = 0; i < N; ++i) value += c[i] * f[i];
        return value;
    });
}
}  // namespace

void SerialArmPlanningRobot::forceDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                              const Eigen::VectorXd& qdd, const Eigen::VectorXd* weights,
                                              Eigen::VectorXd& tau, Eigen::MatrixXd& jac,
                                              Eigen::MatrixXd* weightedHessian) const
{
    switch (dof()) {
    case 2: return fixedSizeDerivatives<2>(arm_, q, qd, qdd, weights, tau, jac, weightedHessian);
    case 3: return fixedSizeDerivatives<3>(arm_, q, qd, qdd, weights, tau, jac, weightedHessian);
    case 4: return fixedSizeDerivatives<4>(arm_, q, qd, qdd, weights, tau, jac, weightedHessian);
    case 5: return fixedSizeDerivatives<5>(arm_, q, qd, qdd, weights, tau, jac, weightedHessian);
    case 6: return fixedSizeDerivatives<6>(arm_, q, qd, qdd, weights, tau, jac, weightedHessian);
    default: throw std::logic_error("SerialArmPlanningRobot: unsupported joint count");  // rejected in the constructor
    }
}

}  // namespace variplan
