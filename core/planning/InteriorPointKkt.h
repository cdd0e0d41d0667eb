#pragma once
// The Newton step of VariPlan's primal-dual interior-point solver (InteriorPointSolver.h), from the
// condensed KKT system of Wächter & Biegler (2006), eq. 13:
//   [ W + Sigma + dw I   A^T   ] [dy]     [ grad f + A^T lambda - mu/(y - L) + mu/(U - y) ]
//   [ A                 -dc I  ] [dl] = - [ c(y)                                          ]
// over y = (x, s) (the problem's variables and one slack per inequality row, c(y) = g(x) - s there),
// Sigma = zL/(y - L) + zU/(U - y), the bound multipliers' steps recovered afterwards. The matrix is
// assembled from the problem's fixed Jacobian and Hessian patterns (the time-energy problem's Hessian is
// block diagonal by stage, its Jacobian couples neighbouring stages) and factorised by a sparse LDL^T
// that does not pivot (FixedPatternLdlt.h), in an order that keeps its pivots away from zero with little fill
// (KktEliminationOrder.h): O(N) work per step.
// Its pattern is analysed once; each step refactorises the values. The inertia comes from D's signs
// (Sylvester's law): a step is taken only when it has ny positive and m negative eigenvalues, W being
// shifted by dw until it has (the regularisation of Wächter & Biegler, Algorithm IC).

#include "planning/FixedPatternLdlt.h"
#include "planning/NlpProblem.h"

#include <Eigen/Sparse>
#include <vector>

namespace variplan {

/// The damping factor kappa_d of the barrier of a variable bounded on one side only.
inline constexpr double kBarrierDamping = 1e-5;

/// One iterate of the interior-point method in the solver's (scaled) terms: y = (x, s), the multipliers
/// lambda of c(y) = 0 and the bound multipliers zL, zU (0 where a bound is infinite).
struct InteriorPointIterate {
    Eigen::VectorXd y, lambda, zL, zU;
};

/// The step of every part of the iterate.
struct InteriorPointStep {
    Eigen::VectorXd dy, dLambda, dzL, dzU;
};

/// The scaled problem as the KKT system sees it at an iterate: the Jacobian of c(y) as (row, column,
/// value) in a fixed pattern, the Hessian of the Lagrangian over x (lower triangle), and the bounds.
class InteriorPointKkt {
public:
    /// jacobian: the pattern of dc/dy (slack columns included); hessian: the lower triangle of the
    /// Lagrangian's Hessian over the first `primal` entries of y. Bounds of size ny, +-inf where absent.
    InteriorPointKkt(int ny, int m, std::vector<JacobianEntry> jacobian, std::vector<JacobianEntry> hessian,
                     Eigen::VectorXd lower, Eigen::VectorXd upper);

    int primalCount() const { return ny_; }
    int rowCount() const { return m_; }

    /// Factorises the KKT matrix at the iterate with Jacobian values `jac` and Hessian values `hess`
    /// (in the patterns' orders) for barrier parameter mu, raising dw from the previous step's until the
    /// inertia is right.
    /// Returns false when no dw up to 1e40 gives it (the step cannot be computed).
    bool factorise(const InteriorPointIterate& it, const Eigen::VectorXd& jac, const Eigen::VectorXd& hess, double mu);
    /// The regularisation the last factorisation used (0 when none was needed).
    double primalShift() const { return dw_; }
    double dualShift() const { return dc_; }

    /// The step for barrier parameter mu, given the gradient of f (size ny) and c(y) at the iterate.
    InteriorPointStep step(const InteriorPointIterate& it, double mu, const Eigen::VectorXd& gradient,
                           const Eigen::VectorXd& constraints) const;
    /// The primal-dual step for a right-hand side of the KKT system (the second-order correction
    /// replaces the constraints' part): solve for (dy, dLambda).
    void solve(const Eigen::VectorXd& rhsPrimal, const Eigen::VectorXd& rhsDual, Eigen::VectorXd& dy,
               Eigen::VectorXd& dLambda) const;
    /// r_y = grad f + A^T lambda - mu/(y - L) + mu/(U - y) (barrier gradient of the Lagrangian).
    Eigen::VectorXd barrierGradient(const InteriorPointIterate& it, double mu, const Eigen::VectorXd& gradient) const;
    /// The Jacobian's values at the current iterate (factorise() sets them too).
    void setJacobian(const Eigen::VectorXd& jac) { jac_ = jac; }
    /// A^T v for the Jacobian values last set.
    Eigen::VectorXd transposeTimes(const Eigen::VectorXd& v) const;
    Eigen::VectorXd times(const Eigen::VectorXd& dy) const;

    const Eigen::VectorXd& lower() const { return lower_; }
    const Eigen::VectorXd& upper() const { return upper_; }
    bool hasLower(int i) const { return hasLower_[static_cast<size_t>(i)]; }
    bool hasUpper(int i) const { return hasUpper_[static_cast<size_t>(i)]; }

private:
    enum class Outcome { Factorised, WrongInertia, Singular };
    Outcome factoriseWith(const InteriorPointIterate& it, double dw, double dc);
    /// The elimination order (KktEliminationOrder.h) and the matrix's pattern in it, at the first
    /// factorisation's values.
    void analyse(const Eigen::VectorXd& hess);
    void computeEliminationOrder(const Eigen::VectorXd& hess);
    /// The bound multipliers' steps from dy and the complementarity rows' right-hand sides.
    void boundSteps(const InteriorPointIterate& it, const Eigen::VectorXd& rzL, const Eigen::VectorXd& rzU,
                    InteriorPointStep& s) const;
    /// (primal, dual) in the elimination order matrix_ is held in, and back.
    Eigen::VectorXd toEliminationOrder(const Eigen::VectorXd& primal, const Eigen::VectorXd& dual) const;
    void fromEliminationOrder(const Eigen::VectorXd& x, Eigen::VectorXd& primal, Eigen::VectorXd& dual) const;
    /// The condensed matrix (as factorised, shifts included) times (dy, dLambda).
    void multiply(const Eigen::VectorXd& dy, const Eigen::VectorXd& dLambda, Eigen::VectorXd& top, Eigen::VectorXd& bottom) const;

    int ny_, m_;
    std::vector<JacobianEntry> jacobian_, hessian_;
    Eigen::VectorXd lower_, upper_;
    std::vector<bool> hasLower_, hasUpper_;
    /// Where each unknown (y, then the rows' multipliers) is eliminated: matrix_ is held in this order.
    std::vector<int> position_;
    Eigen::SparseMatrix<double> matrix_;  ///< upper triangle, (ny + m)^2, in elimination order
    // Where each contribution lands in matrix_'s value array.
    std::vector<int> hessianSlot_, jacobianSlot_, diagonalSlot_;
    Eigen::VectorXd jac_, hess_;  ///< the values of the last factorisation
    FixedPatternLdlt ldlt_;
    bool analysed_ = false, needsDualShift_ = false;
    double dw_ = 0.0, dwLast_ = 0.0, dc_ = 0.0;
};

}  // namespace variplan
