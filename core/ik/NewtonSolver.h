#pragma once
// Second-order solver on the seed's error functional E(q) = |x_ref - x(q)|^2: damped Gauss-Newton
// (Levenberg-Marquardt) steps dq = J^T (J J^T + mu I)^-1 e with mu = |e|^2 + bias (Sugihara's
// choice: quadratic convergence away from singularities, bounded steps at them), plus an optional
// secondary criterion g descended in the null space of J with weight lambda.

#include "ik/IkSolver.h"
#include "ik/SecondaryCriterion.h"

namespace variplan {

struct NewtonSolverOptions {
    double tolerance = 1e-9;        ///< m, positional error to reach
    int maxIterations = 100;        ///< per point
    double dampingBias = 1e-12;     ///< m^2, added to mu = |e|^2 so the 2x2 system never is singular
    SecondaryCriterion criterion = SecondaryCriterion::None;
    double criterionWeight = 0.1;   ///< lambda: null-space step is -lambda (I - J^+ J) dg/dq
    double criterionTolerance = 1e-9;  ///< rad: null-space step size below which g counts as optimal

    void validate() const;
};

class NewtonSolver final : public IkSolver {
public:
    explicit NewtonSolver(NewtonSolverOptions options = {});
    std::string name() const override { return "newton"; }
    double tolerance() const override { return options_.tolerance; }
    const NewtonSolverOptions& options() const { return options_; }

protected:
    void iterate(const SerialArm& arm, const Point2& target, const IkWarmStart& start,
                 IkWorkspace& workspace, IkResult& r, int iterationCap) const override;

private:
    NewtonSolverOptions options_;
};

}  // namespace variplan
