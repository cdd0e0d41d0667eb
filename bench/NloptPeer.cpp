#include "NloptPeer.h"

#include <nlopt.hpp>
#include <chrono>
#include <cmath>

namespace variplan::bench {

namespace {

/// The decoupled problem as NLopt sees it: variables u, inequality rows d(u) <= 0 and equality rows.
struct Peer {
    const PlanarPkmTimeEnergyProblem& p;
    Eigen::VectorXd zl, zu, gl, gu;
    std::vector<int> eqRows;                  // rows with gl == gu (non-implicit)
    std::vector<std::pair<int, double>> ineq; // (row, sign): sign * (g - bound) <= 0; row < 0: state bound
    std::vector<std::pair<int, double>> stateBounds;  // (z index, sign) for bounds on states
    std::vector<double> ineqBound;
    int evaluations = 0;

    explicit Peer(const PlanarPkmTimeEnergyProblem& problem) : p(problem)
    {
        p.variableBounds(zl, zu);
        p.constraintBounds(gl, gu);
        for (int i = 0; i < p.constraintCount(); ++i) {
            if (p.isImplicitRow(i)) continue;
            if (gl[i] == gu[i]) { eqRows.push_back(i); continue; }
            if (std::isfinite(gu[i])) { ineq.push_back({i, 1.0}); ineqBound.push_back(gu[i]); }
            if (std::isfinite(gl[i])) { ineq.push_back({i, -1.0}); ineqBound.push_back(gl[i]); }
        }
        std::vector<bool> control(static_cast<std::size_t>(p.variableCount()), false);
        for (int j = 0; j < p.controlCount(); ++j) control[static_cast<std::size_t>(p.controlIndex(j))] = true;
        for (int j = 0; j < p.variableCount(); ++j) {
            if (control[static_cast<std::size_t>(j)]) continue;
            if (std::isfinite(zu[j])) stateBounds.push_back({j, 1.0});
            if (std::isfinite(zl[j])) stateBounds.push_back({j, -1.0});
        }
    }

    /// dz/du, dense (7N+4 x 3N), by forward sensitivities of the recursion.
    Eigen::MatrixXd sensitivities(const Eigen::VectorXd& z) const
    {
        const int n = p.intervals(), nu = p.controlCount();
        Eigen::MatrixXd dz = Eigen::MatrixXd::Zero(p.variableCount(), nu);
        for (int j = 0; j < nu; ++j) dz(p.controlIndex(j), j) = 1.0;
        const TimeEnergyProblem& P = p;
        for (int k = 0; k < n; ++k) {
            const double h = z[P.h(k)];
            const Eigen::Vector2d w = z.segment<2>(P.w(k)), v = z.segment<2>(P.v(k));
            // p' = p + h w + h^2/2 v ; w' = w + h v
            dz.middleRows<2>(P.p(k + 1)) = dz.middleRows<2>(P.p(k)) + h * dz.middleRows<2>(P.w(k));
            dz.middleRows<2>(P.w(k + 1)) = dz.middleRows<2>(P.w(k));
            for (int i = 0; i < 2; ++i) {
                dz(P.p(k + 1) + i, 3 * k + i) += 0.5 * h * h;
                dz(P.p(k + 1) + i, 3 * k + 2) += w[i] + h * v[i];
                dz(P.w(k + 1) + i, 3 * k + i) += h;
                dz(P.w(k + 1) + i, 3 * k + 2) += v[i];
            }
        }
        return dz;
    }

    /// Constraint values and their u-gradients for a set of rows (sign-adjusted, minus bounds).
    void rows(const Eigen::VectorXd& u, bool equality, double* result, double* grad)
    {
        Eigen::VectorXd z, g, jac;
        p.expand(u, z);
        p.constraints(z, g);
        Eigen::MatrixXd jz;
        if (grad) {
            p.jacobianValues(z, jac);
            const Eigen::MatrixXd dz = sensitivities(z);
            jz = Eigen::MatrixXd::Zero(p.constraintCount(), p.controlCount());
            const auto& st = p.jacobianStructure();
            for (std::size_t e = 0; e < st.size(); ++e) jz.row(st[e].row) += jac[static_cast<Eigen::Index>(e)] * dz.row(st[e].col);
            if (!equality) stateJac = dz;
        }
        const int nu = p.controlCount();
        if (equality) {
            for (std::size_t r = 0; r < eqRows.size(); ++r) {
                result[r] = g[eqRows[r]] - gl[eqRows[r]];
                if (grad) Eigen::Map<Eigen::RowVectorXd>(grad + r * static_cast<std::size_t>(nu), nu) = jz.row(eqRows[r]);
            }
            return;
        }
        std::size_t r = 0;
        for (std::size_t q = 0; q < ineq.size(); ++q, ++r) {
            const auto [row, sign] = ineq[q];
            result[r] = sign * (g[row] - ineqBound[q]);
            if (grad) Eigen::Map<Eigen::RowVectorXd>(grad + r * static_cast<std::size_t>(nu), nu) = sign * jz.row(row);
        }
        for (const auto& [j, sign] : stateBounds) {
            result[r] = sign > 0 ? z[j] - zu[j] : zl[j] - z[j];
            if (grad) Eigen::Map<Eigen::RowVectorXd>(grad + r * static_cast<std::size_t>(nu), nu) = sign * stateJac.row(j);
            ++r;
        }
    }
    Eigen::MatrixXd stateJac;
};

double objective(unsigned n, const double* x, double* grad, void* data)
{
    Peer& peer = *static_cast<Peer*>(data);
    ++peer.evaluations;
    const Eigen::VectorXd u = Eigen::Map<const Eigen::VectorXd>(x, n);
    Eigen::VectorXd z, gz, gu;
    peer.p.expand(u, z);
    if (grad) {
        peer.p.objectiveGradient(z, gz);
        peer.p.pullBack(z, gz, gu);
        Eigen::Map<Eigen::VectorXd>(grad, n) = gu;
    }
    return peer.p.objective(z);
}

void equalities(unsigned, double* result, unsigned n, const double* x, double* grad, void* data)
{
    static_cast<Peer*>(data)->rows(Eigen::Map<const Eigen::VectorXd>(x, n), true, result, grad);
}

void inequalities(unsigned, double* result, unsigned n, const double* x, double* grad, void* data)
{
    static_cast<Peer*>(data)->rows(Eigen::Map<const Eigen::VectorXd>(x, n), false, result, grad);
}

}  // namespace

PlanResult solveWithNloptAuglag(const PlanarPkmTimeEnergyProblem& problem, double tolerance, int maxEvaluations)
{
    const auto t0 = std::chrono::steady_clock::now();
    Peer peer(problem);
    const unsigned nu = static_cast<unsigned>(problem.controlCount());
    nlopt::opt opt(nlopt::AUGLAG, nu);
    nlopt::opt local(nlopt::LD_LBFGS, nu);
    local.set_xtol_rel(1e-10);
    local.set_ftol_rel(1e-12);
    opt.set_local_optimizer(local);
    const Eigen::VectorXd lo = problem.controlsOf(peer.zl), hi = problem.controlsOf(peer.zu);
    opt.set_lower_bounds(std::vector<double>(lo.data(), lo.data() + nu));
    opt.set_upper_bounds(std::vector<double>(hi.data(), hi.data() + nu));
    opt.set_min_objective(objective, &peer);
    opt.add_equality_mconstraint(equalities, &peer, std::vector<double>(peer.eqRows.size(), tolerance));
    opt.add_inequality_mconstraint(inequalities, &peer, std::vector<double>(peer.ineq.size() + peer.stateBounds.size(), tolerance));
    opt.set_xtol_rel(1e-10);
    opt.set_ftol_rel(1e-10);
    opt.set_maxeval(maxEvaluations);
    const Eigen::VectorXd u0 = problem.initialControls();
    std::vector<double> x(u0.data(), u0.data() + nu);
    double value = 0.0;
    PlanResult r;
    try {
        const nlopt::result res = opt.optimize(x, value);
        r.status = res == nlopt::MAXEVAL_REACHED ? PlanStatus::MaxIterations : PlanStatus::Optimal;
        r.message = "nlopt result " + std::to_string(static_cast<int>(res));
    } catch (const std::exception& e) {
        // NLopt throws "nlopt failure" at tight constraint tolerances although x may be optimal.
        r.status = PlanStatus::Failed;
        r.message = e.what();
    }
    problem.expand(Eigen::Map<const Eigen::VectorXd>(x.data(), nu), r.z);
    r.objective = problem.objective(r.z);
    const Violation v = constraintViolation(problem, r.z);
    r.equalityViolation = v.equality;
    r.inequalityViolation = std::max(v.inequality, v.bounds);
    r.iterations = peer.evaluations;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

}  // namespace variplan::bench
