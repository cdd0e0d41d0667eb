#include "ik/IkSolver.h"

#include <limits>
#include <stdexcept>
#include <string>

namespace variplan {

std::string_view toString(IkStatus status)
{
    switch (status) {
    case IkStatus::Converged: return "converged";
    case IkStatus::MaxIterations: return "max-iterations";
    case IkStatus::Unreachable: return "unreachable";
    case IkStatus::NotSolved: return "not-solved";
    }
    return "unknown";
}

void IkWorkspace::resize(int dof)
{
    if (gradient.size() == dof) return;
    jacobian.resize(2, dof);
    gradient.resize(dof);
    step.resize(dof);
    trial.resize(dof);
    nullStep.resize(dof);
}

IkResult IkSolver::solve(const SerialArm& arm, const Point2& target, const IkWarmStart& start,
                         IkWorkspace& workspace) const
{
    IkResult r;
    solve(arm, target, start, workspace, r);
    return r;
}

void IkSolver::solve(const SerialArm& arm, const Point2& target, const IkWarmStart& start,
                     IkWorkspace& workspace, IkResult& r) const
{
    if (start.q.size() != arm.dof())
        throw std::invalid_argument("start configuration has " + std::to_string(start.q.size()) +
                                    " angles, the arm has " + std::to_string(arm.dof()));
    if (!target.allFinite()) throw std::invalid_argument("target point is not finite");
    workspace.resize(arm.dof());
    if (isReachable(arm, target)) {
        iterate(arm, target, start, workspace, r, std::numeric_limits<int>::max());
        return;
    }
    const Point2 reachable = closestReachablePoint(arm, target, forwardKinematics(arm, start.q));
    iterate(arm, reachable, start, workspace, r, kUnreachableIterations);
    r.status = IkStatus::Unreachable;
    r.error = (target - forwardKinematics(arm, r.q)).norm();
}

}  // namespace variplan
