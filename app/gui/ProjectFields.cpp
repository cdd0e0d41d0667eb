#include "ProjectFields.h"

namespace variplan::gui {

const std::vector<ProjectField>& solverFields()
{
    static const std::vector<ProjectField> f{
        memberField("planner.al.initial_penalty", "AL: initial penalty ρ₀", "", 1, "rho_0", [](Project& p) -> double& { return p.planner.al.initialPenalty; }),
        memberField("planner.al.penalty_increase", "AL: penalty increase", "", 1, "rho <- factor rho (> 1)", [](Project& p) -> double& { return p.planner.al.penaltyIncrease; }),
        memberField("planner.al.max_penalty", "AL: max penalty", "", 1, "rho stops growing here", [](Project& p) -> double& { return p.planner.al.maxPenalty; }),
        memberField("planner.al.feasibility_tolerance", "AL: feasibility tolerance", "", 1, "eta*", [](Project& p) -> double& { return p.planner.al.feasibilityTolerance; }),
        memberField("planner.al.optimality_tolerance", "AL: optimality tolerance", "", 1, "omega*", [](Project& p) -> double& { return p.planner.al.optimalityTolerance; }),
        memberField("planner.al.max_outer_iterations", "AL: outer iterations", "", 1, "Limit", [](Project& p) -> int& { return p.planner.al.maxOuterIterations; }, "", true),
        memberField("planner.al.continuation_intervals", "AL: continuation from N", "", 1, "Coarsest level of the continuation in N (0 = off; the ddp and lbfgs inner loops: the ipm one needs none)", [](Project& p) -> int& { return p.planner.al.continuationIntervals; }, "", true),
        memberField("planner.al.max_stagewise_iterations", "AL: inner iterations", "", 1, "Per outer iteration (the ipm and ddp inner loops)", [](Project& p) -> int& { return p.planner.al.stagewiseMaxIterations; }, "", true),
        memberField("planner.al.max_total_inner_iterations", "AL: inner iteration budget", "", 1, "Inner iterations over the whole solve (0 = 20 x the per-outer cap)", [](Project& p) -> int& { return p.planner.al.maxTotalInnerIterations; }, "", true),
        memberField("planner.al.max_inner_iterations", "AL: L-BFGS iterations", "", 1, "Per outer iteration", [](Project& p) -> int& { return p.planner.al.inner.maxIterations; }, "", true),
        memberField("planner.al.lbfgs_memory", "AL: L-BFGS memory", "pairs", 1, "Stored (s, y) pairs", [](Project& p) -> int& { return p.planner.al.inner.memory; }, "", true),
        memberField("planner.interior_point.tolerance", "Interior point: tolerance", "", 1, "On the scaled optimality error (as Ipopt's tol)", [](Project& p) -> double& { return p.planner.interiorPoint.tolerance; }),
        memberField("planner.interior_point.constraint_tolerance", "Interior point: constraint tolerance", "", 1, "On the largest row violation, in the rows' SI units", [](Project& p) -> double& { return p.planner.interiorPoint.constraintTolerance; }),
        memberField("planner.interior_point.max_iterations", "Interior point: iterations", "", 1, "Limit", [](Project& p) -> int& { return p.planner.interiorPoint.maxIterations; }, "", true),
        memberField("planner.ipopt.tolerance", "Ipopt: tol", "", 1, "Ipopt's tol", [](Project& p) -> double& { return p.planner.ipopt.tolerance; }),
        memberField("planner.ipopt.constraint_tolerance", "Ipopt: constr_viol_tol", "", 1, "Ipopt's constr_viol_tol", [](Project& p) -> double& { return p.planner.ipopt.constraintTolerance; }),
        memberField("planner.ipopt.max_iterations", "Ipopt: max_iter", "", 1, "Ipopt's max_iter", [](Project& p) -> int& { return p.planner.ipopt.maxIterations; }, "", true),
    };
    return f;
}

}  // namespace variplan::gui
