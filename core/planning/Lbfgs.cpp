#include "planning/Lbfgs.h"

#include <cmath>
#include <deque>
#include <limits>

namespace variplan {

namespace {

/// Minimiser of the cubic through (a, fa, ga) and (b, fb, gb), safeguarded into the interval.
double cubicStep(double a, double fa, double ga, double b, double fb, double gb)
{
    const double d1 = ga + gb - 3.0 * (fa - fb) / (a - b);
    const double disc = d1 * d1 - ga * gb;
    double t;
    if (disc >= 0.0) {
        const double d2 = std::copysign(std::sqrt(disc), b - a);
        t = b - (b - a) * (gb + d2 - d1) / (gb - ga + 2.0 * d2);
    } else {
        t = 0.5 * (a + b);
    }
    const double lo = std::min(a, b), hi = std::max(a, b), w = hi - lo;
    if (!std::isfinite(t) || t < lo + 0.1 * w || t > hi - 0.1 * w) t = 0.5 * (a + b);
    return t;
}

struct LineSearch {
    const ObjectiveWithGradient& f;
    const Eigen::VectorXd& x0;
    const Eigen::VectorXd& dir;
    double f0, g0;  // value and directional derivative at alpha = 0
    const LbfgsOptions& opt;
    int evaluations = 0;
    Eigen::VectorXd x, grad;
    double value = 0.0;

    double phi(double alpha, double& dphi)
    {
        x = x0 + alpha * dir;
        value = f(x, grad);
        ++evaluations;
        dphi = grad.dot(dir);
        return value;
    }

    /// Returns the accepted step, or 0 when none satisfying the Wolfe conditions was found.
    double run(double alpha)
    {
        double aPrev = 0.0, fPrev = f0, gPrev = g0;
        for (int i = 0; i < opt.maxLineSearchSteps; ++i) {
            double g;
            const double fa = phi(alpha, g);
            if (!std::isfinite(fa) || fa > f0 + opt.c1 * alpha * g0 || (i > 0 && fa >= fPrev))
                return zoom(aPrev, fPrev, gPrev, alpha, std::isfinite(fa) ? fa : std::numeric_limits<double>::max(), std::isfinite(g) ? g : 0.0);
            if (std::abs(g) <= -opt.c2 * g0) return alpha;
            if (g >= 0.0) return zoom(alpha, fa, g, aPrev, fPrev, gPrev);
            aPrev = alpha;
            fPrev = fa;
            gPrev = g;
            alpha *= 2.0;
        }
        return 0.0;
    }

    double zoom(double lo, double flo, double glo, double hi, double fhi, double ghi)
    {
        for (int i = 0; i < opt.maxLineSearchSteps; ++i) {
            const double a = cubicStep(lo, flo, glo, hi, fhi, ghi);
            double g;
            const double fa = phi(a, g);
            if (!std::isfinite(fa) || fa > f0 + opt.c1 * a * g0 || fa >= flo) {
                hi = a;
                fhi = std::isfinite(fa) ? fa : std::numeric_limits<double>::max();
                ghi = std::isfinite(g) ? g : 0.0;
            } else {
                if (std::abs(g) <= -opt.c2 * g0) return a;
                if (g * (hi - lo) >= 0.0) {
                    hi = lo;
                    fhi = flo;
                    ghi = glo;
                }
                lo = a;
                flo = fa;
                glo = g;
            }
            if (std::abs(hi - lo) < 1e-16 * std::max(1.0, std::abs(lo))) break;
        }
        // Accept the best sufficient-decrease point found, if any (a weak Wolfe fallback).
        if (lo > 0.0 && flo < f0) {
            double g;
            phi(lo, g);
            return lo;
        }
        return 0.0;
    }
};

}  // namespace

InnerStopTest::InnerStopTest(double gradientTolerance, int maxIterations, const CancelToken* cancel, int stallWindow,
                             double stallTolerance)
    : gradientTolerance_(gradientTolerance), maxIterations_(maxIterations), cancel_(cancel), stallWindow_(stallWindow),
      stallTolerance_(stallTolerance)
{
}

bool InnerStopTest::stop(double value, LbfgsResult& r)
{
    if (!std::isfinite(value) || !std::isfinite(r.gradientNorm)) { r.lineSearchFailed = true; return true; }
    if (r.gradientNorm <= gradientTolerance_) { r.converged = true; return true; }
    if (r.iterations >= maxIterations_) return true;
    if (cancel_ && cancel_->isCancelled()) { r.cancelled = true; return true; }
    if (stallWindow_ > 0) {
        history_.push_back(value);
        if (static_cast<int>(history_.size()) > stallWindow_) {
            const double old = history_.front();
            history_.pop_front();
            if (old - value < stallTolerance_ * std::max(1.0, std::abs(value))) { r.stalled = true; return true; }
        }
    }
    return false;
}

LbfgsResult minimizeLbfgs(const ObjectiveWithGradient& f, Eigen::VectorXd& x, const LbfgsOptions& opt,
                          LbfgsMemory* memory)
{
    LbfgsMemory local;
    LbfgsMemory& mem = memory ? *memory : local;
    auto& S = mem.s;
    auto& Y = mem.y;
    auto& rho = mem.rho;
    const bool bounded = opt.lower.size() == x.size() && opt.upper.size() == x.size();
    auto project = [&](Eigen::VectorXd& v) {
        if (bounded) v = v.cwiseMax(opt.lower).cwiseMin(opt.upper);
    };
    project(x);
    // Variables at a bound whose gradient pushes outwards: frozen for this iteration.
    auto frozen = [&](Eigen::Index i, const Eigen::VectorXd& g) {
        return bounded && ((x[i] <= opt.lower[i] && g[i] > 0) || (x[i] >= opt.upper[i] && g[i] < 0));
    };
    // Variables within a small distance of a bound that the gradient pushes them towards: held
    // too, and stepped straight onto the bound (the two-metric projection of Bertsekas), so the
    // quasi-Newton step on the others is not cut short by each of them in turn.
    const double nearFraction = opt.nearBoundFraction;
    auto nearBound = [&](Eigen::Index i, const Eigen::VectorXd& g) -> double {
        if (!bounded || nearFraction <= 0) return 0.0;
        const double range = opt.upper[i] - opt.lower[i];
        if (!std::isfinite(range)) return 0.0;
        const double eps = nearFraction * range;
        if (g[i] > 0 && x[i] - opt.lower[i] <= eps) return opt.lower[i] - x[i];
        if (g[i] < 0 && opt.upper[i] - x[i] <= eps) return opt.upper[i] - x[i];
        return 0.0;
    };
    auto held = [&](Eigen::Index i, const Eigen::VectorXd& g) { return frozen(i, g) || nearBound(i, g) != 0.0; };
    auto projectedGradientNorm = [&](const Eigen::VectorXd& g) {
        double m = 0.0;
        for (Eigen::Index i = 0; i < g.size(); ++i)
            if (!frozen(i, g)) m = std::max(m, std::abs(g[i]));
        return m;
    };
    LbfgsResult r;
    Eigen::VectorXd grad(x.size());
    double value = f(x, grad);
    ++r.evaluations;
    Eigen::VectorXd dir(x.size()), q(x.size());
    std::vector<double> alphaHist(static_cast<std::size_t>(opt.memory));
    std::vector<bool> free(static_cast<std::size_t>(x.size()));
    InnerStopTest stopTest(opt.gradientTolerance, opt.maxIterations, opt.cancel, opt.stallWindow, opt.stallTolerance);
    while (true) {
        r.gradientNorm = projectedGradientNorm(grad);
        if (stopTest.stop(value, r)) break;
        if (opt.refreshInterval > 0 && r.iterations > 0 && r.iterations % opt.refreshInterval == 0 &&
            opt.refreshInitialInverseHessian)
            opt.refreshInitialInverseHessian(x);
        for (Eigen::Index i = 0; i < x.size(); ++i) free[static_cast<std::size_t>(i)] = !held(i, grad);
        // (Dropping the pairs whenever the free set changes, as L-BFGS-B-like codes do, took a
        // bounded 3-variable quadratic from 11 to 3 iterations but seed001-line at N = 100 from
        // 4.5k to 26k inner iterations: the set changes nearly every iteration there.)
        // Two-loop recursion: dir = -H grad, on the free variables.
        q = grad;
        for (Eigen::Index i = 0; i < q.size(); ++i)
            if (!free[static_cast<std::size_t>(i)]) q[i] = 0.0;
        const int m = static_cast<int>(S.size());
        for (int i = m - 1; i >= 0; --i) {
            alphaHist[static_cast<std::size_t>(i)] = rho[static_cast<std::size_t>(i)] * S[static_cast<std::size_t>(i)].dot(q);
            q -= alphaHist[static_cast<std::size_t>(i)] * Y[static_cast<std::size_t>(i)];
        }
        auto secondLoop = [&](bool useOperator) {
            if (!useOperator || !opt.initialInverseHessian(q, free, dir)) {
                const bool scaled = opt.scale.size() == x.size();
                const Eigen::VectorXd d2 = scaled ? Eigen::VectorXd(opt.scale.array().square()) : Eigen::VectorXd::Ones(x.size());
                const double gamma = m > 0 ? S.back().dot(Y.back()) / Y.back().dot(d2.cwiseProduct(Y.back()))
                                           : 1.0 / std::max(1.0, grad.norm());
                dir = gamma * d2.cwiseProduct(q);
            }
            for (int i = 0; i < m; ++i) {
                const double beta = rho[static_cast<std::size_t>(i)] * Y[static_cast<std::size_t>(i)].dot(dir);
                dir += (alphaHist[static_cast<std::size_t>(i)] - beta) * S[static_cast<std::size_t>(i)];
            }
            dir = -dir;
            for (Eigen::Index i = 0; i < dir.size(); ++i) {
                const bool outwards = bounded && ((x[i] <= opt.lower[i] && dir[i] < 0) || (x[i] >= opt.upper[i] && dir[i] > 0));
                if (frozen(i, grad) || outwards) dir[i] = 0.0;
                else if (const double toBound = nearBound(i, grad); toBound != 0.0) dir[i] = toBound;
            }
            return grad.dot(dir);
        };
        double g0 = secondLoop(static_cast<bool>(opt.initialInverseHessian));
        if (!(g0 < 0.0) && opt.initialInverseHessian) g0 = secondLoop(false);
        // Largest step that stays inside the bounds along dir.
        double interior = std::numeric_limits<double>::infinity();
        if (bounded)
            for (Eigen::Index i = 0; i < dir.size(); ++i) {
                if (dir[i] < 0) interior = std::min(interior, (opt.lower[i] - x[i]) / dir[i]);
                if (dir[i] > 0) interior = std::min(interior, (opt.upper[i] - x[i]) / dir[i]);
            }
        LineSearch ls{f, x, dir, value, g0, opt, 0, {}, {}, 0.0};
        double step = 0.0;
        if (interior >= 1.0) {
            step = ls.run(1.0);
            if (step > 0.0 && bounded && step > interior) {  // the search stepped past a bound
                project(ls.x);
                ls.value = f(ls.x, ls.grad);
                ++ls.evaluations;
                if (!(ls.value < value)) step = 0.0;
            }
        }
        if (step <= 0.0 && bounded) {
            // Backtrack along the projected path from the full step, so that several variables
            // can reach their bounds in one iteration (stepping only to the first bound on the
            // way activates one bound per iteration: measured ~20x slower on Khoukhi et al. (2005), where
            // most of the sampling periods end at h_min).
            for (double a = 1.0; a > 1e-12; a *= 0.5) {
                ls.x = x + a * dir;
                project(ls.x);
                ls.value = f(ls.x, ls.grad);
                ++ls.evaluations;
                if (std::isfinite(ls.value) && ls.value <= value + opt.c1 * grad.dot(ls.x - x)) {
                    step = a;
                    break;
                }
            }
        }
        r.evaluations += ls.evaluations;
        if (step <= 0.0) {
            if (!S.empty()) {  // retry once along steepest descent with a fresh memory
                S.clear(); Y.clear(); rho.clear();
                ++r.iterations;
                continue;
            }
            r.lineSearchFailed = true;
            break;
        }
        const Eigen::VectorXd s = ls.x - x, y = ls.grad - grad;
        x = ls.x;
        grad = ls.grad;
        value = ls.value;
        ++r.iterations;
        if (opt.progress && opt.progressInterval > 0 && r.iterations % opt.progressInterval == 0)
            opt.progress(r.iterations, value, x);
        const double sy = s.dot(y);
        if (sy > 1e-12 * s.norm() * y.norm()) {
            if (static_cast<int>(S.size()) == opt.memory) { S.pop_front(); Y.pop_front(); rho.pop_front(); }
            S.push_back(s);
            Y.push_back(y);
            rho.push_back(1.0 / sy);
        }
    }
    r.value = value;
    return r;
}

}  // namespace variplan
