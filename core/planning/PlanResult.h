#pragma once
// Outcome of a planning solve, common to every NLP solver.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace variplan {

enum class PlanStatus {
    Optimal,        ///< converged to the requested tolerances
    Acceptable,     ///< stopped at a looser, still usable tolerance
    MaxIterations,  ///< iteration limit: z is the last iterate, check the violation
    Infeasible,     ///< the solver concluded the constraints cannot be met
    Failed,         ///< numerical failure (the message says which)
    Cancelled,      ///< stopped by a CancelToken: z is the last iterate reached
};
std::string toString(PlanStatus s);

/// One outer iteration of the augmented Lagrangian (the convergence history of Table 2).
struct OuterIterationRecord {
    int outer = 0;
    int inner = 0;            ///< inner iterations (interior point, DDP or L-BFGS) spent in this outer iteration
    int evaluations = 0;      ///< merit function evaluations of those iterations
    double objective = 0.0;
    double travelTime = 0.0;  ///< s
    double cost = 0.0;        ///< weighted time-energy cost sum h tau^T U tau + int w^T Q w dt (not joules)
    double work = 0.0;        ///< J, actuator work int |tau . actuator velocity| dt
    double equalityViolation = 0.0;    ///< APEq
    double inequalityViolation = 0.0;  ///< APIneq (bounds included)
    double penalty = 0.0;
    double cpuSeconds = 0.0;  ///< cumulative
};

/// One point of a solve's convergence (a PlanProgress report without its iterate): what the
/// window's Convergence plot draws, kept with the plan so that a reopened or re-shown plan shows it.
struct ConvergenceRecord {
    int solver = 0;  ///< PlanProgress::Solver as an int (0 AL, 1 Ipopt, 2 interior point)
    int inner = 0;   ///< PlanProgress::inner: the AL's inner iterations so far, else the iteration
    double objective = 0.0;
    double equalityViolation = 0.0, inequalityViolation = 0.0;
    int coarseIntervals = 0;  ///< the continuation level's N (0: the finest level)
};

struct PlanResult {
    PlanStatus status = PlanStatus::Failed;
    /// Optimal or Acceptable: z is a plan worth using (and a warm start worth giving).
    bool usable() const { return status == PlanStatus::Optimal || status == PlanStatus::Acceptable; }
    std::string message;
    Eigen::VectorXd z;
    double objective = 0.0;
    double equalityViolation = 0.0;
    double inequalityViolation = 0.0;
    int iterations = 0;        ///< Ipopt iterations, or AL outer iterations
    int innerIterations = 0;   ///< AL: total inner iterations (interior point, DDP or L-BFGS)
    /// The solver and its inner loop as run, e.g. "AL, stagewise Newton (DDP) inner loop" or "Ipopt".
    std::string method;
    double seconds = 0.0;
    std::vector<OuterIterationRecord> history;
    /// Lagrange multiplier estimates at z in the problem's own terms (grad f + sum_i y_i grad g_i +
    /// yz = 0 at a KKT point): one per constraint row (constraintMultipliers) and one per variable
    /// (boundMultipliers: > 0 at an upper bound, < 0 at a lower). The AL fills them (0 for the rows
    /// and variables its recursion and projection keep exactly); a warm start takes them back.
    Eigen::VectorXd constraintMultipliers, boundMultipliers;
    double finalPenalty = 0.0;  ///< AL: the penalty parameter rho at the end
    /// Every progress report of the solve, in order (run/ProjectRuns.h runPlan records them).
    std::vector<ConvergenceRecord> convergence;
};

}  // namespace variplan
