#include "planning/AugmentedLagrangianSubproblem.h"

#include <algorithm>
#include <map>

namespace variplan {

std::vector<bool> AugmentedLagrangianSubproblem::keptRows(const StagewiseNlp& problem)
{
    const int rows = problem.constraintCount(), n = problem.stageCount(), block = problem.stageOffset(1);
    std::vector<bool> kept(static_cast<std::size_t>(rows), false);
    std::vector<int> first(static_cast<std::size_t>(rows), -1);
    Eigen::VectorXd gl, gu;
    problem.constraintBounds(gl, gu);
    for (int r = 0; r < rows; ++r) kept[static_cast<std::size_t>(r)] = problem.isImplicitRow(r) || gl[r] != gu[r];
    for (const JacobianEntry& e : problem.jacobianStructure()) {
        const int stage = std::min(e.col / block, n);
        int& f = first[static_cast<std::size_t>(e.row)];
        if (f < 0) f = stage;
        else if (f != stage) kept[static_cast<std::size_t>(e.row)] = true;  // spans the stages (sum h_k <= T max)
    }
    return kept;
}

AugmentedLagrangianSubproblem::AugmentedLagrangianSubproblem(const StagewiseNlp& problem, LagrangianModel& model,
                                                             const std::vector<bool>& kept)
    : problem_(problem), model_(model)
{
    std::vector<int> keptIndex(kept.size(), -1);
    for (std::size_t r = 0; r < kept.size(); ++r)
        if (kept[r]) {
            keptIndex[r] = static_cast<int>(rows_.size());
            rows_.push_back(static_cast<int>(r));
        }
    const auto& structure = problem.jacobianStructure();
    std::vector<std::vector<int>> entriesOf(kept.size());
    for (std::size_t e = 0; e < structure.size(); ++e) {
        const auto r = static_cast<std::size_t>(structure[e].row);
        if (kept[r]) {
            jacobian_.push_back({keptIndex[r], structure[e].col});
            keptEntry_.push_back(static_cast<int>(e));
        } else
            entriesOf[r].push_back(static_cast<int>(e));
    }
    // The Hessian's pattern: the problem's, then each penalised row's outer product (lower triangle).
    std::map<std::pair<int, int>, int> at;
    auto position = [&](int row, int col) {
        const auto key = std::make_pair(std::max(row, col), std::min(row, col));
        const auto [it, added] = at.emplace(key, static_cast<int>(hessian_.size()));
        if (added) hessian_.push_back({key.first, key.second});
        return it->second;
    };
    if (problem.hasHessian())
        for (const JacobianEntry& e : problem.hessianStructure()) problemHessianAt_.push_back(position(e.row, e.col));
    for (std::size_t r = 0; r < kept.size(); ++r) {
        if (kept[r] || entriesOf[r].empty()) continue;
        CurvedRow c{static_cast<int>(r), entriesOf[r], {}};
        for (const int a : c.entries)
            for (const int b : c.entries)
                c.pairAt.push_back(structure[static_cast<std::size_t>(a)].col >= structure[static_cast<std::size_t>(b)].col
                                       ? position(structure[static_cast<std::size_t>(a)].col, structure[static_cast<std::size_t>(b)].col)
                                       : -1);
        curved_.push_back(std::move(c));
    }
}

void AugmentedLagrangianSubproblem::constraintBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const
{
    Eigen::VectorXd gl, gu;
    problem_.constraintBounds(gl, gu);
    keptValues(gl, lower);
    keptValues(gu, upper);
}

void AugmentedLagrangianSubproblem::keptValues(const Eigen::VectorXd& all, Eigen::VectorXd& values) const
{
    values.resize(static_cast<Eigen::Index>(rows_.size()));
    for (std::size_t i = 0; i < rows_.size(); ++i) values[static_cast<Eigen::Index>(i)] = all[rows_[i]];
}

double AugmentedLagrangianSubproblem::merit(const Eigen::VectorXd& z, Eigen::VectorXd& gradient) const
{
    return model_.valueFull(z, gradient, rho_);
}

double AugmentedLagrangianSubproblem::objective(const Eigen::VectorXd& z) const { return merit(z, gradient_); }

void AugmentedLagrangianSubproblem::objectiveGradient(const Eigen::VectorXd& z, Eigen::VectorXd& gradient) const
{
    merit(z, gradient);
}

void AugmentedLagrangianSubproblem::constraints(const Eigen::VectorXd& z, Eigen::VectorXd& values) const
{
    problem_.constraints(z, all_);
    keptValues(all_, values);
}

void AugmentedLagrangianSubproblem::jacobianValues(const Eigen::VectorXd& z, Eigen::VectorXd& values) const
{
    merit(z, gradient_);  // leaves the problem's Jacobian at z in the model
    const Eigen::VectorXd& jac = model_.jacobianAtLastEvaluation();
    values.resize(static_cast<Eigen::Index>(keptEntry_.size()));
    for (std::size_t e = 0; e < keptEntry_.size(); ++e) values[static_cast<Eigen::Index>(e)] = jac[keptEntry_[e]];
}

void AugmentedLagrangianSubproblem::evaluateWithDerivatives(const Eigen::VectorXd& z, double& f, Eigen::VectorXd& gradient,
                                                            Eigen::VectorXd& values, Eigen::VectorXd& jacobian) const
{
    f = merit(z, gradient);
    keptValues(model_.rowsAtLastEvaluation(), values);
    jacobianValues(z, jacobian);  // the memo: no second evaluation
}

double AugmentedLagrangianSubproblem::evaluate(const Eigen::VectorXd& z, Eigen::VectorXd& values) const
{
    const double f = model_.meritOnly(z, rho_);
    keptValues(model_.rowsOfLastMeritOnly(), values);
    return f;
}

void AugmentedLagrangianSubproblem::hessianValues(const Eigen::VectorXd& z, double sigma, const Eigen::VectorXd& lambda,
                                                  Eigen::VectorXd& values) const
{
    merit(z, gradient_);  // the penalty's multipliers, the rows and the Jacobian at z
    // The problem's Lagrangian: sigma d L_A / d g_i on the penalised rows, the solver's on the kept.
    lambda_ = sigma * model_.rowCoefficients();
    for (std::size_t i = 0; i < rows_.size(); ++i) lambda_[rows_[i]] = lambda[static_cast<Eigen::Index>(i)];
    values.setZero(static_cast<Eigen::Index>(hessian_.size()));
    if (problem_.hasHessian()) {
        problem_.hessianValues(z, sigma * model_.objectiveScale(), lambda_, hv_);
        for (std::size_t e = 0; e < problemHessianAt_.size(); ++e) values[problemHessianAt_[e]] += hv_[static_cast<Eigen::Index>(e)];
    }
    // The penalty's own curvature: rho s_i^2 on an equality or an active side, 0 on an inactive one.
    const Eigen::VectorXd weight = model_.rowCurvatures(rho_);
    const Eigen::VectorXd& jac = model_.jacobianAtLastEvaluation();
    for (const CurvedRow& c : curved_) {
        const double w = sigma * weight[c.row];
        if (!(w > 0)) continue;
        const std::size_t m = c.entries.size();
        for (std::size_t a = 0; a < m; ++a)
            for (std::size_t b = 0; b < m; ++b)
                if (const int at = c.pairAt[a * m + b]; at >= 0) values[at] += w * jac[c.entries[a]] * jac[c.entries[b]];
    }
}

}  // namespace variplan
