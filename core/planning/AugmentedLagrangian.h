#pragma once
// Khoukhi et al.'s (2005) augmented Lagrangian (eq. 85-86/97, Fig. 8) on an NlpProblem, with an L-BFGS inner
// loop and a LANCELOT-style outer loop (Conn-Gould-Toint; Nocedal & Wright, Algorithm 17.4):
//   L_A = f + sum_eq (lambda c + rho/2 c^2) + sum_ineq 1/(2 rho) (max(0, nu + rho d)^2 - nu^2),
// for equalities c = 0 and one-sided inequalities d <= 0 (constraint bounds and variable bounds
// both become such rows; rho is the penalty, the inverse of LANCELOT's mu).
// Outer rule: if the violation meets the current tolerance eta, update the multipliers and
// tighten eta and the inner tolerance omega; otherwise keep the multipliers, raise rho and
// reset eta, omega from the new rho. Rows and objective are scaled by min(1, 100 / |grad|_inf)
// at the initial point (as Ipopt does), so rho means the same for newtons and metres.

#include "planning/Lbfgs.h"
#include "common/CancelToken.h"
#include "planning/NlpProblem.h"
#include "planning/PlanProgress.h"
#include "planning/PlanResult.h"

#include <functional>
#include <string>

namespace variplan {

struct AugmentedLagrangianOptions {
    double initialPenalty = 1e3;       ///< rho_0 (10 lets h_k run negative on Khoukhi et al. (2005) before the bounds bite)
    double penaltyIncrease = 10.0;     ///< rho <- factor * rho when the violation is too large
    double maxPenalty = 1e12;
    double initialFeasibilityExponent = 0.1;  ///< eta_0 = rho_0^-alpha_eta (N&W: 0.1)
    double feasibilityExponent = 0.9;         ///< eta <- eta / rho^beta_eta on success (N&W: 0.9)
    double optimalityExponent = 1.0;          ///< omega <- omega / rho^beta_omega (N&W: 1)
    double feasibilityTolerance = 1e-6;       ///< eta*: final violation (scaled rows)
    double optimalityTolerance = 1e-5;        ///< omega*: final inner gradient norm
    int maxOuterIterations = 50;
    /// Stop (acceptable) once feasible and the objective changed by less than this, relative,
    /// over two consecutive outer iterations: the inner loop rarely meets omega* exactly.
    double stationaryTolerance = 1e-7;
    /// On a DecoupledNlp, iterate on the controls (v_k, h_k) only, states by the recursion (the
    /// paper's decoupled model); otherwise, or when false, on all variables.
    bool decoupled = true;
    /// The inner loop that minimises L_A for fixed multipliers:
    /// Stagewise - stagewise Newton / DDP on the controls (StagewiseNewton.h) where the problem is
    ///             a StagewiseNlp whose rows stay within a stage (else L-BFGS);
    /// Lbfgs     - L-BFGS, the paper's inner loop (eq. 102-103), with the preconditioner below;
    /// InteriorPoint - the interior point (InteriorPointSolver.h) on L_A over all the variables,
    ///             the recursion and the rows spanning the stages kept as its constraints, every
    ///             bound a barrier (AugmentedLagrangianSubproblem.h), where the problem is a
    ///             StagewiseNlp with a Hessian (else as Stagewise): no single-shooting lottery;
    ///             where its factorisation breaks down the solve starts again with the DDP.
    enum class InnerSolver { Stagewise, Lbfgs, InteriorPoint };
    /// The interior point by default since 2026-12-24: over `variplan-bench ensemble` every member of
    /// every row within 0.1 % of Ipopt, worst / median <= 1.8; the DDP (continued) missed 0.1 % on
    /// the passage at N = 100 and the arm at N = 10, worst / median up to 14 (docs/benchmarks.md).
    InnerSolver innerSolver = InnerSolver::InteriorPoint;
    /// Stagewise inner loop: iteration cap per outer iteration.
    int stagewiseMaxIterations = 500;
    /// DDP line search: trial points get the merit alone, the accepted one its gradient too.
    bool valueOnlyTrials = true;
    /// Inner iterations over the whole solve (0 = 20 x the inner loop's cap per outer iteration:
    /// 10000 for DDP, 40000 for L-BFGS). The outer cap times the inner one multiplies into hours at
    /// large N (50 x 500 DDP iterations of ~25 us per interval at N = 10^5); the solve stops with
    /// MaxIterations once this is spent (Acceptable when it stopped feasible). Measured needs:
    /// seed001-passage N = 30 5962 (the most of the seed scenarios; 10 x was too tight for it),
    /// hexapod N = 30 2243, seed001-line N = 100 with L-BFGS 7386.
    int maxTotalInnerIterations = 0;
    int resolvedTotalInnerIterations() const;
    /// solveTimeEnergy only: continuation in N (Continuation.h) down to about this many intervals
    /// (0 = off, every solve cold from the trapezoidal profile). On by default since it carries the
    /// multipliers and a coarse level that fails ends it: over ensembles of nearly identical
    /// problems (`variplan-bench ensemble`, docs/benchmarks.md "Over ensembles") it takes the DDP's lottery away on seed001-line
    /// and the arm (no inner budget spent, every member at Ipopt's optimum) and steadies the passage
    /// case (+0.03 % every time). solveWithAugmentedLagrangian ignores it (the paper's method, as
    /// `reproduce seed001-table2` runs it), and so does the interior-point inner loop (no lottery to
    /// take away: each level would be one more whole solve).
    int continuationIntervals = 10;
    /// L-BFGS's initial inverse Hessian, rebuilt at the start of every outer iteration:
    /// Newton   - the merit function's Newton matrix at the inner start point: the problem's exact
    ///            Lagrangian Hessian with the penalty's multipliers plus rho J^T J over the active
    ///            rows (Gauss-Newton, the recursion's own curvature left out), shifted until
    ///            positive definite and factorised (sparse on all variables; dense S^T H S on the
    ///            controls of a decoupled problem, S = dz/du);
    /// Diagonal - the merit function's curvature along each variable by central differences;
    /// None     - gamma I (plain L-BFGS).
    enum class Preconditioner { None, Diagonal, Newton };
    Preconditioner preconditioner = Preconditioner::Newton;
    /// Inner iterations between rebuilds of the Newton matrix (0 = max(5, n^2 / 400) for n solver
    /// variables: measured on seed001-line, 20 at N = 30 and ~200 at N = 100 are the fastest).
    int newtonRefreshInterval = 0;
    /// Beyond this many controls the dense Newton matrix (O(n^3)) gives way to the diagonal one.
    int newtonMaxVariables = 1200;
    /// Carry L-BFGS's curvature pairs from one outer iteration to the next.
    bool keepInnerMemory = false;  // measured: no faster on seed001-line (N = 10 .. 100)
    /// Typical magnitude of each solver variable (overrides the automatic preconditioner).
    Eigen::VectorXd variableScale;
    /// Warm start (a full variable vector); empty = the problem's initial point.
    Eigen::VectorXd start;
    /// Warm-start multipliers, as a PlanResult reports them (constraintMultipliers, boundMultipliers
    /// of a solve of a problem with the same rows and variables); empty = zero. Unscaled, so they
    /// carry over whatever scaling this solve picks at its own start point.
    Eigen::VectorXd startConstraintMultipliers, startBoundMultipliers;
    /// Its gradientTolerance is overridden by omega_k each outer iteration. The stall test stops
    /// an inner loop that gained less than 1e-7 relative over 100 iterations: on seed001-line at
    /// N = 100 the inner loop otherwise ran to its 2000-iteration cap in every outer iteration
    /// (measured: 61 s -> 15 s, same optimum within 0.01 %; N <= 30 and the arm unchanged).
    LbfgsOptions inner = stallingInnerOptions();
    static LbfgsOptions stallingInnerOptions()
    {
        LbfgsOptions l;
        l.stallWindow = 100;
        l.stallTolerance = 1e-7;
        return l;
    }
    /// Fills travel time / cost / work of a history record from an iterate (problem-specific);
    /// also used for the progress reports' travelTime and cost.
    std::function<void(const Eigen::VectorXd&, OuterIterationRecord&)> describe;
    /// Live progress (see PlanProgress): after every `progressInterval` inner iterations and at
    /// the end of every outer iteration, in the calling thread. Inner reports evaluate the
    /// problem's rows once more at the iterate (a few per cent at the default interval).
    PlanProgressCallback progress;
    int progressInterval = 10;
    /// Checked before every inner iteration: the solve then returns within one iteration with the
    /// last iterate and PlanStatus::Cancelled.
    const CancelToken* cancel = nullptr;

    /// Throws std::invalid_argument naming the field ("al.initial_penalty must be > 0").
    void validate() const;
};

std::string toString(AugmentedLagrangianOptions::InnerSolver s);  ///< "ddp", "lbfgs", "ipm"
AugmentedLagrangianOptions::InnerSolver innerSolverFromString(const std::string& name);  ///< throws, naming the choices

PlanResult solveWithAugmentedLagrangian(const NlpProblem& problem, const AugmentedLagrangianOptions& options = {});

}  // namespace variplan
