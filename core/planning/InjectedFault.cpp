#include "planning/InjectedFault.h"

#include <cstdlib>
#include <limits>
#include <string>

namespace variplan {

NanHessianRobot::NanHessianRobot(std::shared_ptr<const PlanningRobot> robot, std::vector<Eigen::VectorXd> poisoned)
    : robot_(std::move(robot)), poisoned_(std::move(poisoned))
{
}

void NanHessianRobot::forceDerivatives(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                       const Eigen::VectorXd* weights, Eigen::VectorXd& tau, Eigen::MatrixXd& jacobian,
                                       Eigen::MatrixXd* weightedHessian) const
{
    robot_->forceDerivatives(q, qd, qdd, weights, tau, jacobian, weightedHessian);
    if (!weightedHessian) return;
    for (const Eigen::VectorXd& p : poisoned_)
        if ((q - p).norm() <= 1e-9 * (1.0 + p.norm())) (*weightedHessian)(0, 0) = std::numeric_limits<double>::quiet_NaN();
}

std::optional<int> injectedNanHessianStage()
{
    const char* value = std::getenv("VARIPLAN_INJECT_NAN_HESSIAN_AT_STAGE");
    if (!value || !*value) return std::nullopt;
    char* end = nullptr;
    const long k = std::strtol(value, &end, 10);
    if (*end != '\0' || k < 0 || k > 100000) return std::nullopt;
    return static_cast<int>(k);
}

std::shared_ptr<const TimeEnergyProblem> withNanHessianAtStage(const TimeEnergyProblem& problem, int stage)
{
    const Eigen::VectorXd z0 = problem.initialPoint();
    Eigen::VectorXd reintegrated;
    problem.expand(problem.controlsOf(z0), reintegrated);
    const int k = std::min(stage, problem.intervals());
    const int d = problem.dof();
    auto robot = std::make_shared<NanHessianRobot>(problem.sharedRobot(),
                                                   std::vector<Eigen::VectorXd>{z0.segment(problem.p(k), d), reintegrated.segment(problem.p(k), d)});
    return std::make_shared<TimeEnergyProblem>(robot, problem.settings());
}

}  // namespace variplan
