#pragma once
// Limited-memory BFGS for the augmented Lagrangian's inner loop (Khoukhi et al. 2005, block 3, eq. 102-103):
// two-loop recursion, initial inverse Hessian scaled by s^T y / y^T y, and a line search that
// satisfies the strong Wolfe conditions (Nocedal & Wright, Algorithms 3.5-3.6).

#include "common/CancelToken.h"

#include <Eigen/Core>
#include <deque>
#include <functional>
#include <vector>

namespace variplan {

struct LbfgsOptions {
    int memory = 10;              ///< stored (s, y) pairs
    int maxIterations = 2000;
    double gradientTolerance = 1e-6;  ///< stop when |grad|_inf <= this
    double c1 = 1e-4;             ///< sufficient decrease (Armijo)
    double c2 = 0.9;              ///< curvature (strong Wolfe)
    int maxLineSearchSteps = 40;
    /// Stop (not converged) when the value fell by less than stallTolerance * max(1, |f|) over
    /// the last stallWindow iterations (0 = never): past that point the iterations only burn time.
    int stallWindow = 0;
    double stallTolerance = 1e-10;
    /// Optional simple bounds, kept by projection (empty = unconstrained). Steps that stay inside
    /// use the strong Wolfe search; a step that meets a bound is backtracked along the projected
    /// path (Armijo), and variables held at a bound are frozen out of the direction.
    Eigen::VectorXd lower, upper;
    /// A variable closer to a bound than this fraction of its range, pushed towards it by the
    /// gradient, is stepped onto the bound and left out of the quasi-Newton step (0 = only
    /// variables exactly at a bound).
    double nearBoundFraction = 1e-3;
    /// Optional typical magnitude of each variable: the initial inverse Hessian becomes
    /// gamma diag(scale^2) instead of gamma I (a diagonal preconditioner; empty = none).
    Eigen::VectorXd scale;
    /// Optional initial inverse Hessian as an operator on the free variables (those not held at a
    /// bound), r = H0_FF q_F, 0 elsewhere (e.g. a factorised Newton matrix of the merit function);
    /// replaces gamma diag(scale^2) when set. Returning false, or a direction that fails to
    /// descend, falls back to the diagonal one.
    std::function<bool(const Eigen::VectorXd& q, const std::vector<bool>& free, Eigen::VectorXd& r)> initialInverseHessian;
    /// Called with the current iterate every `refreshInterval` iterations (0 = never) so that the
    /// owner of initialInverseHessian can rebuild it there (the merit is not quadratic).
    std::function<void(const Eigen::VectorXd& x)> refreshInitialInverseHessian;
    int refreshInterval = 0;
    /// Checked before every iteration: once set, the loop stops with x at its last accepted
    /// iterate and LbfgsResult::cancelled (null = never cancelled).
    const CancelToken* cancel = nullptr;
    /// Called in the caller's thread after every `progressInterval`-th accepted iteration with the
    /// iteration count, the value and the iterate (empty = none).
    std::function<void(int iteration, double value, const Eigen::VectorXd& x)> progress;
    int progressInterval = 10;
};

struct LbfgsResult {
    int iterations = 0;
    int evaluations = 0;
    double value = 0.0;
    double gradientNorm = 0.0;  ///< inf-norm of the (projected) gradient at the end
    bool converged = false;     ///< gradient tolerance met
    bool lineSearchFailed = false;
    bool stalled = false;       ///< stopped by the stall test
    bool cancelled = false;     ///< stopped by LbfgsOptions::cancel
};

/// The stop tests both inner loops (L-BFGS, StagewiseNewton) run before every iteration, in this
/// order: a non-finite value or gradient (recorded as lineSearchFailed), the gradient tolerance
/// (converged), the iteration cap, the cancel token (cancelled), and the stall window (stalled:
/// the value fell by less than stallTolerance * max(1, |f|) over the last stallWindow iterations;
/// 0 = never). The caller sets r.gradientNorm first.
class InnerStopTest {
public:
    InnerStopTest(double gradientTolerance, int maxIterations, const CancelToken* cancel, int stallWindow,
                  double stallTolerance);
    /// True when the loop must stop; the reason is set in r.
    bool stop(double value, LbfgsResult& r);

private:
    double gradientTolerance_;
    int maxIterations_;
    const CancelToken* cancel_;
    int stallWindow_;
    double stallTolerance_;
    std::deque<double> history_;  ///< values of the last stallWindow iterations
};

/// The stored curvature pairs; passing the same object to consecutive calls carries them over (the
/// augmented Lagrangian's merit changes little from one outer iteration to the next).
struct LbfgsMemory {
    std::deque<Eigen::VectorXd> s, y;
    std::deque<double> rho;
    void clear() { s.clear(); y.clear(); rho.clear(); }
};

/// f(x, grad) returns the value and writes the gradient. x is updated in place.
using ObjectiveWithGradient = std::function<double(const Eigen::VectorXd&, Eigen::VectorXd&)>;
LbfgsResult minimizeLbfgs(const ObjectiveWithGradient& f, Eigen::VectorXd& x, const LbfgsOptions& options,
                          LbfgsMemory* memory = nullptr);

}  // namespace variplan
