#include "planning/NlpProblem.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace variplan {

Violation constraintViolation(const NlpProblem& p, const Eigen::VectorXd& z)
{
    Eigen::VectorXd zl, zu, gl, gu, g;
    p.variableBounds(zl, zu);
    p.constraintBounds(gl, gu);
    p.constraints(z, g);
    Violation v;
    for (Eigen::Index i = 0; i < z.size(); ++i)
        v.bounds = std::max({v.bounds, zl[i] - z[i], z[i] - zu[i]});
    for (Eigen::Index i = 0; i < g.size(); ++i) {
        const double viol = std::max({0.0, gl[i] - g[i], g[i] - gu[i]});
        if (gl[i] == gu[i]) v.equality = std::max(v.equality, viol);
        else v.inequality = std::max(v.inequality, viol);
    }
    return v;
}

GradientCheck checkGradients(const NlpProblem& p, const Eigen::VectorXd& z, double step)
{
    GradientCheck r;
    Eigen::VectorXd grad, jac;
    p.objectiveGradient(z, grad);
    p.jacobianValues(z, jac);
    const auto& structure = p.jacobianStructure();
    // Analytic Jacobian column by column, for comparison with finite differences.
    std::vector<std::vector<std::pair<int, double>>> byCol(static_cast<std::size_t>(p.variableCount()));
    for (std::size_t e = 0; e < structure.size(); ++e)
        byCol[static_cast<std::size_t>(structure[e].col)].push_back({structure[e].row, jac[static_cast<Eigen::Index>(e)]});
    Eigen::VectorXd gp, gm;
    for (int j = 0; j < p.variableCount(); ++j) {
        const double h = step * std::max(1.0, std::abs(z[j]));
        Eigen::VectorXd zp = z, zm = z;
        zp[j] += h;
        zm[j] -= h;
        const double fd = (p.objective(zp) - p.objective(zm)) / (2 * h);
        r.objectiveError = std::max(r.objectiveError, std::abs(fd - grad[j]) / std::max(1.0, std::abs(fd)));
        p.constraints(zp, gp);
        p.constraints(zm, gm);
        const Eigen::VectorXd col = (gp - gm) / (2 * h);
        Eigen::VectorXd analytic = Eigen::VectorXd::Zero(col.size());
        std::set<int> declared;
        for (const auto& [row, value] : byCol[static_cast<std::size_t>(j)]) {
            analytic[row] += value;
            declared.insert(row);
        }
        for (Eigen::Index i = 0; i < col.size(); ++i) {
            const double err = std::abs(col[i] - analytic[i]) / std::max(1.0, std::abs(col[i]));
            if (!declared.count(static_cast<int>(i)) && std::abs(col[i]) > 1e-6) ++r.missingEntries;
            if (err > r.jacobianError) {
                r.jacobianError = err;
                r.worstRow = static_cast<int>(i);
                r.worstCol = j;
            }
        }
    }
    return r;
}

}  // namespace variplan

namespace variplan {

double checkHessian(const NlpProblem& p, const Eigen::VectorXd& z, double sigma, const Eigen::VectorXd& lambda,
                    double step)
{
    if (!p.hasHessian()) return 0.0;
    const auto& js = p.jacobianStructure();
    // Gradient of the Lagrangian sigma f + lambda^T g.
    auto lagrangianGradient = [&](const Eigen::VectorXd& x) {
        Eigen::VectorXd g, jac;
        p.objectiveGradient(x, g);
        g *= sigma;
        p.jacobianValues(x, jac);
        for (std::size_t e = 0; e < js.size(); ++e) g[js[e].col] += lambda[js[e].row] * jac[static_cast<Eigen::Index>(e)];
        return g;
    };
    Eigen::VectorXd values;
    p.hessianValues(z, sigma, lambda, values);
    const int n = p.variableCount();
    Eigen::MatrixXd analytic = Eigen::MatrixXd::Zero(n, n);
    const auto& hs = p.hessianStructure();
    for (std::size_t e = 0; e < hs.size(); ++e) {
        analytic(hs[e].row, hs[e].col) += values[static_cast<Eigen::Index>(e)];
        if (hs[e].row != hs[e].col) analytic(hs[e].col, hs[e].row) += values[static_cast<Eigen::Index>(e)];
    }
    double worst = 0.0;
    for (int j = 0; j < n; ++j) {
        const double h = step * std::max(1.0, std::abs(z[j]));
        Eigen::VectorXd zp = z, zm = z;
        zp[j] += h;
        zm[j] -= h;
        const Eigen::VectorXd col = (lagrangianGradient(zp) - lagrangianGradient(zm)) / (2 * h);
        // Relative to the column's scale: finite-difference noise grows with its largest entry.
        const double scale = std::max(1.0, col.cwiseAbs().maxCoeff());
        for (int i = 0; i < n; ++i) worst = std::max(worst, std::abs(col[i] - analytic(i, j)) / scale);
    }
    return worst;
}

}  // namespace variplan
