#include "planning/InteriorPointSolver.h"

#include "planning/InteriorPointFilter.h"
#include "planning/InteriorPointKkt.h"
#include "planning/InteriorPointProblem.h"
#include "planning/NonFiniteEvaluation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

namespace variplan {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Wächter & Biegler (2006) / Ipopt's default constants, named as in the paper.
constexpr double kKappaEpsilon = 10.0;  ///< barrier subproblem solved when E_mu <= kappa_eps mu
constexpr double kKappaMu = 0.2, kThetaMu = 1.5;
constexpr double kTauMin = 0.99;
constexpr double kGammaTheta = 1e-5, kGammaPhi = 1e-8, kDelta = 1.0, kSTheta = 1.1, kSPhi = 2.3, kEta = 1e-4;
constexpr double kGammaAlpha = 0.05;
constexpr double kKappaSigma = 1e10;
constexpr double kAcceptableTolerance = 1e-6, kAcceptableViolation = 1e-2;
constexpr int kAcceptableIterations = 15, kMaxSecondOrderCorrections = 4;
constexpr int kWatchdogTrigger = 10, kWatchdogTrials = 3;

/// lhs <= rhs up to the rounding of values of the size of `base` (Ipopt's Compare_le): near the optimum
/// the barrier function's changes reach its last digits, and a strict test would refuse steps whose
/// only fault is rounding.
bool lessOrEqual(double lhs, double rhs, double base)
{
    return lhs - rhs <= 10.0 * std::numeric_limits<double>::epsilon() * std::abs(base);
}

/// Largest alpha in (0, 1] keeping v + alpha dv at least (1 - tau) of its distance to each bound.
double fractionToBoundary(const InteriorPointKkt& kkt, const Eigen::VectorXd& y, const Eigen::VectorXd& dy, double tau)
{
    double alpha = 1.0;
    for (Eigen::Index i = 0; i < y.size(); ++i) {
        const int k = static_cast<int>(i);
        if (kkt.hasLower(k) && dy[i] < 0) alpha = std::min(alpha, -tau * (y[i] - kkt.lower()[i]) / dy[i]);
        if (kkt.hasUpper(k) && dy[i] > 0) alpha = std::min(alpha, tau * (kkt.upper()[i] - y[i]) / dy[i]);
    }
    return alpha;
}

double multiplierFraction(const Eigen::VectorXd& z, const Eigen::VectorXd& dz, double tau)
{
    double alpha = 1.0;
    for (Eigen::Index i = 0; i < z.size(); ++i)
        if (dz[i] < 0 && z[i] > 0) alpha = std::min(alpha, -tau * z[i] / dz[i]);
    return alpha;
}

/// The barrier function phi_mu (scaled f, the logs, the one-sided damping) at y.
double barrierValue(const InteriorPointKkt& kkt, const Eigen::VectorXd& y, double f, double mu)
{
    double phi = f;
    for (Eigen::Index i = 0; i < y.size(); ++i) {
        const int k = static_cast<int>(i);
        const bool lo = kkt.hasLower(k), up = kkt.hasUpper(k);
        if (lo) phi -= mu * std::log(y[i] - kkt.lower()[i]);
        if (up) phi -= mu * std::log(kkt.upper()[i] - y[i]);
        if (lo && !up) phi += kBarrierDamping * mu * (y[i] - kkt.lower()[i]);
        if (up && !lo) phi += kBarrierDamping * mu * (kkt.upper()[i] - y[i]);
    }
    return phi;
}

/// Directional derivative of phi_mu along dy.
double barrierSlope(const InteriorPointKkt& kkt, const Eigen::VectorXd& y, const Eigen::VectorXd& gradient,
                    const Eigen::VectorXd& dy, double mu)
{
    double slope = gradient.dot(dy);
    for (Eigen::Index i = 0; i < y.size(); ++i) {
        const int k = static_cast<int>(i);
        const bool lo = kkt.hasLower(k), up = kkt.hasUpper(k);
        if (lo) slope -= mu / (y[i] - kkt.lower()[i]) * dy[i];
        if (up) slope += mu / (kkt.upper()[i] - y[i]) * dy[i];
        if (lo && !up) slope += kBarrierDamping * mu * dy[i];
        if (up && !lo) slope -= kBarrierDamping * mu * dy[i];
    }
    return slope;
}

/// The optimality error E_mu of Wächter & Biegler eq. 5 (scaled dual infeasibility, primal
/// infeasibility, scaled complementarity).
struct OptimalityError {
    double dual = 0.0, primal = 0.0, complementarity = 0.0;
    double value = 0.0;
};
OptimalityError optimalityError(const InteriorPointKkt& kkt, const InteriorPointIterate& it, const Eigen::VectorXd& gradient,
                                const Eigen::VectorXd& c, double mu)
{
    OptimalityError e;
    const Eigen::VectorXd dual = gradient + kkt.transposeTimes(it.lambda) - it.zL + it.zU;
    double zSum = 0.0, lambdaSum = it.lambda.lpNorm<1>();
    int bounded = 0;
    double worstComplementarity = 0.0;
    for (Eigen::Index i = 0; i < it.y.size(); ++i) {
        const int k = static_cast<int>(i);
        if (kkt.hasLower(k)) {
            ++bounded;
            zSum += it.zL[i];
            worstComplementarity = std::max(worstComplementarity, std::abs((it.y[i] - kkt.lower()[i]) * it.zL[i] - mu));
        }
        if (kkt.hasUpper(k)) {
            ++bounded;
            zSum += it.zU[i];
            worstComplementarity = std::max(worstComplementarity, std::abs((kkt.upper()[i] - it.y[i]) * it.zU[i] - mu));
        }
    }
    constexpr double sMax = 100.0;
    const double sd = std::max(sMax, (lambdaSum + zSum) / std::max(1, bounded + static_cast<int>(c.size()))) / sMax;
    const double sc = std::max(sMax, zSum / std::max(1, bounded)) / sMax;
    e.dual = dual.lpNorm<Eigen::Infinity>();
    e.primal = c.size() ? c.lpNorm<Eigen::Infinity>() : 0.0;
    e.complementarity = worstComplementarity;
    e.value = std::max({e.dual / sd, e.primal, worstComplementarity / sc});
    return e;
}

/// Ipopt's start: x pushed inside its bounds, the slacks at the rows' values pushed inside theirs.
void pushInside(const InteriorPointKkt& kkt, Eigen::VectorXd& y, double push)
{
    const double kBoundPush = push, kBoundFraction = push;  // Ipopt's bound_push and bound_frac, the same by default
    for (Eigen::Index i = 0; i < y.size(); ++i) {
        const int k = static_cast<int>(i);
        const double l = kkt.lower()[i], u = kkt.upper()[i];
        const bool lo = kkt.hasLower(k), up = kkt.hasUpper(k);
        if (lo && up) {
            const double pl = std::min(kBoundPush * std::max(1.0, std::abs(l)), kBoundFraction * (u - l));
            const double pu = std::min(kBoundPush * std::max(1.0, std::abs(u)), kBoundFraction * (u - l));
            y[i] = std::clamp(y[i], l + pl, u - pu);
        } else if (lo) {
            y[i] = std::max(y[i], l + kBoundPush * std::max(1.0, std::abs(l)));
        } else if (up) {
            y[i] = std::min(y[i], u - kBoundPush * std::max(1.0, std::abs(u)));
        }
    }
}

/// Least-squares multipliers at the start: min |grad f - zL + zU + A^T lambda| (Ipopt's
/// constr_mult_init), from [I A^T; A 0]; zero when they come out larger than 1e3.
Eigen::VectorXd initialMultipliers(const InteriorPointKkt& kkt, const std::vector<JacobianEntry>& jacobian,
                                   const Eigen::VectorXd& jac, const Eigen::VectorXd& rhsPrimal)
{
    const int ny = kkt.primalCount(), m = kkt.rowCount();
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < ny; ++i) t.emplace_back(i, i, 1.0);
    for (int j = 0; j < m; ++j) t.emplace_back(ny + j, ny + j, -1e-9);
    for (size_t e = 0; e < jacobian.size(); ++e) t.emplace_back(ny + jacobian[e].row, jacobian[e].col, jac[static_cast<Eigen::Index>(e)]);
    Eigen::SparseMatrix<double> a(ny + m, ny + m);
    a.setFromTriplets(t.begin(), t.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt(a);
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(ny + m);
    rhs.head(ny) = -rhsPrimal;
    if (ldlt.info() != Eigen::Success) return Eigen::VectorXd::Zero(m);
    const Eigen::VectorXd x = ldlt.solve(rhs);
    Eigen::VectorXd lambda = x.tail(m);
    if (!lambda.allFinite() || lambda.lpNorm<Eigen::Infinity>() > 1e3) lambda.setZero();
    return lambda;
}

std::string scientific(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.1e", v);
    return text;
}

/// ", 2 restorations, 1 filter reset": what the globalisation had to do, the counts that are not zero.
std::string globalisationNote(int restorations, int filterResets)
{
    const auto counted = [](int n, const std::string& what) {
        return n == 0 ? std::string() : ", " + std::to_string(n) + " " + what + (n == 1 ? "" : "s");
    };
    return counted(restorations, "restoration") + counted(filterResets, "filter reset");
}

/// Whether y lies strictly inside every bound (every slack > 0).
bool strictlyInside(const InteriorPointKkt& kkt, const Eigen::VectorXd& y)
{
    for (int i = 0; i < kkt.primalCount(); ++i)
        if ((kkt.hasLower(i) && !(y[i] > kkt.lower()[i])) || (kkt.hasUpper(i) && !(y[i] < kkt.upper()[i]))) return false;
    return true;
}

/// Keeps each bound multiplier within kappa_sigma of its primal-dual value mu / slack (eq. 16).
void safeguardMultipliers(const InteriorPointKkt& kkt, InteriorPointIterate& it, double mu)
{
    for (int i = 0; i < kkt.primalCount(); ++i) {
        if (kkt.hasLower(i)) {
            const double s = it.y[i] - kkt.lower()[i];
            it.zL[i] = std::clamp(it.zL[i], mu / (kKappaSigma * s), kKappaSigma * mu / s);
        }
        if (kkt.hasUpper(i)) {
            const double s = kkt.upper()[i] - it.y[i];
            it.zU[i] = std::clamp(it.zU[i], mu / (kKappaSigma * s), kKappaSigma * mu / s);
        }
    }
}

/// The feasibility restoration phase, for when the filter line search finds no step: Gauss-Newton
/// steps on c(y) = 0 of least norm in the barrier's metric (the KKT system with W = 0, so Sigma keeps
/// the iterate away from its bounds, and the inertia correction regularises what has no bound), each
/// backtracked until ||c||_1 falls, until the iterate is acceptable to the filter with its
/// infeasibility below 0.9 of where the phase began (Wächter & Biegler's exit test; their phase
/// solves a penalty problem by the interior-point method itself, this one only its Gauss-Newton
/// core). The iterate is unchanged unless it restores, or ends at a local minimum of ||c|| (NoDecrease:
// the iterate the phase got to, the least infeasible it found, is the one to report).
enum class Restoration {
    Restored,
    NoDecrease,    ///< a step of least norm backtracked to nothing: a local minimum of ||c|| (with the bounds)
    NotAccepted,   ///< 100 steps that reduced ||c||, none to a point the filter accepts
    Feasible,      ///< the phase began at a feasible point: nothing to restore
    NonFinite,     ///< every trial along the step evaluated to a non-finite value
    Unfactorised,  ///< the Gauss-Newton system had no factorisation of the right inertia
};

Restoration restoreFeasibility(const InteriorPointProblem& scaled, InteriorPointKkt& kkt, InteriorPointIterate& it, double mu,
                               double tau, const InteriorPointFilter& filter)
{
    InteriorPointIterate r = it;
    Eigen::VectorXd gradient, c, jac, trialC;
    scaled.evaluateWithDerivatives(r.y, gradient, c, jac);
    const Eigen::VectorXd noHessian = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(scaled.hessianStructure().size()));
    const double thetaStart = c.lpNorm<1>();
    // At a feasible point there is no infeasibility to reduce: a zero step would pass its tests (the
    // filter takes ties) and the solve would go round to its iteration cap.
    if (!(thetaStart > 0.0)) return Restoration::Feasible;
    double theta = thetaStart;
    for (int step = 0; step < 100; ++step) {
        if (!kkt.factorise(r, jac, noHessian, mu)) return Restoration::Unfactorised;
        Eigen::VectorXd dy, dl;
        kkt.solve(Eigen::VectorXd::Zero(kkt.primalCount()), -c, dy, dl);
        double alpha = fractionToBoundary(kkt, r.y, dy, tau);
        bool decreased = false, anyFinite = false;
        Eigen::VectorXd y;
        for (; alpha > 1e-10; alpha *= 0.5) {
            y = r.y + alpha * dy;
            // The fraction to the boundary keeps (1 - tau) of each slack, but y + alpha dy rounds
            // onto a bound where the slack is below y's last digit (UBSan found a slack of 0 there).
            if (!strictlyInside(kkt, y)) continue;
            try {
                scaled.evaluate(y, trialC);
            } catch (const NonFiniteEvaluation&) {
                continue;
            }
            if (!trialC.allFinite()) continue;
            anyFinite = true;
            if (trialC.lpNorm<1>() <= (1.0 - 1e-4 * alpha) * theta) {
                decreased = true;
                break;
            }
        }
        // A model that gave no finite value along the step broke down there: no sign of infeasibility.
        if (!anyFinite) return Restoration::NonFinite;
        if (!decreased) {
            it = r;
            return Restoration::NoDecrease;
        }
        r.y = y;
        safeguardMultipliers(kkt, r, mu);
        const double f = scaled.evaluateWithDerivatives(r.y, gradient, c, jac);
        theta = c.lpNorm<1>();
        if (theta <= 0.9 * thetaStart && filter.accepts(theta, barrierValue(kkt, r.y, f, mu))) {
            it = r;
            return Restoration::Restored;
        }
    }
    return Restoration::NotAccepted;
}
}  // namespace

void InteriorPointOptions::validate() const
{
    if (!(tolerance > 0)) throw std::invalid_argument("interior_point.tolerance: must be > 0");
    if (!(constraintTolerance > 0)) throw std::invalid_argument("interior_point.constraint_tolerance: must be > 0");
    if (maxIterations < 1) throw std::invalid_argument("interior_point.max_iterations: must be >= 1");
    if (!(initialBarrier > 0) || !(initialBarrier <= 0.1)) throw std::invalid_argument("interior_point.initial_barrier: must be in (0, 0.1]");
    if (!(boundPush > 0) || !(boundPush < 0.5)) throw std::invalid_argument("interior_point.bound_push: must be in (0, 0.5)");
}

PlanResult solveWithInteriorPoint(const NlpProblem& problem, const InteriorPointOptions& options)
{
    options.validate();
    const auto t0 = std::chrono::steady_clock::now();
    const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    PlanResult result;
    result.method = "interior point (VariPlan, minimum-degree sparse LDL^T)";
    if (!problem.hasHessian()) {
        result.status = PlanStatus::Failed;
        result.message = "the interior-point solver needs the problem's exact Hessian";
        result.z = problem.initialPoint();
        return result;
    }
    if (options.start.size() != 0 && options.start.size() != problem.variableCount())
        throw std::invalid_argument("interior_point.start: expected " + std::to_string(problem.variableCount()) + " values");
    const Eigen::VectorXd x0 = options.start.size() ? options.start : problem.initialPoint();

    try {
        const InteriorPointProblem scaled(problem, x0);
        const int n = scaled.variableCount(), ny = scaled.primalCount(), m = scaled.rowCount();
        InteriorPointKkt kkt(ny, m, scaled.jacobianStructure(), scaled.hessianStructure(), scaled.lower(), scaled.upper());

        InteriorPointIterate it;
        it.y.resize(ny);
        it.y.head(n) = x0;
        {
            Eigen::VectorXd g;
            problem.constraints(x0, g);
            it.y.tail(ny - n) = scaled.slacksFor(g);
        }
        pushInside(kkt, it.y, options.boundPush);
        // Bound multipliers 1 (Ipopt's bound_mult_init_val); a warm start's small barrier takes
        // them on its central path instead, mu / slack (1 would be far off it near a bound).
        const bool warmBarrier = options.initialBarrier < InteriorPointOptions().initialBarrier;
        it.zL = Eigen::VectorXd::Zero(ny);
        it.zU = Eigen::VectorXd::Zero(ny);
        for (int i = 0; i < ny; ++i) {
            if (kkt.hasLower(i)) it.zL[i] = warmBarrier ? options.initialBarrier / (it.y[i] - kkt.lower()[i]) : 1.0;
            if (kkt.hasUpper(i)) it.zU[i] = warmBarrier ? options.initialBarrier / (kkt.upper()[i] - it.y[i]) : 1.0;
        }
        Eigen::VectorXd gradient, c, jac, hess;
        double f = scaled.evaluateWithDerivatives(it.y, gradient, c, jac);
        kkt.setJacobian(jac);
        it.lambda = initialMultipliers(kkt, scaled.jacobianStructure(), jac, gradient - it.zL + it.zU);

        double mu = options.initialBarrier, tau = std::max(kTauMin, 1.0 - mu);
        const double muMin = options.tolerance / 10.0;
        InteriorPointFilter filter;
        const double theta0 = c.lpNorm<1>();
        const double thetaMax = 1e4 * std::max(1.0, theta0), thetaMin = 1e-4 * std::max(1.0, theta0);
        int acceptableCount = 0, restorations = 0, shortenedSteps = 0;
        struct Watchdog {
            bool active = false;
            int trials = 0;
            InteriorPointIterate iterate;
            double f = 0.0, theta = 0.0, phi = 0.0, slope = 0.0, mu = 0.0;
            Eigen::VectorXd gradient, c, jac;
        } watchdog;
        bool suppressWatchdog = false;
        const auto unscaledViolation = [&](const Eigen::VectorXd& cv) { return scaled.unscaledViolation(cv); };
        const auto finish = [&](PlanStatus status, std::string message) {
            result.status = status;
            result.message = std::move(message);
            result.z = it.y.head(n);
            scaled.unscaledMultipliers(it.lambda, it.zL, it.zU, result.constraintMultipliers, result.boundMultipliers);
        };

        for (int iteration = 0;; ++iteration) {
            result.iterations = iteration;
            // Convergence of the problem, then of the barrier subproblem (the monotone update may
            // lower mu several times at one iterate).
            const OptimalityError e0 = optimalityError(kkt, it, gradient, c, 0.0);
            const double violation = unscaledViolation(c);
            // Every iterate is reported, the last (converged) one included.
            if (options.progress) {
                PlanProgress pr;
                pr.solver = PlanProgress::Solver::InteriorPoint;
                pr.kind = PlanProgress::Kind::InteriorPoint;
                pr.inner = iteration;
                pr.objective = f / scaled.objectiveScale();
                pr.merit = pr.objective;
                pr.equalityViolation = violation;
                pr.penalty = mu;
                pr.seconds = elapsed();
                const Eigen::VectorXd x = it.y.head(n);
                pr.iterate = &x;
                options.progress(pr);
            }
            if (e0.value <= options.tolerance && violation <= options.constraintTolerance) {
                finish(PlanStatus::Optimal, "optimal after " + std::to_string(iteration) + " iterations, optimality error " +
                                                scientific(e0.value) + globalisationNote(restorations, filter.resets()));
                break;
            }
            acceptableCount = e0.value <= kAcceptableTolerance && violation <= kAcceptableViolation ? acceptableCount + 1 : 0;
            if (acceptableCount >= kAcceptableIterations) {
                finish(PlanStatus::Acceptable, "acceptable after " + std::to_string(iteration) + " iterations: optimality error " +
                                                   scientific(e0.value) + " for the last " + std::to_string(kAcceptableIterations) +
                                                   globalisationNote(restorations, filter.resets()));
                break;
            }
            while (mu > muMin && optimalityError(kkt, it, gradient, c, mu).value <= kKappaEpsilon * mu) {
                mu = std::max(muMin, std::min(kKappaMu * mu, std::pow(mu, kThetaMu)));
                tau = std::max(kTauMin, 1.0 - mu);
                filter.clear();
            }
            if (options.cancel && options.cancel->isCancelled()) {
                finish(PlanStatus::Cancelled, "cancelled at iteration " + std::to_string(iteration));
                break;
            }
            if (iteration >= options.maxIterations) {
                finish(PlanStatus::MaxIterations, "iteration limit " + std::to_string(options.maxIterations) + " reached");
                break;
            }

            scaled.hessian(it.y, it.lambda, hess);
            if (!kkt.factorise(it, jac, hess, mu)) {
                finish(PlanStatus::Failed, kWrongInertia);
                break;
            }
            const InteriorPointStep step = kkt.step(it, mu, gradient, c);
            const double alphaMax = fractionToBoundary(kkt, it.y, step.dy, tau);
            const double alphaZ = std::min(multiplierFraction(it.zL, step.dzL, tau), multiplierFraction(it.zU, step.dzU, tau));

            // Filter line search (Wächter & Biegler, Algorithm A, steps ).
            const double theta = c.lpNorm<1>();
            const double phi = barrierValue(kkt, it.y, f, mu);
            const double slope = barrierSlope(kkt, it.y, gradient, step.dy, mu);
            const double alphaMin =
                kGammaAlpha * (slope < 0 ? std::min({kGammaTheta, kGammaPhi * theta / -slope,
                                                     kDelta * std::pow(theta, kSTheta) / std::pow(-slope, kSPhi)})
                                         : kGammaTheta);
            Eigen::VectorXd trialY, trialC, acceptedDl = step.dLambda;
            double alpha = alphaMax;
            bool accepted = false, fType = false;
            // Whether a trial point is acceptable to the filter and decreases theta or phi enough against
            // a reference point (the current iterate, or the watchdog's).
            const auto acceptableAgainst = [&](double a, const Eigen::VectorXd& y, Eigen::VectorXd& cOut, bool& isF, double refTheta,
                                               double refPhi, double refSlope) {
                double fv = 0.0;
                try {
                    fv = scaled.evaluate(y, cOut);
                } catch (const NonFiniteEvaluation&) {
                    return false;  // beyond where the model is finite: a shorter step
                }
                if (!std::isfinite(fv) || !cOut.allFinite()) return false;
                const double th = cOut.lpNorm<1>();
                const double ph = barrierValue(kkt, y, fv, mu);
                if (!std::isfinite(ph) || th > thetaMax) return false;
                // Sufficient decrease against the reference first, then the filter (Ipopt's order: the
                // filter reset below counts the line searches whose last rejection was the filter's).
                const bool switching = refSlope < 0 && a * std::pow(-refSlope, kSPhi) > kDelta * std::pow(refTheta, kSTheta);
                bool decreases = false;
                if (refTheta <= thetaMin && switching) {
                    isF = true;
                    decreases = lessOrEqual(ph - refPhi, kEta * a * refSlope, refPhi);
                } else {
                    isF = false;
                    decreases = lessOrEqual(th, (1 - kGammaTheta) * refTheta, refTheta) ||
                                lessOrEqual(ph - refPhi, -kGammaPhi * refTheta, refPhi);
                }
                if (!decreases) {
                    filter.refusedForDecrease();
                    return false;
                }
                if (!filter.accepts(th, ph)) {
                    filter.refusedByFilter();
                    return false;
                }
                filter.accepted();
                return true;
            };
            const auto acceptable = [&](double a, const Eigen::VectorXd& y, Eigen::VectorXd& cOut, bool& isF) {
                return acceptableAgainst(a, y, cOut, isF, theta, phi, slope);
            };
            // The watchdog (Wächter & Biegler, section 3.2; Ipopt's default): after 10 shortened steps in
            // a row, try full steps for up to 3 iterations; keep them if one is acceptable against where
            // the watchdog started, else go back there and search as usual.
            bool watchdogStep = false;
            if (!watchdog.active && shortenedSteps >= kWatchdogTrigger && !suppressWatchdog) {
                watchdog = {true, 0, it, f, theta, phi, slope, mu, gradient, c, jac};
            }
            suppressWatchdog = false;
            if (watchdog.active) {
                trialY = it.y + alphaMax * step.dy;
                alpha = alphaMax;
                if (acceptableAgainst(alphaMax, trialY, trialC, fType, watchdog.theta, watchdog.phi, watchdog.slope)) {
                    watchdog.active = false;  // it paid off
                    accepted = true;
                    shortenedSteps = 0;
                } else if (++watchdog.trials <= kWatchdogTrials && trialC.size() == c.size() && trialC.allFinite()) {
                    accepted = watchdogStep = true;  // taken without the filter's say
                } else {
                    // Back to where the watchdog started, for a regular line search there.
                    it = watchdog.iterate;
                    f = watchdog.f;
                    gradient = watchdog.gradient;
                    c = watchdog.c;
                    jac = watchdog.jac;
                    kkt.setJacobian(jac);
                    mu = watchdog.mu;
                    tau = std::max(kTauMin, 1.0 - mu);
                    watchdog.active = false;
                    shortenedSteps = 0;
                    suppressWatchdog = true;
                    continue;
                }
            }
            for (int trial = 0; !accepted && alpha >= alphaMin; ++trial, alpha *= 0.5) {
                trialY = it.y + alpha * step.dy;
                if (acceptable(alpha, trialY, trialC, fType)) {
                    accepted = true;
                    break;
                }
                // Second-order corrections after a rejected full step whose infeasibility did not fall.
                if (trial == 0 && trialC.size() == c.size() && trialC.allFinite() && trialC.lpNorm<1>() >= theta) {
                    Eigen::VectorXd cSoc = alpha * c + trialC;
                    double thetaOld = theta;
                    const Eigen::VectorXd rhsPrimal = -kkt.barrierGradient(it, mu, gradient);
                    for (int soc = 0; soc < kMaxSecondOrderCorrections; ++soc) {
                        Eigen::VectorXd dy, dl;
                        kkt.solve(rhsPrimal, -cSoc, dy, dl);
                        const double alphaSoc = fractionToBoundary(kkt, it.y, dy, tau);
                        Eigen::VectorXd y = it.y + alphaSoc * dy;
                        Eigen::VectorXd cs;
                        bool isF = false;
                        if (acceptable(alpha, y, cs, isF)) {
                            trialY = y;
                            trialC = cs;
                            fType = isF;
                            acceptedDl = dl;
                            alpha = alphaSoc;
                            accepted = true;
                            break;
                        }
                        if (cs.size() != c.size() || !cs.allFinite()) break;
                        const double thetaSoc = cs.lpNorm<1>();
                        if (thetaSoc > 0.99 * thetaOld) break;
                        thetaOld = thetaSoc;
                        cSoc = alphaSoc * cSoc + cs;
                    }
                    if (accepted) break;
                }
            }
            if (!accepted) {
                // The current iterate enters the filter (so the phase must improve on it), then the
                // restoration phase looks for a less infeasible point the filter accepts.
                filter.add(theta, phi);
                const Restoration restoration = restoreFeasibility(scaled, kkt, it, mu, tau, filter);
                if (restoration != Restoration::Restored) {
                    const std::string where = "no acceptable step at iteration " + std::to_string(iteration) + " and ";
                    if (restoration == Restoration::NoDecrease) scaled.evaluate(it.y, c);  // where the phase ended
                    // Where no Gauss-Newton step lowers the violation any more and the constraints are
                    // not met, the iterate is a local minimum of the infeasibility: Ipopt's "local
                    // infeasibility" (measured: pkm-line with a 40 kg end effector, which no force limit
                    // can carry, ends here and Ipopt says infeasible).
                    if (restoration == Restoration::NoDecrease && unscaledViolation(c) > options.constraintTolerance)
                        finish(PlanStatus::Infeasible, where + kRestorationFoundNoBetterPoint +
                                                           ": the constraints look impossible to meet (violation " +
                                                           scientific(unscaledViolation(c)) + " at a local minimum of it)");
                    else if (restoration == Restoration::Unfactorised)  // (the AL's fallback to the DDP reads it)
                        finish(PlanStatus::Failed, where + "the feasibility restoration stopped: " + kWrongInertia);
                    else if (restoration == Restoration::NonFinite)
                        finish(PlanStatus::Failed, where + "the feasibility restoration met no finite value of the model along its step");
                    else if (restoration == Restoration::Feasible)
                        finish(PlanStatus::Failed, where + "the filter refused every step at a feasible point");
                    else
                        finish(PlanStatus::Failed, where + kRestorationFoundNoBetterPoint + " (the problem may be infeasible)");
                    break;
                }
                ++restorations;
                f = scaled.evaluateWithDerivatives(it.y, gradient, c, jac);
                kkt.setJacobian(jac);
                it.lambda = initialMultipliers(kkt, scaled.jacobianStructure(), jac, gradient - it.zL + it.zU);
                continue;
            }
            if (!fType && !watchdogStep) filter.add((1 - kGammaTheta) * theta, phi - kGammaPhi * theta);
            if (!watchdog.active) shortenedSteps = alpha < alphaMax ? shortenedSteps + 1 : 0;

            // Take the step: y and lambda by alpha, the bound multipliers by their own fraction.
            it.y = trialY;
            it.lambda += alpha * acceptedDl;  // lambda with the primal step, as Ipopt does
            it.zL += alphaZ * step.dzL;
            it.zU += alphaZ * step.dzU;
            safeguardMultipliers(kkt, it, mu);
            f = scaled.evaluateWithDerivatives(it.y, gradient, c, jac);
            kkt.setJacobian(jac);
        }
    } catch (const NonFiniteEvaluation& e) {
        result.status = PlanStatus::Failed;
        result.message = e.what();
        if (result.z.size() == 0) result.z = x0;
    } catch (const std::exception& e) {
        result.status = PlanStatus::Failed;
        result.message = std::string("the evaluation failed: ") + e.what();
        if (result.z.size() == 0) result.z = x0;
    }
    try {
        result.objective = problem.objective(result.z);
        const Violation v = constraintViolation(problem, result.z);
        result.equalityViolation = v.equality;
        result.inequalityViolation = std::max(v.inequality, v.bounds);
    } catch (const NonFiniteEvaluation&) {
        result.objective = result.equalityViolation = result.inequalityViolation = kInf;
    }
    result.seconds = elapsed();
    return result;
}

}  // namespace variplan
