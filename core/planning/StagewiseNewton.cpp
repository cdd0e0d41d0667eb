#include "planning/StagewiseNewton.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace variplan {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

double quadratic(const MatrixXd& Q, const VectorXd& q, const VectorXd& d, VectorXd& Qd)
{
    Qd.noalias() = Q * d;
    return q.dot(d) + 0.5 * d.dot(Qd);
}

/// Storage the box QP and the backward pass reuse at every stage and iteration: the iterations
/// allocate nothing (the sizes never change within a solve).
struct StageWorkspace {
    explicit StageWorkspace(Index nu, Index ny)
        : g(nu), step(nu), dir(nu), trial(nu), Qd(nu), block(nu, nu), gains(nu, ny), llt(nu), blockLlt(nu)
    {
        free.reserve(static_cast<std::size_t>(nu));
    }
    VectorXd g, step, dir, trial, Qd;
    MatrixXd block, gains;
    Eigen::LLT<MatrixXd> llt, blockLlt;
    std::vector<int> free;  ///< indices of the free directions
};

/// The free directions of a box-constrained quadratic at d: not held at a bound by its gradient.
void freeSet(const MatrixXd& Q, const VectorXd& q, const VectorXd& lo, const VectorXd& hi, const VectorXd& d,
             std::vector<bool>& free, StageWorkspace& w)
{
    w.g = q;
    w.g.noalias() += Q * d;
    for (Index i = 0; i < d.size(); ++i)
        free[static_cast<std::size_t>(i)] = !((d[i] <= lo[i] && w.g[i] > 0) || (d[i] >= hi[i] && w.g[i] < 0));
}

/// Q restricted to the free rows and columns (w.free), into w.block.
void freeBlock(const MatrixXd& Q, StageWorkspace& w)
{
    const auto& f = w.free;
    w.block.resize(static_cast<Index>(f.size()), static_cast<Index>(f.size()));
    for (std::size_t i = 0; i < f.size(); ++i)
        for (std::size_t j = 0; j < f.size(); ++j) w.block(static_cast<Index>(i), static_cast<Index>(j)) = Q(f[i], f[j]);
}

void collectFree(const std::vector<bool>& free, StageWorkspace& w)
{
    w.free.clear();
    for (std::size_t i = 0; i < free.size(); ++i)
        if (free[i]) w.free.push_back(static_cast<int>(i));
}

/// min 1/2 d^T Q d + q^T d over lo <= d <= hi, Q positive definite and factored in w.llt (the
/// backward pass has just factored it to test it): projected Newton on the free set (Bertsekas
/// 1982, as in Tassa et al. 2014's boxQP). Leaves the final free set in `free`.
void boxQp(const MatrixXd& Q, const VectorXd& q, const VectorXd& lo, const VectorXd& hi, VectorXd& d,
           std::vector<bool>& free, StageWorkspace& w)
{
    const Index n = q.size();
    d = -q;
    w.llt.solveInPlace(d);
    d = d.cwiseMax(lo).cwiseMin(hi);
    for (int it = 0; it < 30; ++it) {
        freeSet(Q, q, lo, hi, d, free, w);
        collectFree(free, w);
        const auto& f = w.free;
        if (f.empty()) return;
        // Newton step on the free variables with the clamped ones held (w.g = q + Q d from freeSet).
        w.step.resize(static_cast<Index>(f.size()));
        for (std::size_t i = 0; i < f.size(); ++i) w.step[static_cast<Index>(i)] = -w.g[f[i]];
        freeBlock(Q, w);
        w.blockLlt.compute(w.block);
        w.blockLlt.solveInPlace(w.step);
        w.dir.setZero(n);
        for (std::size_t i = 0; i < f.size(); ++i) w.dir[f[i]] = w.step[static_cast<Index>(i)];
        if (w.dir.cwiseAbs().maxCoeff() <= 1e-14 * std::max(1.0, d.cwiseAbs().maxCoeff())) return;
        const double now = quadratic(Q, q, d, w.Qd);
        double alpha = 1.0;
        for (int ls = 0; ls < 30; ++ls, alpha *= 0.5) {
            w.trial = (d + alpha * w.dir).cwiseMax(lo).cwiseMin(hi);
            if (quadratic(Q, q, w.trial, w.Qd) <= now - 1e-12 * std::abs(now)) break;
        }
        if (quadratic(Q, q, w.trial, w.Qd) >= now) return;
        d = w.trial;
    }
    freeSet(Q, q, lo, hi, d, free, w);
}

}  // namespace

LbfgsResult minimizeStagewise(const StagewiseModel& model, VectorXd& u, const StagewiseOptions& o)
{
    const int N = model.intervals, d = model.dof;
    const int nx = 2 * d, ny = 2 * d + 1, nu = d + 1;  // y = (q, w, t)
    LbfgsResult r;
    VectorXd grad(u.size()), trialGrad(u.size());
    const bool bounded = o.lower.size() == u.size() && o.upper.size() == u.size();
    const VectorXd lower = bounded ? o.lower : VectorXd::Constant(u.size(), -std::numeric_limits<double>::infinity());
    const VectorXd upper = bounded ? o.upper : VectorXd::Constant(u.size(), std::numeric_limits<double>::infinity());
    u = u.cwiseMax(lower).cwiseMin(upper);
    auto projectedNorm = [&](const VectorXd& g) {
        double m = 0.0;
        for (Index i = 0; i < g.size(); ++i) {
            const bool atLower = u[i] <= lower[i] && g[i] > 0, atUpper = u[i] >= upper[i] && g[i] < 0;
            if (!atLower && !atUpper) m = std::max(m, std::abs(g[i]));
        }
        return m;
    };
    double value = model.value(u, grad);
    ++r.evaluations;

    StageExpansion e;
    std::vector<MatrixXd> K(static_cast<std::size_t>(N), MatrixXd::Zero(nu, ny));
    std::vector<VectorXd> kff(static_cast<std::size_t>(N), VectorXd::Zero(nu));
    VectorXd Vx(ny), Qx(ny), Qu(nu), lo(nu), hi(nu), du(nu), yHat(ny), y(ny), trial(u.size());
    MatrixXd Vxx(ny, ny), fx(ny, ny), fu(ny, nu), Qxx(ny, ny), Qux(nu, ny), Quu(nu, nu), Qreg(nu, nu);
    MatrixXd VxxFx(ny, ny), VxxFu(ny, nu), KtQuu(ny, nu), VxxNext(ny, ny);
    VectorXd VxNext(ny), QuuK(nu);
    StageWorkspace work(nu, ny);
    std::vector<bool> free(static_cast<std::size_t>(nu));
    std::vector<double> times(static_cast<std::size_t>(N + 1));
    double mu = 0.0;  // relative to each stage's own diagonal; none while every stage is convex
    constexpr double kMuMin = 1e-10, kMuMax = 1e10;
    InnerStopTest stopTest(o.gradientTolerance, o.maxIterations, o.cancel, o.stallWindow, o.stallTolerance);

    while (true) {
        r.gradientNorm = projectedNorm(grad);
        if (stopTest.stop(value, r)) break;

        model.expand(u, e);
        times[0] = 0.0;
        for (int k = 0; k < N; ++k) times[static_cast<std::size_t>(k + 1)] = times[static_cast<std::size_t>(k)] + u[nu * k + d];

        bool accepted = false;
        while (!accepted && mu <= kMuMax) {
            // Backward pass.
            Vx.setZero();
            Vxx.setZero();
            Vx.head(nx) = e.gN;
            Vxx.topLeftCorner(nx, nx) = e.HN;
            Vx[nx] = e.timeGradient;
            Vxx(nx, nx) = e.timeCurvature;
            double dV1 = 0.0, dV2 = 0.0;
            for (int k = N - 1; k >= 0; --k) {
                const auto ks = static_cast<std::size_t>(k);
                const VectorXd& x = e.x[ks];
                const double h = u[nu * k + d];
                const auto v = u.segment(nu * k, d);
                fx.setIdentity();
                fu.setZero();
                for (int i = 0; i < d; ++i) {
                    fx(i, d + i) = h;
                    fu(i, i) = 0.5 * h * h;
                    fu(i, d) = x[d + i] + h * v[i];
                    fu(d + i, i) = h;
                    fu(d + i, d) = v[i];
                }
                fu(nx, d) = 1.0;
                const MatrixXd& H = e.H[ks];
                const VectorXd& g = e.g[ks];
                Qx.setZero();
                Qx.head(nx) = g.head(nx);
                Qx.noalias() += fx.transpose() * Vx;
                Qu = g.tail(nu);
                Qu.noalias() += fu.transpose() * Vx;
                VxxFx.noalias() = Vxx * fx;
                VxxFu.noalias() = Vxx * fu;
                Qxx.setZero();
                Qxx.topLeftCorner(nx, nx) = H.topLeftCorner(nx, nx);
                Qxx.noalias() += fx.transpose() * VxxFx;
                Qux.setZero();
                Qux.leftCols(nx) = H.bottomLeftCorner(nu, nx);
                Qux.noalias() += fu.transpose() * VxxFx;
                Quu = H.bottomRightCorner(nu, nu);
                Quu.noalias() += fu.transpose() * VxxFu;
                // The recursion's second derivatives, weighted by the next stage's costate.
                for (int i = 0; i < d; ++i) {
                    const double lq = Vx[i], lw = Vx[d + i];
                    Qux(d, d + i) += lq;              // d2 q' / dh dw
                    Quu(i, d) += lq * h + lw;         // d2 q' / dv dh, d2 w' / dv dh
                    Quu(d, i) += lq * h + lw;
                    Quu(d, d) += lq * v[i];           // d2 q' / dh^2
                }
                // Regularise in proportion to the stage's own curvature until it factorises.
                const double scale = std::max(Quu.diagonal().cwiseAbs().maxCoeff(), 1e-300);
                double muK = mu;
                for (;; muK = std::max(10 * muK, 1e-8)) {
                    Qreg = Quu;
                    for (int i = 0; i < nu; ++i) Qreg(i, i) += muK * std::max(std::abs(Quu(i, i)), 1e-12 * scale);
                    if (work.llt.compute(Qreg).info() == Eigen::Success || muK > kMuMax) break;
                }
                for (int i = 0; i < nu; ++i) {
                    lo[i] = lower[nu * k + i] - u[nu * k + i];
                    hi[i] = upper[nu * k + i] - u[nu * k + i];
                }
                VectorXd& kk = kff[ks];
                boxQp(Qreg, Qu, lo, hi, kk, free, work);  // work.llt holds Qreg's factorization
                MatrixXd& Kk = K[ks];
                Kk.setZero();
                collectFree(free, work);
                const auto& f = work.free;
                if (!f.empty()) {
                    work.gains.resize(static_cast<Index>(f.size()), ny);
                    for (std::size_t i = 0; i < f.size(); ++i) work.gains.row(static_cast<Index>(i)) = -Qux.row(f[i]);
                    freeBlock(Qreg, work);
                    work.blockLlt.compute(work.block);
                    work.blockLlt.solveInPlace(work.gains);
                    for (std::size_t i = 0; i < f.size(); ++i) Kk.row(f[i]) = work.gains.row(static_cast<Index>(i));
                }
                dV1 += kk.dot(Qu);
                QuuK.noalias() = Quu * kk;
                dV2 += 0.5 * kk.dot(QuuK);
                KtQuu.noalias() = Kk.transpose() * Quu;
                VxNext = Qx;
                VxNext.noalias() += KtQuu * kk;
                VxNext.noalias() += Kk.transpose() * Qu;
                VxNext.noalias() += Qux.transpose() * kk;
                Vx = VxNext;
                VxxNext = Qxx;
                VxxNext.noalias() += KtQuu * Kk;
                VxxNext.noalias() += Kk.transpose() * Qux;
                VxxNext.noalias() += Qux.transpose() * Kk;
                Vxx = 0.5 * (VxxNext + VxxNext.transpose());
            }

            // Forward pass: closed-loop rollout, Armijo on the expected decrease. A model that
            // promises more than o.implausibleDecrease times the merit is not worth a rollout:
            // the regularisation rises at once (no merit evaluation spent).
            double alpha = 1.0;
            const bool plausible = -(dV1 + dV2) <= o.implausibleDecrease * std::max(1.0, std::abs(value));
            for (int ls = 0; plausible && ls < o.maxLineSearchSteps; ++ls, alpha *= 0.5) {
                const double expected = -(alpha * dV1 + alpha * alpha * dV2);
                if (!(expected > 0)) break;
                yHat.head(nx) = e.x[0];
                yHat[nx] = 0.0;
                for (int k = 0; k < N; ++k) {
                    const auto ks = static_cast<std::size_t>(k);
                    y.head(nx) = e.x[ks];
                    y[nx] = times[ks];
                    y = yHat - y;
                    du = alpha * kff[ks];
                    du.noalias() += K[ks] * y;
                    for (int i = 0; i < nu; ++i)
                        trial[nu * k + i] = std::clamp(u[nu * k + i] + du[i], lower[nu * k + i], upper[nu * k + i]);
                    const double h = trial[nu * k + d];
                    for (int i = 0; i < d; ++i) {
                        const double vi = trial[nu * k + i], wi = yHat[d + i];
                        yHat[i] += h * wi + 0.5 * h * h * vi;
                        yHat[d + i] = wi + h * vi;
                    }
                    yHat[nx] += h;
                }
                // Trials that fail cost only the merit (most iterations of the passage and arm
                // cases try several); the accepted one is evaluated again with its gradient.
                const double tv = model.merit ? model.merit(trial) : model.value(trial, trialGrad);
                ++r.evaluations;
                if (std::isfinite(tv) && value - tv >= o.armijo * expected) {
                    u = trial;
                    if (model.merit) {
                        value = model.value(u, grad);
                        ++r.evaluations;
                    } else {
                        grad = trialGrad;
                        value = tv;
                    }
                    accepted = true;
                    break;
                }
            }
            if (accepted) mu = mu / 4 < kMuMin ? 0.0 : mu / 4;
            else mu = std::max(10 * mu, 1e-6);
        }
        if (!accepted) { r.lineSearchFailed = true; break; }
        ++r.iterations;
        if (o.progress && r.iterations % std::max(1, o.progressInterval) == 0) o.progress(r.iterations, value, u);
    }
    r.value = value;
    return r;
}

}  // namespace variplan
