#include "planning/BarrierSolver.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <chrono>
#include <cmath>
#include <sstream>
#include <limits>
#include <vector>

namespace variplan {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// The barrier's terms: each finite bound of each row and variable is one log.
struct Barrier {
    const NlpProblem& problem;
    Eigen::VectorXd xl, xu, gl, gu;
    Eigen::SparseMatrix<double> jacobian;  ///< constant: the rows are linear
    int terms = 0;

    explicit Barrier(const NlpProblem& p) : problem(p)
    {
        problem.variableBounds(xl, xu);
        problem.constraintBounds(gl, gu);
        for (Eigen::Index i = 0; i < xl.size(); ++i) terms += std::isfinite(xl[i]) + std::isfinite(xu[i]);
        for (Eigen::Index i = 0; i < gl.size(); ++i) terms += std::isfinite(gl[i]) + std::isfinite(gu[i]);
    }

    void loadJacobian(const Eigen::VectorXd& x)
    {
        Eigen::VectorXd values;
        problem.jacobianValues(x, values);
        const auto& s = problem.jacobianStructure();
        std::vector<Eigen::Triplet<double>> t;
        t.reserve(s.size());
        for (std::size_t e = 0; e < s.size(); ++e) t.emplace_back(s[e].row, s[e].col, values[static_cast<Eigen::Index>(e)]);
        jacobian.resize(problem.constraintCount(), problem.variableCount());
        jacobian.setFromTriplets(t.begin(), t.end());
    }

    /// - sum log(slack), +inf outside; g = the rows at x.
    double logTerms(const Eigen::VectorXd& x, const Eigen::VectorXd& g) const
    {
        double sum = 0.0;
        auto add = [&](double slack) { sum -= slack > 0 ? std::log(slack) : -kInf; };
        for (Eigen::Index i = 0; i < x.size(); ++i) {
            if (std::isfinite(xl[i])) add(x[i] - xl[i]);
            if (std::isfinite(xu[i])) add(xu[i] - x[i]);
        }
        for (Eigen::Index i = 0; i < g.size(); ++i) {
            if (std::isfinite(gl[i])) add(g[i] - gl[i]);
            if (std::isfinite(gu[i])) add(gu[i] - g[i]);
        }
        return sum;
    }

    double value(double t, const Eigen::VectorXd& x, Eigen::VectorXd& g) const
    {
        problem.constraints(x, g);
        const double logs = logTerms(x, g);
        if (!std::isfinite(logs)) return kInf;
        const double f = problem.objective(x);
        return std::isfinite(f) ? t * f + logs : kInf;
    }

    /// The largest step along dx that keeps every slack positive (linear rows: exact).
    double maxStep(const Eigen::VectorXd& x, const Eigen::VectorXd& g, const Eigen::VectorXd& dx) const
    {
        const Eigen::VectorXd dg = jacobian * dx;
        double step = kInf;
        auto limit = [&](double slack, double rate) {
            if (rate < 0) step = std::min(step, -slack / rate);
        };
        for (Eigen::Index i = 0; i < x.size(); ++i) {
            if (std::isfinite(xl[i])) limit(x[i] - xl[i], dx[i]);
            if (std::isfinite(xu[i])) limit(xu[i] - x[i], -dx[i]);
        }
        for (Eigen::Index i = 0; i < g.size(); ++i) {
            if (std::isfinite(gl[i])) limit(g[i] - gl[i], dg[i]);
            if (std::isfinite(gu[i])) limit(gu[i] - g[i], -dg[i]);
        }
        return step;
    }
};
}  // namespace

PlanResult solveByBarrier(const NlpProblem& problem, const BarrierOptions& options)
{
    const auto t0 = std::chrono::steady_clock::now();
    PlanResult r;
    r.method = "log-barrier interior point (sparse Newton)";
    auto finish = [&](PlanStatus status, std::string message) {
        r.status = status;
        r.message = std::move(message);
        r.objective = problem.objective(r.z);
        const Violation v = constraintViolation(problem, r.z);
        r.equalityViolation = v.equality;
        r.inequalityViolation = std::max(v.inequality, v.bounds);
        r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return r;
    };
    Barrier barrier(problem);
    Eigen::VectorXd x = problem.initialPoint(), g;
    r.z = x;
    for (Eigen::Index i = 0; i < barrier.gl.size(); ++i)
        if (barrier.gl[i] == barrier.gu[i]) return finish(PlanStatus::Failed, "the barrier method takes no equality rows");
    barrier.loadJacobian(x);
    const int n = problem.variableCount(), m = barrier.terms;
    if (!std::isfinite(barrier.value(1.0, x, g)))
        return finish(PlanStatus::Failed, "the start is not strictly inside every bound (or the objective is not finite there)");

    // The Newton matrix t H_f + J^T W J + X^-2 (lower triangle): its pattern (the objective's Hessian,
    // J^T J's, the diagonal) built and analysed once; each step writes the values in place.
    const auto& hs = problem.hessianStructure();
    const auto& js = problem.jacobianStructure();
    std::vector<std::vector<std::pair<int, double>>> rowEntries(static_cast<std::size_t>(g.size()));
    {
        Eigen::VectorXd jv;
        problem.jacobianValues(x, jv);
        for (std::size_t e = 0; e < js.size(); ++e) rowEntries[static_cast<std::size_t>(js[e].row)].push_back({js[e].col, jv[static_cast<Eigen::Index>(e)]});
    }
    std::vector<Eigen::Triplet<double>> pattern;
    for (const JacobianEntry& e : hs) pattern.emplace_back(std::max(e.row, e.col), std::min(e.row, e.col), 0.0);
    for (int i = 0; i < n; ++i) pattern.emplace_back(i, i, 0.0);
    for (const auto& row : rowEntries)
        for (const auto& [c1, v1] : row)
            for (const auto& [c2, v2] : row)
                if (c1 >= c2) pattern.emplace_back(c1, c2, 0.0);
    Eigen::SparseMatrix<double> H(n, n);
    H.setFromTriplets(pattern.begin(), pattern.end());
    H.makeCompressed();
    auto slot = [&H](int r, int c) { return static_cast<int>(&H.coeffRef(std::max(r, c), std::min(r, c)) - H.valuePtr()); };
    std::vector<int> hessianSlot, diagonalSlot(static_cast<std::size_t>(n));
    for (const JacobianEntry& e : hs) hessianSlot.push_back(slot(e.row, e.col));
    for (int i = 0; i < n; ++i) diagonalSlot[static_cast<std::size_t>(i)] = slot(i, i);
    struct RowPair { int slot; double product; };  // one entry of J_r^T J_r in H
    std::vector<std::vector<RowPair>> rowPairs(rowEntries.size());
    for (std::size_t r = 0; r < rowEntries.size(); ++r)
        for (const auto& [c1, v1] : rowEntries[r])
            for (const auto& [c2, v2] : rowEntries[r])
                if (c1 >= c2) rowPairs[r].push_back({slot(c1, c2), v1 * v2});
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::NaturalOrdering<int>> ldlt;
    ldlt.analyzePattern(H);
    Eigen::VectorXd hv, grad, rowGradient(g.size());
    const Eigen::SparseMatrix<double> jt = barrier.jacobian.transpose();

    double t = m / std::max(1.0, std::abs(problem.objective(x)));
    int newton = 0;
    for (;;) {
        // Centre: Newton on t f - sum log(slacks) until the decrement is small.
        for (;;) {
            if (options.cancel && options.cancel->isCancelled()) {
                r.z = x;
                r.iterations = newton;
                return finish(PlanStatus::Cancelled, "cancelled");
            }
            if (newton >= options.maxNewtonIterations) {
                r.z = x;
                r.iterations = newton;
                return finish(PlanStatus::MaxIterations, std::to_string(newton) + " Newton steps without reaching the gap");
            }
            problem.constraints(x, g);
            problem.objectiveGradient(x, grad);
            problem.hessianValues(x, t, Eigen::VectorXd::Zero(g.size()), hv);
            grad *= t;
            double* h = H.valuePtr();
            std::fill(h, h + H.nonZeros(), 0.0);
            for (std::size_t e = 0; e < hessianSlot.size(); ++e) h[hessianSlot[e]] += hv[static_cast<Eigen::Index>(e)];
            for (Eigen::Index i = 0; i < g.size(); ++i) {
                double w = 0.0, d = 0.0;
                if (std::isfinite(barrier.gl[i])) { const double sl = g[i] - barrier.gl[i]; w += 1 / (sl * sl); d -= 1 / sl; }
                if (std::isfinite(barrier.gu[i])) { const double sl = barrier.gu[i] - g[i]; w += 1 / (sl * sl); d += 1 / sl; }
                rowGradient[i] = d;
                for (const RowPair& p : rowPairs[static_cast<std::size_t>(i)]) h[p.slot] += w * p.product;
            }
            for (int i = 0; i < n; ++i) {
                double w = 0.0, d = 0.0;
                if (std::isfinite(barrier.xl[i])) { const double sl = x[i] - barrier.xl[i]; w += 1 / (sl * sl); d -= 1 / sl; }
                if (std::isfinite(barrier.xu[i])) { const double sl = barrier.xu[i] - x[i]; w += 1 / (sl * sl); d += 1 / sl; }
                grad[i] += d;
                h[diagonalSlot[static_cast<std::size_t>(i)]] += w;
            }
            grad += jt * rowGradient;
            ldlt.factorize(H);
            if (ldlt.info() != Eigen::Success) {
                r.z = x;
                r.iterations = newton;
                return finish(PlanStatus::Failed, "the Newton system is not positive definite (is the objective convex?)");
            }
            const Eigen::VectorXd dx = -ldlt.solve(grad);
            ++newton;
            const double decrement = -grad.dot(dx);  // lambda^2
            // Centred enough: lambda^2 / 2 bounds t f - t f(x*(t)) + ... (Boyd and Vandenberghe 9.5.1).
            if (decrement <= options.centring) break;
            // Backtracking from the largest step that stays inside (Armijo, 1/4 of the decrease).
            double step = std::min(1.0, 0.99 * barrier.maxStep(x, g, dx));
            const double phi = barrier.value(t, x, g);
            Eigen::VectorXd trial, gt;
            // Below what phi's rounding can show (t f is large at the end), the decrease cannot be
            // seen: the step is taken as Newton's own.
            const double noise = 1e-13 * (std::abs(phi) + 1.0);
            for (;;) {
                trial = x + step * dx;
                const double value = barrier.value(t, trial, gt);
                if (value <= phi - 0.25 * step * decrement || (std::isfinite(value) && step * decrement < noise)) break;
                step *= 0.5;
                if (step < 1e-12) break;
            }
            if (step < 1e-12) break;  // no decrease left at this t: as centred as doubles allow
            x = trial;
        }
        const double f = problem.objective(x);
        if (m / t <= options.relativeGap * std::max(1.0, std::abs(f))) {
            r.z = x;
            r.iterations = newton;
            std::ostringstream text;
            text.precision(1);
            text << std::scientific << "optimal: duality gap <= " << m / t << " (" << m << " barrier terms, t = " << t << ")";
            return finish(PlanStatus::Optimal, text.str());
        }
        t *= options.barrierIncrease;
    }
}

}  // namespace variplan
