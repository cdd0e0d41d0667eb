#pragma once
// A stagewise Newton (DDP) inner loop for the augmented Lagrangian on Khoukhi et al.'s (2005) decoupled model:
// it minimises the same merit L_A(u) as the L-BFGS inner loop, over the same controls
// u_k = (v_k, h_k) with the states x_k = (q_k, w_k) by the recursion
//   q_{k+1} = q_k + h_k w_k + h_k^2/2 v_k,   w_{k+1} = w_k + h_k v_k,
// but with second-order information taken stage by stage (Mayne's DDP; Pantoja's stagewise
// Newton; control limits as in Tassa, Mansard & Todorov 2014):
//  - the merit's exact Hessian is block diagonal per stage once the recursion is the dynamics, so
//    each stage gives a quadratic model over (x_k, u_k); a row that sums the h_k (T <= T max) is
//    carried by an extra state t_{k+1} = t_k + h_k and charged at the end;
//  - the backward pass keeps the recursion's second derivatives (w.h, v.h and h.h terms) and
//    solves a small box QP per stage for the control bounds (h in [h_min, h_max]); clamped
//    directions get no feedback;
//  - each stage's Q_uu is regularised in proportion to its own diagonal, raised stage by stage
//    until it factorises (the weak v directions of short intervals are not swamped by one global
//    shift), with an adaptive factor from the line search's outcome;
//  - the forward pass rolls out the closed-loop controls u + a k + K (x_hat - x), clamped to the
//    bounds, and accepts by an Armijo test on the expected decrease.
// O(N) per iteration; the cost is the stage expansion (the problem's own Hessian and Jacobian).

#include "common/CancelToken.h"
#include "planning/Lbfgs.h"

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace variplan {

/// The merit's quadratic model at the current controls, stage by stage (x = (q, w), 2 dof;
/// u = (v, h), dof + 1), plus the time state's terminal terms.
struct StageExpansion {
    std::vector<Eigen::VectorXd> x;  ///< states x_0 .. x_N at the current controls
    std::vector<Eigen::VectorXd> g;  ///< stage k < N: gradient over (x_k, u_k)
    std::vector<Eigen::MatrixXd> H;  ///< stage k < N: Hessian over (x_k, u_k), symmetric
    Eigen::VectorXd gN;              ///< terminal: gradient over x_N
    Eigen::MatrixXd HN;              ///< terminal: Hessian over x_N
    double timeGradient = 0.0;       ///< d merit / d T of the rows that sum the h_k
    double timeCurvature = 0.0;      ///< d^2 merit / d T^2 of those rows
};

struct StagewiseModel {
    int intervals = 0;  ///< N
    int dof = 0;        ///< d: x has 2d entries, u has d + 1 per stage
    /// The merit and its gradient with respect to u (dof + 1 per stage, stage-major).
    std::function<double(const Eigen::VectorXd& u, Eigen::VectorXd& gradient)> value;
    /// The merit alone (no gradient), for line-search trials; when empty, value serves them. A trial
    /// accepted is then evaluated again with its gradient (that evaluation the expansion reuses).
    std::function<double(const Eigen::VectorXd& u)> merit;
    /// The quadratic model at u (its states, gradients and Hessians).
    std::function<void(const Eigen::VectorXd& u, StageExpansion& e)> expand;
};

struct StagewiseOptions {
    int maxIterations = 500;
    double gradientTolerance = 1e-6;  ///< stop when the projected gradient's inf-norm <= this
    double armijo = 1e-4;             ///< accepted when the decrease >= armijo x the expected one
    int maxLineSearchSteps = 10;      ///< step halvings before the regularisation rises
    double implausibleDecrease = 1e5;  ///< a full step predicted to gain more than this x |merit|: regularise first
    /// Stop (not converged) when the merit fell by less than stallTolerance * max(1, |f|) over
    /// the last stallWindow iterations (0 = never).
    int stallWindow = 20;
    double stallTolerance = 1e-9;
    Eigen::VectorXd lower, upper;  ///< control bounds (stage-major, as u)
    const CancelToken* cancel = nullptr;
    std::function<void(int iteration, double value, const Eigen::VectorXd& u)> progress;
    int progressInterval = 10;
};

/// Minimises model.value over u within the bounds, in place. The result reuses L-BFGS's record
/// (iterations, merit evaluations, final projected gradient, why it stopped).
LbfgsResult minimizeStagewise(const StagewiseModel& model, Eigen::VectorXd& u, const StagewiseOptions& options);

}  // namespace variplan
