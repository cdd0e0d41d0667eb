#include "planning/AugmentedLagrangian.h"

#include "planning/NonFiniteEvaluation.h"

#include "planning/AugmentedLagrangianSubproblem.h"
#include "planning/InteriorPointSolver.h"

#include "planning/LagrangianModel.h"
#include "planning/StagewiseNewton.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

namespace variplan {

std::string toString(AugmentedLagrangianOptions::InnerSolver s)
{
    switch (s) {
    case AugmentedLagrangianOptions::InnerSolver::Lbfgs: return "lbfgs";
    case AugmentedLagrangianOptions::InnerSolver::InteriorPoint: return "ipm";
    case AugmentedLagrangianOptions::InnerSolver::Stagewise: break;
    }
    return "ddp";
}

AugmentedLagrangianOptions::InnerSolver innerSolverFromString(const std::string& name)
{
    if (name == "ddp") return AugmentedLagrangianOptions::InnerSolver::Stagewise;
    if (name == "lbfgs") return AugmentedLagrangianOptions::InnerSolver::Lbfgs;
    if (name == "ipm") return AugmentedLagrangianOptions::InnerSolver::InteriorPoint;
    throw std::invalid_argument("unknown inner solver '" + name + "' (ddp, lbfgs or ipm)");
}

int AugmentedLagrangianOptions::resolvedTotalInnerIterations() const
{
    if (maxTotalInnerIterations > 0) return maxTotalInnerIterations;
    const long long perOuter = innerSolver == InnerSolver::Lbfgs ? inner.maxIterations : stagewiseMaxIterations;
    return static_cast<int>(std::min<long long>(20 * perOuter, std::numeric_limits<int>::max()));
}

void AugmentedLagrangianOptions::validate() const
{
    auto positive = [](double v, const char* field) {
        if (!(v > 0) || !std::isfinite(v)) throw std::invalid_argument(std::string(field) + " must be > 0");
    };
    positive(initialPenalty, "al.initial_penalty");
    if (!(penaltyIncrease > 1) || !std::isfinite(penaltyIncrease)) throw std::invalid_argument("al.penalty_increase must be > 1");
    if (!(maxPenalty >= initialPenalty)) throw std::invalid_argument("al.max_penalty must be >= al.initial_penalty");
    positive(feasibilityTolerance, "al.feasibility_tolerance");
    positive(optimalityTolerance, "al.optimality_tolerance");
    positive(stationaryTolerance, "al.stationary_tolerance");
    if (maxOuterIterations < 1) throw std::invalid_argument("al.max_outer_iterations must be >= 1");
    if (inner.maxIterations < 1) throw std::invalid_argument("al.max_inner_iterations must be >= 1");
    if (inner.memory < 1) throw std::invalid_argument("al.lbfgs_memory must be >= 1");
    if (progressInterval < 1) throw std::invalid_argument("al.progress_interval must be >= 1");
    if (continuationIntervals < 0) throw std::invalid_argument("al.continuation_intervals must be >= 0");
    if (stagewiseMaxIterations < 1) throw std::invalid_argument("al.max_stagewise_iterations must be >= 1");
    if (maxTotalInnerIterations < 0) throw std::invalid_argument("al.max_total_inner_iterations must be >= 0 (0 = automatic)");
}

namespace {
PlanResult augmentedLagrangian(const NlpProblem& problem, const AugmentedLagrangianOptions& o, std::chrono::steady_clock::time_point t0);
}  // namespace

PlanResult solveWithAugmentedLagrangian(const NlpProblem& problem, const AugmentedLagrangianOptions& o)
{
    o.validate();
    const auto t0 = std::chrono::steady_clock::now();
    try {
        PlanResult r = augmentedLagrangian(problem, o, t0);
        // Where the interior point's factorisation breaks down (no shift gives the right inertia; it
        // did on seed001-line with the leg-vertical type-2 condition at N = 30 until the zero-pivot
        // test trusted the dual shift's pivots) the DDP inner loop solves it, from the same start, and
        // says so.
        if (r.status == PlanStatus::Failed && o.innerSolver == AugmentedLagrangianOptions::InnerSolver::InteriorPoint &&
            r.message.find(kWrongInertia) != std::string::npos) {
            // Within what is left of the inner budget; the iterations spent before count.
            AugmentedLagrangianOptions ddp = o;
            ddp.innerSolver = AugmentedLagrangianOptions::InnerSolver::Stagewise;
            ddp.maxTotalInnerIterations = std::max(1, o.resolvedTotalInnerIterations() - r.innerIterations);
            PlanResult again = augmentedLagrangian(problem, ddp, t0);
            again.innerIterations += r.innerIterations;
            again.method += " (the DDP after the interior point failed)";
            again.message += "; first " + r.message;
            again.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            return again;
        }
        return r;
    } catch (const NonFiniteEvaluation& e) {
        // The model broke down at some iterate: stop there and say where (the stage and the state).
        PlanResult result;
        result.status = PlanStatus::Failed;
        result.message = e.what();
        result.method = "AL";
        result.z = o.start.size() == problem.variableCount() ? o.start : problem.initialPoint();
        result.equalityViolation = result.inequalityViolation = std::numeric_limits<double>::infinity();
        result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return result;
    }
}

namespace {
// The warm inner solves' barrier and push (Ipopt's mu_init, bound_push), from the ensembles
// (`variplan-bench ensemble --solvers al-ipm`, the notebook cited below): 1e-4 / 1e-5 the fastest with
// every member within 0.1 % and worst/median <= 1.8; 1e-3 / 1e-4 left arm N = 30 at 2.4, the cold
// 0.1 / 1e-2 up to 3x slower (seed001-line N = 100: 0.77 s against 0.39 s).
constexpr double kWarmBarrier = 1e-4, kWarmBoundPush = 1e-5;

/// What one inner solve by the interior point did: L-BFGS's record, why it failed (empty when it did
/// not) and whether with its constraints violated, and its multipliers (the kept rows', the bounds')
/// in the merit's terms, for the result's estimates.
struct InteriorPointInnerSolve {
    LbfgsResult record;
    std::string failure;
    bool infeasible = false;
    Eigen::VectorXd rowMultipliers, boundMultipliers;
};

/// The interior point on the AL's inner problem at x, in place: to the AL's tolerance of this outer
/// iteration, from x (warm -- after the first outer iteration, or from a warm start, x is near the
/// next solution -- the barrier begins small and x stays close to its bounds: a cold barrier of 0.1
/// pulled it back to the middle, docs/notebook/2026-12-24-e-al-on-the-interior-point.md). A solve is
/// taken when it met its own constraints (the recursion, the forces and limits) within the AL's
/// feasibility tolerance -- an *acceptable* one at 1e-2 would leave the AL raising a penalty that
/// cannot mend them -- and, stopped by its cap, lowered the merit; otherwise x stays.
InteriorPointInnerSolve minimizeWithInteriorPoint(const AugmentedLagrangianSubproblem& subproblem, LagrangianModel& model,
                                                  double rho, Eigen::VectorXd& x, double tolerance, int maxIterations, bool warm,
                                                  double feasibility, const CancelToken* cancel, const PlanProgressCallback& progress)
{
    InteriorPointOptions io;
    io.tolerance = tolerance;
    io.maxIterations = std::max(1, maxIterations);
    io.start = x;
    if (warm) {
        io.initialBarrier = kWarmBarrier;
        io.boundPush = kWarmBoundPush;
    }
    io.cancel = cancel;
    io.progress = progress;
    const PlanResult ir = solveWithInteriorPoint(subproblem, io);
    InteriorPointInnerSolve out;
    LbfgsResult& lr = out.record;
    lr.iterations = ir.iterations;
    lr.evaluations = ir.iterations;  // one evaluation with derivatives per iteration, trials aside
    lr.cancelled = ir.status == PlanStatus::Cancelled;
    lr.converged = ir.status == PlanStatus::Optimal;
    const bool kept = ir.z.allFinite() && std::max(ir.equalityViolation, ir.inequalityViolation) <= feasibility;
    Eigen::VectorXd gradient;
    const double before = model.valueFull(x, gradient, rho);
    const bool capped = ir.status == PlanStatus::MaxIterations && kept && model.valueFull(ir.z, gradient, rho) < before;
    if ((ir.usable() && kept) || capped || (lr.cancelled && ir.z.allFinite())) {
        x = ir.z;
        out.rowMultipliers = ir.constraintMultipliers;
        out.boundMultipliers = ir.boundMultipliers;
    } else if (ir.usable() || ir.status == PlanStatus::MaxIterations || lr.cancelled)
        lr.lineSearchFailed = true;  // no progress: the outer loop's test says so
    else {
        out.failure = ir.message;
        // Its restoration found no less infeasible point where its own constraints were still
        // violated: the AL says "likely infeasible", as it does when its penalty stops helping. Any
        // other failure (a NaN in the model, a factorisation that broke down) is a failure.
        out.infeasible = (ir.status == PlanStatus::Infeasible || ir.message.find(kRestorationFoundNoBetterPoint) != std::string::npos) &&
                         std::max(ir.equalityViolation, ir.inequalityViolation) > feasibility;
    }
    lr.gradientNorm = lr.converged ? tolerance : std::numeric_limits<double>::infinity();
    lr.value = model.valueFull(x, gradient, rho);
    return out;
}

PlanResult augmentedLagrangian(const NlpProblem& problem, const AugmentedLagrangianOptions& o, std::chrono::steady_clock::time_point t0)
{
    // The interior point as the inner loop works on all the variables, the rows it keeps out of the merit.
    const auto* stagewiseProblem = dynamic_cast<const StagewiseNlp*>(&problem);
    const bool wholeTrajectory =
        o.innerSolver == AugmentedLagrangianOptions::InnerSolver::InteriorPoint && stagewiseProblem && problem.hasHessian();
    const std::vector<bool> kept = wholeTrajectory ? AugmentedLagrangianSubproblem::keptRows(*stagewiseProblem) : std::vector<bool>();
    const auto* decoupled = o.decoupled && !wholeTrajectory ? dynamic_cast<const DecoupledNlp*>(&problem) : nullptr;
    LagrangianModel model(problem, decoupled, wholeTrajectory ? &kept : nullptr);
    std::unique_ptr<AugmentedLagrangianSubproblem> subproblem;
    if (wholeTrajectory) subproblem = std::make_unique<AugmentedLagrangianSubproblem>(*stagewiseProblem, model, kept);
    Eigen::VectorXd keptRowMultipliers, keptBoundMultipliers;  // the last inner solve's, in the merit's terms
    PlanResult result;
    Eigen::VectorXd x = o.start.size() == 0 ? model.initialPoint()
                                            : (decoupled ? decoupled->controlsOf(o.start) : o.start);
    if (o.startConstraintMultipliers.size() > 0 || o.startBoundMultipliers.size() > 0) {
        if ((o.startConstraintMultipliers.size() > 0 && o.startConstraintMultipliers.size() != problem.constraintCount()) ||
            (o.startBoundMultipliers.size() > 0 && o.startBoundMultipliers.size() != problem.variableCount()))
            throw std::invalid_argument("warm-start multipliers must match the problem's rows and variables");
        model.setMultipliers(o.startConstraintMultipliers, o.startBoundMultipliers);
    }
    double rho = o.initialPenalty;
    double omega = 1.0 / rho;
    double eta = std::pow(rho, -o.initialFeasibilityExponent);
    result.status = PlanStatus::MaxIterations;
    result.message = "outer iteration limit reached";
    LbfgsMemory memory;
    NewtonPreconditioner newton;
    int stalledRaises = 0;
    double violationAtLastRaise = std::numeric_limits<double>::infinity();
    using Preconditioner = AugmentedLagrangianOptions::Preconditioner;
    // The dense reduced Newton matrix costs O(n^3) per rebuild: rebuilt every n^2/400 inner
    // iterations (deterministic, unlike a timing rule), and not used beyond newtonMaxVariables.
    const auto n = static_cast<double>(x.size());
    const bool useNewton = o.preconditioner == Preconditioner::Newton && (!decoupled || n <= o.newtonMaxVariables);
    const int refreshInterval = o.newtonRefreshInterval > 0 ? o.newtonRefreshInterval
                                                            : std::max(5, static_cast<int>(n * n / 400.0));
    auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    // One progress report; `rec` carries the problem's objective, violations, time and cost.
    auto report = [&](PlanProgress::Kind kind, int outer, int inner, double merit, const OuterIterationRecord& rec,
                      const Eigen::VectorXd& z) {
        PlanProgress pr;
        pr.kind = kind;
        pr.outer = outer;
        pr.inner = inner;
        pr.merit = merit;
        pr.objective = rec.objective;
        pr.travelTime = rec.travelTime;
        pr.cost = rec.cost;
        pr.equalityViolation = rec.equalityViolation;
        pr.inequalityViolation = rec.inequalityViolation;
        pr.penalty = rec.penalty;
        pr.seconds = seconds();
        pr.iterate = &z;
        o.progress(pr);
    };
    // The interior point's inner loop asked for where the problem has no stages or Hessian: DDP.
    const bool stagewise = o.innerSolver != AugmentedLagrangianOptions::InnerSolver::Lbfgs && !wholeTrajectory && model.stagewise();
    result.method = wholeTrajectory ? "AL, interior-point inner loop (all variables)"
                    : stagewise     ? "AL, stagewise Newton (DDP) inner loop"
                              : "AL, L-BFGS inner loop (" + std::string(useNewton ? "Newton" : o.preconditioner == Preconditioner::None ? "no" : "diagonal") +
                                    " preconditioner)";
    auto describeIterate = [&](const Eigen::VectorXd& z, double penalty) {
        OuterIterationRecord rec;
        rec.objective = problem.objective(z);
        const Violation v = constraintViolation(problem, z);
        rec.equalityViolation = v.equality;
        rec.inequalityViolation = std::max(v.inequality, v.bounds);
        rec.penalty = penalty;
        if (o.describe) o.describe(z, rec);
        return rec;
    };
    const int innerBudget = o.resolvedTotalInnerIterations();
    for (int outer = 1; outer <= o.maxOuterIterations; ++outer) {
        if (o.cancel && o.cancel->isCancelled()) {
            result.status = PlanStatus::Cancelled;
            result.message = "cancelled";
            break;
        }
        const int innerLeft = innerBudget - result.innerIterations;
        if (innerLeft <= 0) {
            result.status = PlanStatus::MaxIterations;
            result.message = "the inner iteration budget (" + std::to_string(innerBudget) + " over the solve, al.max_total_inner_iterations) is spent";
            break;
        }
        LbfgsOptions inner = o.inner;
        inner.maxIterations = std::min(inner.maxIterations, innerLeft);
        inner.cancel = o.cancel;
        if (o.progress) {
            const int innerBefore = result.innerIterations;
            inner.progressInterval = std::max(1, o.progressInterval);
            inner.progress = [&, outer, innerBefore](int iteration, double merit, const Eigen::VectorXd& y) {
                const Eigen::VectorXd z = model.toFull(y);
                report(PlanProgress::Kind::Inner, outer, innerBefore + iteration, merit, describeIterate(z, rho), z);
            };
        }
        inner.gradientTolerance = std::max(omega, o.optimalityTolerance);
        model.solverBounds(inner.lower, inner.upper);
        LbfgsResult lr;
        if (wholeTrajectory) {
            subproblem->setPenalty(rho);
            const int innerBefore = result.innerIterations;
            PlanProgressCallback progress;
            if (o.progress)
                progress = [&, outer, innerBefore](const PlanProgress& p) {
                    if (p.iterate && p.inner % std::max(1, o.progressInterval) == 0)
                        report(PlanProgress::Kind::Inner, outer, innerBefore + p.inner, p.merit, describeIterate(*p.iterate, rho), *p.iterate);
                };
            // From a warm start (a re-plan), the final tolerance at once: its point is nearly optimal.
            const double tolerance = o.start.size() > 0 ? o.optimalityTolerance : inner.gradientTolerance;
            InteriorPointInnerSolve solve = minimizeWithInteriorPoint(*subproblem, model, rho, x, tolerance,
                                                                      std::min(o.stagewiseMaxIterations, innerLeft),
                                                                      outer > 1 || o.start.size() > 0, o.feasibilityTolerance, o.cancel, progress);
            lr = solve.record;
            if (solve.rowMultipliers.size() > 0) {
                keptRowMultipliers = std::move(solve.rowMultipliers);
                keptBoundMultipliers = std::move(solve.boundMultipliers);
            }
            if (!solve.failure.empty()) {
                result.innerIterations += lr.iterations;
                result.iterations = outer;
                result.status = solve.infeasible ? PlanStatus::Infeasible : PlanStatus::Failed;
                result.message = "outer iteration " + std::to_string(outer) + ": the interior-point inner loop " +
                                 (solve.infeasible ? "stopped with its constraints violated: likely infeasible (" : "failed (") +
                                 solve.failure + ")";
                break;
            }
        } else if (stagewise) {
            StagewiseModel m;
            m.intervals = model.stagewise()->stageCount();
            m.dof = model.stagewise()->stageDof();
            m.value = [&](const Eigen::VectorXd& y, Eigen::VectorXd& g) { return model.value(y, g, rho); };
            m.expand = [&](const Eigen::VectorXd& y, StageExpansion& e) { model.stageExpansion(y, rho, e); };
            if (o.valueOnlyTrials) m.merit = [&](const Eigen::VectorXd& y) { return model.meritOnly(y, rho); };
            StagewiseOptions so;
            so.maxIterations = std::min(o.stagewiseMaxIterations, innerLeft);
            so.gradientTolerance = inner.gradientTolerance;
            so.lower = inner.lower;
            so.upper = inner.upper;
            so.cancel = o.cancel;
            so.progress = inner.progress;
            so.progressInterval = inner.progressInterval;
            lr = minimizeStagewise(m, x, so);
        } else if (o.variableScale.size() == x.size()) inner.scale = o.variableScale;
        else if (useNewton && model.factorizeNewton(x, rho, newton)) {
            inner.initialInverseHessian = [&newton](const Eigen::VectorXd& q, const std::vector<bool>& free,
                                                    Eigen::VectorXd& r) { return newton.apply(q, free, r); };
            inner.refreshInterval = refreshInterval;
            inner.refreshInitialInverseHessian = [&](const Eigen::VectorXd& y) { model.factorizeNewton(y, rho, newton); };
        } else if (o.preconditioner != Preconditioner::None) {
            // Scale each variable by 1/sqrt of the merit function's curvature along it (central
            // differences of the gradient): an automatic diagonal preconditioner for L-BFGS.
            // It costs 2n gradients (seconds at N = 1000), so it watches the cancel token too.
            Eigen::VectorXd gp(x.size()), gm(x.size());
            inner.scale.resize(x.size());
            for (Eigen::Index i = 0; i < x.size(); ++i) {
                if (i % 8 == 0 && o.cancel && o.cancel->isCancelled()) break;
                const double h = 1e-6 * std::max(1.0, std::abs(x[i]));
                Eigen::VectorXd xp = x, xm = x;
                xp[i] += h;
                xm[i] -= h;
                model.value(xp, gp, rho);
                model.value(xm, gm, rho);
                const double curvature = std::abs(gp[i] - gm[i]) / (2 * h);
                inner.scale[i] = 1.0 / std::sqrt(std::max(curvature, 1e-12));
            }
            inner.scale /= inner.scale.maxCoeff();
            if (o.cancel && o.cancel->isCancelled()) {
                result.status = PlanStatus::Cancelled;
                result.message = "cancelled during outer iteration " + std::to_string(outer) + " (preconditioner)";
                break;
            }
        }
        if (!stagewise && !wholeTrajectory) {
            if (!o.keepInnerMemory) memory.clear();  // secant pairs stay valid whatever the preconditioner
            lr = minimizeLbfgs([&](const Eigen::VectorXd& y, Eigen::VectorXd& g) { return model.value(y, g, rho); }, x, inner,
                               &memory);
        }
        result.innerIterations += lr.iterations;
        const Eigen::VectorXd z = model.toFull(x);

        OuterIterationRecord rec = describeIterate(z, rho);
        rec.outer = outer;
        rec.inner = lr.iterations;
        rec.evaluations = lr.evaluations;
        rec.cpuSeconds = seconds();
        result.history.push_back(rec);
        result.iterations = outer;
        if (o.progress) report(PlanProgress::Kind::Outer, outer, result.innerIterations, lr.value, rec, z);
        if (lr.cancelled) {
            result.status = PlanStatus::Cancelled;
            result.message = "cancelled during outer iteration " + std::to_string(outer);
            break;
        }

        if (!x.allFinite()) {
            result.status = PlanStatus::Failed;
            result.message = "the iterate became non-finite";
            break;
        }
        // Done only when the unscaled rows meet the tolerance too: on the scaled rows alone a
        // force row scaled by 1/50 was accepted 50 times looser than asked. When the scaled rows
        // are within it and the unscaled are not, the penalty rises (multiplier updates alone
        // circled at 2e-5 on the serial arm for dozens of outer iterations; measured: 57 s ->
        // 31 s at N = 30, and the same result as testing the unscaled rows throughout on seed001-line).
        const double viol = model.violation(x);
        const bool feasible = std::max({viol, rec.equalityViolation, rec.inequalityViolation}) <= o.feasibilityTolerance;
        if (viol <= eta && !(viol <= o.feasibilityTolerance && !feasible)) {
            if (feasible && lr.gradientNorm <= o.optimalityTolerance) {
                result.status = PlanStatus::Optimal;
                result.message = "converged: violation and optimality within tolerance";
                break;
            }
            const std::size_t h = result.history.size();
            const bool stationary = h >= 3 && [&] {
                for (std::size_t j = h - 2; j < h; ++j)
                    if (std::abs(result.history[j].objective - result.history[j - 1].objective) >
                        o.stationaryTolerance * std::max(1.0, std::abs(result.history[j].objective)))
                        return false;
                return true;
            }();
            if (feasible && stationary) {
                result.status = PlanStatus::Acceptable;
                result.message = "feasible; objective stationary over the last outer iterations";
                break;
            }
            if (feasible && (wholeTrajectory ? lr.lineSearchFailed : lr.iterations == 0)) {
                // Feasible, and the inner loop can no longer improve (line search exhausted).
                result.status = PlanStatus::Acceptable;
                result.message = "feasible; no further progress at the inner tolerance";
                break;
            }
            model.updateMultipliers(x, rho);
            eta = std::max(eta / std::pow(rho, o.feasibilityExponent), o.feasibilityTolerance);
            omega = std::max(omega / std::pow(rho, o.optimalityExponent), o.optimalityTolerance);
        } else {
            // Infeasible when raising the penalty no longer reduces the violation: three raises
            // in a row that each gained less than 1 % (the limit rho_max alone took minutes).
            stalledRaises = viol > 0.99 * violationAtLastRaise ? stalledRaises + 1 : 0;
            violationAtLastRaise = viol;
            if (stalledRaises >= 3) {
                result.status = PlanStatus::Infeasible;
                result.message = "the violation stopped decreasing as the penalty grew: likely infeasible";
                break;
            }
            if (rho >= o.maxPenalty) {
                result.status = PlanStatus::Infeasible;
                result.message = "the penalty reached its limit with the constraints still violated: likely infeasible";
                break;
            }
            rho = std::min(o.maxPenalty, rho * o.penaltyIncrease);
            eta = std::pow(rho, -o.initialFeasibilityExponent);
            omega = 1.0 / rho;
        }
    }
    result.z = model.toFull(x);
    model.multiplierEstimates(x, rho, result.constraintMultipliers, result.boundMultipliers);
    if (wholeTrajectory && keptRowMultipliers.size() == static_cast<Eigen::Index>(subproblem->keptRowCount())) {
        // The rows and bounds the interior point kept have its multipliers, not the merit's (none).
        for (int i = 0; i < subproblem->keptRowCount(); ++i)
            result.constraintMultipliers[subproblem->keptRow(i)] = keptRowMultipliers[i] / model.objectiveScale();
        if (keptBoundMultipliers.size() == result.boundMultipliers.size()) result.boundMultipliers = keptBoundMultipliers / model.objectiveScale();
    }
    result.finalPenalty = rho;
    const Eigen::VectorXd& z = result.z;
    result.objective = problem.objective(z);
    const Violation v = constraintViolation(problem, z);
    result.equalityViolation = v.equality;
    result.inequalityViolation = std::max(v.inequality, v.bounds);
    if (result.status == PlanStatus::MaxIterations && v.max() <= 1e-6) {
        result.status = PlanStatus::Acceptable;
        result.message = result.innerIterations >= innerBudget ? "inner iteration budget spent at a feasible point"
                                                               : "outer iteration limit reached at a feasible point";
    }
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
}
}  // namespace

}  // namespace variplan
