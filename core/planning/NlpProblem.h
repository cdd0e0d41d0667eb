#pragma once
// A smooth nonlinear program, the one object every planning solver works on (AL, Ipopt, NLopt):
//   min f(z)  s.t.  zl <= z <= zu,  gl <= g(z) <= gu   (gl = gu for an equality).
// First derivatives are exact; the constraint Jacobian is sparse, given as a fixed list of
// (row, column) entries whose values come in the same order.

#include <Eigen/Core>
#include <vector>

namespace variplan {

struct JacobianEntry {
    int row;
    int col;
};

class NlpProblem {
public:
    virtual ~NlpProblem() = default;
    virtual int variableCount() const = 0;
    virtual int constraintCount() const = 0;
    virtual void variableBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const = 0;
    virtual void constraintBounds(Eigen::VectorXd& lower, Eigen::VectorXd& upper) const = 0;
    virtual Eigen::VectorXd initialPoint() const = 0;
    virtual double objective(const Eigen::VectorXd& z) const = 0;
    virtual void objectiveGradient(const Eigen::VectorXd& z, Eigen::VectorXd& gradient) const = 0;
    virtual void constraints(const Eigen::VectorXd& z, Eigen::VectorXd& values) const = 0;
    virtual const std::vector<JacobianEntry>& jacobianStructure() const = 0;
    virtual void jacobianValues(const Eigen::VectorXd& z, Eigen::VectorXd& values) const = 0;
    /// f, its gradient, g and the Jacobian's values at z in one call, for solvers that need all four
    /// at every point (the AL's merit, Ipopt's derivative callbacks). A problem whose terms share
    /// work overrides it; by default the four calls.
    virtual void evaluateWithDerivatives(const Eigen::VectorXd& z, double& f, Eigen::VectorXd& gradient, Eigen::VectorXd& values,
                                         Eigen::VectorXd& jacobian) const
    {
        f = objective(z);
        objectiveGradient(z, gradient);
        constraints(z, values);
        jacobianValues(z, jacobian);
    }

    /// f and g at z in one call, without derivatives (line-search trials). By default the two calls.
    virtual double evaluate(const Eigen::VectorXd& z, Eigen::VectorXd& values) const
    {
        constraints(z, values);
        return objective(z);
    }

    /// Optional exact Hessian of the Lagrangian sigma f + lambda^T g, lower triangle (row >= col).
    /// Solvers fall back to a quasi-Newton approximation when a problem has none.
    virtual bool hasHessian() const { return false; }
    virtual const std::vector<JacobianEntry>& hessianStructure() const
    {
        static const std::vector<JacobianEntry> none;
        return none;
    }
    virtual void hessianValues(const Eigen::VectorXd& /*z*/, double /*sigma*/, const Eigen::VectorXd& /*lambda*/,
                               Eigen::VectorXd& values) const
    {
        values.resize(0);
    }
};

/// An NLP whose states follow from a control vector u by an explicit recursion (Khoukhi et al.'s (2005)
/// decoupled model): z = expand(u) satisfies the recursion rows exactly, so a solver may work on u
/// alone (the paper's variables v_k, h_k) and pull gradients back through the recursion.
class DecoupledNlp : public NlpProblem {
public:
    virtual int controlCount() const = 0;
    virtual Eigen::VectorXd initialControls() const = 0;
    /// The controls contained in a full variable vector (bounds included: controlsOf(zl)).
    virtual Eigen::VectorXd controlsOf(const Eigen::VectorXd& z) const = 0;
    /// Position in z of control j.
    virtual int controlIndex(int j) const = 0;
    /// Full variable vector: the controls, and the states they generate from the start state.
    virtual void expand(const Eigen::VectorXd& u, Eigen::VectorXd& z) const = 0;
    /// Gradient wrt u of a function F(z(u)), given dF/dz at z = expand(u) (adjoint sweep).
    virtual void pullBack(const Eigen::VectorXd& z, const Eigen::VectorXd& gradientZ, Eigen::VectorXd& gradientU) const = 0;
    /// Rows that expand() satisfies by construction (start state, recursion).
    virtual bool isImplicitRow(int row) const = 0;
};

/// A decoupled NLP on Khoukhi et al.'s (2005) constant-acceleration recursion, laid out stage by stage: stage
/// k < N holds [q_k, w_k, v_k, h_k] (3 dof + 1 entries) from stageOffset(k), the last [q_N, w_N];
/// control j of stage k is u[(dof + 1) k + j]. A stagewise (DDP) inner solver iterates on it.
class StagewiseNlp : public DecoupledNlp {
public:
    virtual int stageCount() const = 0;  ///< N
    virtual int stageDof() const = 0;    ///< dof
    virtual int stageOffset(int k) const = 0;
};

/// Largest violation of the variable bounds and of the equality / inequality constraints at z.
struct Violation {
    double bounds = 0.0;
    double equality = 0.0;
    double inequality = 0.0;
    double max() const { return std::max(bounds, std::max(equality, inequality)); }
};
Violation constraintViolation(const NlpProblem& problem, const Eigen::VectorXd& z);

/// Finite-difference check of the objective gradient and every Jacobian entry (central
/// differences, step `step` scaled by max(1, |z_i|)); returns the largest relative error
/// |analytic - fd| / max(1, |fd|) and, when asked, where it happened.
struct GradientCheck {
    double objectiveError = 0.0;
    double jacobianError = 0.0;
    int worstRow = -1, worstCol = -1;
    /// Nonzeros of the finite-difference Jacobian outside the declared sparsity (a structure bug).
    int missingEntries = 0;
};
GradientCheck checkGradients(const NlpProblem& problem, const Eigen::VectorXd& z, double step = 1e-6);

/// Largest error of the exact Hessian of sigma f + lambda^T g against central differences of
/// its gradient, relative to each column's largest entry (0 when the problem has no Hessian).
double checkHessian(const NlpProblem& problem, const Eigen::VectorXd& z, double sigma, const Eigen::VectorXd& lambda,
                    double step = 1e-6);

}  // namespace variplan
