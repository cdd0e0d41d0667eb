#pragma once
// The augmented Lagrangian's inner problem for a whole-trajectory solver (issue 23 item 3): the
// merit L_A(z; lambda, rho) of LagrangianModel over all the variables z -- the states variables
// too, not rolled out from the controls -- as an NlpProblem the interior point solves:
//   min L_A(z)  s.t.  the kept rows of g,  zl <= z <= zu.
// The merit carries the equality rows outside the recursion (target, passages); the interior point
// keeps the start, the recursion and every inequality row (forces, margins, T <= T max) as its
// constraints and every bound as a barrier. The DDP inner loop minimises the merit over the
// controls alone, the states by the recursion (single shooting), the bounds on the states
// penalised and those on the controls clamped stage by stage: far from the optimum its path hangs
// on the last bits of its start (docs/notebook/2026-12-24-d-global-active-set.md). Inequality rows
// in the merit too (max(0, .)^2 terms, their curvature switching on and off) made the interior
// point fail for its inertia on seed001-passage N = 100 in 4 of 6 ensemble members; kept as
// constraints, no member failed (docs/notebook/2026-12-24-e-al-on-the-interior-point.md).
// The Hessian: the problem's Lagrangian Hessian with the penalty's multipliers d L_A / d g_i on the
// merit's rows and the solver's on the kept ones, plus rho s_i^2 grad g_i grad g_i^T of each merit
// row (each within one stage: its pattern is added once, at construction).

#include "planning/LagrangianModel.h"
#include "planning/NlpProblem.h"

#include <vector>

namespace variplan {

class AugmentedLagrangianSubproblem final : public NlpProblem {
public:
    /// The rows a whole-trajectory inner solver keeps as constraints: the start and the recursion
    /// (isImplicitRow), every inequality row, and every row whose entries lie in more than one stage.
    static std::vector<bool> keptRows(const StagewiseNlp& problem);

    /// model: built over problem's full variables with keptRows(problem) kept out; rho: the penalty
    /// of the outer iteration (setPenalty changes it).
    AugmentedLagrangianSubproblem(const StagewiseNlp& problem, LagrangianModel& model, const std::vector<bool>& kept);
    void setPenalty(double rho) { rho_ = rho; }
    /// The kept rows, in the problem's numbering (row i of this problem is keptRow(i) of the problem's).
    int keptRowCount() const { return static_cast<int>(rows_.size()); }
    int keptRow(int i) const { return rows_[static_cast<std::size_t>(i)]; }

    int variableCount() const override { return problem_.variableCount(); }
    int constraintCount() const override { return static_cast<int>(rows_.size()); }
    void variableBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override { problem_.variableBounds(lower, upper); }
    void constraintBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const override;
    Eigen::VectorXd initialPoint() const override { return problem_.initialPoint(); }
    double objective(const Eigen::VectorXd& z) const override;
    void objectiveGradient(const Eigen::VectorXd& z, Eigen::VectorXd& gradient) const override;
    void constraints(const Eigen::VectorXd& z, Eigen::VectorXd& values) const override;
    const std::vector<JacobianEntry>& jacobianStructure() const override { return jacobian_; }
    void jacobianValues(const Eigen::VectorXd& z, Eigen::VectorXd& values) const override;
    void evaluateWithDerivatives(const Eigen::VectorXd& z, double& f, Eigen::VectorXd& gradient, Eigen::VectorXd& values,
                                 Eigen::VectorXd& jacobian) const override;
    double evaluate(const Eigen::VectorXd& z, Eigen::VectorXd& values) const override;
    bool hasHessian() const override { return problem_.hasHessian(); }
    const std::vector<JacobianEntry>& hessianStructure() const override { return hessian_; }
    void hessianValues(const Eigen::VectorXd& z, double sigma, const Eigen::VectorXd& lambda, Eigen::VectorXd& values) const override;

private:
    /// The merit and its gradient at z (LagrangianModel memoises the last point), the rows and
    /// Jacobian of the problem left in the model.
    double merit(const Eigen::VectorXd& z, Eigen::VectorXd& gradient) const;
    void keptValues(const Eigen::VectorXd& all, Eigen::VectorXd& values) const;

    const StagewiseNlp& problem_;
    LagrangianModel& model_;
    double rho_ = 1.0;
    std::vector<int> rows_;              ///< the kept rows, in the problem's order
    std::vector<int> keptEntry_;         ///< for each of jacobian_'s entries, the problem's entry
    std::vector<JacobianEntry> jacobian_, hessian_;
    std::vector<int> problemHessianAt_;  ///< position in hessian_ of each of the problem's Hessian entries
    /// For each penalised row: its Jacobian entries (the problem's order) and, for every pair
    /// (a, b) of them with col a >= col b, the position in hessian_.
    struct CurvedRow {
        int row;
        std::vector<int> entries;
        std::vector<int> pairAt;  ///< entries.size()^2, -1 for a pair above the diagonal
    };
    std::vector<CurvedRow> curved_;
    mutable Eigen::VectorXd all_, gradient_, lambda_, hv_;
};

}  // namespace variplan
