#pragma once
// One interface for every single-point IK solver (seed steepest descent, Newton). Solvers are
// immutable and thread-safe; per-call scratch memory lives in an IkWorkspace owned by the caller
// (one per worker thread), so the hot loop allocates nothing.

#include "ik/IkResult.h"
#include "model/Kinematics.h"
#include "common/CancelToken.h"

#include <memory>
#include <string>

namespace variplan {

struct IkWorkspace {
    Jacobian2 jacobian;
    Eigen::VectorXd gradient, step, trial, nullStep;
    /// Checked every kCancelCheckInterval iterations: a point that needs 10^5 of them (a tiny K0)
    /// takes milliseconds, and a cancelled run must not wait for it (null = never).
    const CancelToken* cancel = nullptr;
    static constexpr int kCancelCheckInterval = 256;
    bool cancelled(int iteration) const
    {
        return cancel && iteration % kCancelCheckInterval == 0 && iteration > 0 && cancel->isCancelled();
    }
    void resize(int dof);
};

class IkSolver {
public:
    virtual ~IkSolver() = default;

    /// Solve one point. Unreachable targets are detected geometrically first; the solver then
    /// iterates towards the closest reachable point, at most kUnreachableIterations times, and
    /// reports IkStatus::Unreachable with the error to the target itself.
    /// Throws std::invalid_argument when the start vector does not match the arm.
    IkResult solve(const SerialArm& arm, const Point2& target, const IkWarmStart& start,
                   IkWorkspace& workspace) const;
    /// Same, into `result`, reusing its joint vector: no heap allocation once sizes match (the
    /// trajectory loop's form). `result` must not be the object `start.q` belongs to.
    void solve(const SerialArm& arm, const Point2& target, const IkWarmStart& start,
               IkWorkspace& workspace, IkResult& result) const;

    /// Short identifier used in files and the CLI ("adaptive-gain", "newton").
    virtual std::string name() const = 0;
    /// Positional tolerance (m) the solver iterates to.
    virtual double tolerance() const = 0;

    /// Iterations spent on a point known to be unreachable, only to point the arm at it. The
    /// closest reachable point lies on the workspace boundary, a singular configuration where the
    /// seed's steepest descent crawls: with the per-point cap (200 000) a wholly unreachable
    /// 1000-point path took 16 s to end 0.04 mm nearer the boundary than 2000 iterations get
    /// (3 mm; measured on seed000's arm). The point fails either way; the user waits no longer.
    static constexpr int kUnreachableIterations = 2000;

protected:
    /// Iterate from `start` towards a reachable `target`, at most min(the solver's own cap,
    /// `iterationCap`) times; sets every field of `r`.
    virtual void iterate(const SerialArm& arm, const Point2& target, const IkWarmStart& start,
                         IkWorkspace& workspace, IkResult& r, int iterationCap) const = 0;
};

}  // namespace variplan
