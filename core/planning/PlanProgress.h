#pragma once
// Live progress of a planning solve (augmented Lagrangian or Ipopt), for a window's plots and
// status bar. The callback runs in the thread that called the solver, between iterations; the
// solve waits for it, so it must be quick (copy what it needs and return).

#include <Eigen/Core>
#include <functional>

namespace variplan {

struct PlanProgress {
    enum class Solver { AugmentedLagrangian, Ipopt, InteriorPoint };
    enum class Kind {
        Inner,  ///< every AugmentedLagrangianOptions::progressInterval inner (interior-point, DDP or L-BFGS) iterations
        Outer,  ///< at the end of an AL outer iteration (the row the history gets)
        Ipopt,  ///< one Ipopt iteration
        InteriorPoint,  ///< one iteration of VariPlan's interior-point solver (with its iterate)
    };
    Solver solver = Solver::AugmentedLagrangian;
    Kind kind = Kind::Inner;
    int outer = 0;          ///< AL outer iteration (1-based); Ipopt: 0
    int inner = 0;          ///< AL: inner iterations so far, all outer iterations; Ipopt: its iteration
    double merit = 0.0;     ///< AL: augmented Lagrangian value (scaled); Ipopt: objective
    double objective = 0.0; ///< the problem's objective at the iterate
    double travelTime = 0.0;  ///< s (AL only: Ipopt 3.11 gives no iterate in its callback)
    double cost = 0.0;        ///< the weighted time-energy cost term (AL only)
    double equalityViolation = 0.0;    ///< AL: max |c|; Ipopt: its primal infeasibility
    double inequalityViolation = 0.0;  ///< AL: max(0, d), bounds included; Ipopt: 0
    double penalty = 0.0;     ///< AL: rho; Ipopt: the barrier parameter mu
    double seconds = 0.0;     ///< since the solve began
    /// Continuation in N (solveTimeEnergy): the intervals of the coarser level being solved, its
    /// iterates not of the problem's size (no `iterate`); 0 at the finest level and without
    /// continuation. `inner` and `seconds` then count from the start of the coarsest level.
    int coarseIntervals = 0;
    /// The full variable vector z at this iterate when the solver has it (AL); null otherwise.
    /// Valid only during the call.
    const Eigen::VectorXd* iterate = nullptr;
};

using PlanProgressCallback = std::function<void(const PlanProgress&)>;

}  // namespace variplan
