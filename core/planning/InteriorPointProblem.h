#pragma once
// An NlpProblem in the interior-point solver's terms (InteriorPointSolver.h): variables y = (x, s),
// one slack s per inequality row, and equality rows only,
//   c(y) = ( scaled g_E(x) - its value,  scaled g_I(x) - s,  x_i - value for a fixed variable ),
// each slack bounded by its row's scaled bounds. f and each row are scaled by Ipopt's gradient-based
// rule at the start (largest gradient entry 100 at most), so the solver's tolerances and iteration
// counts compare with Ipopt's. Fixed variables (lower == upper) become equality rows, as Ipopt's
// "make_parameter" removes them.

#include "planning/NlpProblem.h"

#include <vector>

namespace variplan {

class InteriorPointProblem {
public:
    /// Scales at x0 (which must be where the problem is finite).
    InteriorPointProblem(const NlpProblem& problem, const Eigen::VectorXd& x0);

    int primalCount() const { return ny_; }  ///< size of y
    int rowCount() const { return m_; }      ///< rows of c
    int variableCount() const { return n_; }  ///< size of x
    /// The pattern of dc/dy: the problem's entries, then -1 per slack, then 1 per fixed variable.
    const std::vector<JacobianEntry>& jacobianStructure() const { return jacobian_; }
    const std::vector<JacobianEntry>& hessianStructure() const { return problem_.hessianStructure(); }
    /// Bounds of y, +-inf where there is none.
    const Eigen::VectorXd& lower() const { return lower_; }
    const Eigen::VectorXd& upper() const { return upper_; }
    double objectiveScale() const { return objectiveScale_; }
    const Eigen::VectorXd& rowScale() const { return rowScale_; }

    /// The slacks' values for the problem's rows g: the scaled inequality rows.
    Eigen::VectorXd slacksFor(const Eigen::VectorXd& g) const;
    /// Scaled f and c at y. Throws what the problem throws.
    double evaluate(const Eigen::VectorXd& y, Eigen::VectorXd& c) const;
    /// Scaled f, its gradient over y, c and the Jacobian's values (jacobianStructure()'s order) at y.
    double evaluateWithDerivatives(const Eigen::VectorXd& y, Eigen::VectorXd& gradient, Eigen::VectorXd& c,
                                   Eigen::VectorXd& jac) const;
    /// The Hessian of the scaled Lagrangian f + lambda^T c over x (hessianStructure()'s order).
    void hessian(const Eigen::VectorXd& y, const Eigen::VectorXd& lambda, Eigen::VectorXd& values) const;
    /// The largest violation of the problem's own rows (unscaled) for c.
    double unscaledViolation(const Eigen::VectorXd& c) const;
    /// The problem's multipliers (grad f + sum y_i grad g_i + yz = 0) from the scaled ones.
    void unscaledMultipliers(const Eigen::VectorXd& lambda, const Eigen::VectorXd& zL, const Eigen::VectorXd& zU,
                             Eigen::VectorXd& rows, Eigen::VectorXd& bounds) const;

private:
    void constraintsOf(const Eigen::VectorXd& y, const Eigen::VectorXd& g, Eigen::VectorXd& c) const;

    const NlpProblem& problem_;
    int n_ = 0, m_ = 0, ny_ = 0;
    Eigen::VectorXd xl_, xu_, gl_, gu_, rowScale_, lower_, upper_;
    double objectiveScale_ = 1.0;
    std::vector<int> inequality_, fixed_, slackOfRow_;
    std::vector<JacobianEntry> jacobian_;
    mutable Eigen::VectorXd g_;  ///< the rows of the last evaluation
};

}  // namespace variplan
