#include "planning/ArmPathTiming.h"

#include "planning/PathTimingProblem.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace variplan {

std::string toString(PathObjective o)
{
    return o == PathObjective::TimeOptimal ? "time-optimal" : "time-energy";
}

std::string toString(PathSolver s)
{
    switch (s) {
    case PathSolver::Barrier: return "barrier";
    case PathSolver::Ipopt: return "ipopt";
    case PathSolver::Reachability: return "topp-ra";
    }
    return "barrier";
}

PathObjective pathObjectiveFromString(const std::string& name)
{
    if (name == "time-energy") return PathObjective::TimeEnergy;
    if (name == "time-optimal") return PathObjective::TimeOptimal;
    throw std::invalid_argument("expected time-energy or time-optimal, got '" + name + "'");
}


namespace {
/// A start strictly inside every limit: f b* + (1 - f) eps at the inner knots (b* the time-optimal
/// profile, on the limits; eps a slow constant speed, strictly inside them when the static load
/// is). b* alone is 0 where the path must be stopped on (a corner of a drawn square: the joint path
/// kinks there), which no barrier can start from. The profile f b* when no eps is found.
Eigen::VectorXd strictlyFeasibleStart(const PathTimingGrid& grid, const Eigen::VectorXd& fastest, double f)
{
    const int n = grid.knots();
    Eigen::VectorXd slow = Eigen::VectorXd::Zero(n);
    double eps = std::max(1e-3 * fastest.maxCoeff(), 1e-12);
    for (int halvings = 0; halvings < 60; ++halvings, eps *= 0.5) {
        slow.segment(1, n - 2).setConstant(eps);
        bool inside = true;
        forEachIntervalRow(grid, slow, [&](int, const PathRow& row, double a, double b) {
            const double v = row.aCoefficient * a + row.bCoefficient * b;
            inside &= v > row.lower && v < row.upper;
        });
        if (inside) return f * fastest + (1.0 - f) * slow;
    }
    return f * fastest;
}
}  // namespace

PathTiming timeArmAlongPath(const SerialArm& arm, const Path& path, const PathIkResult& ik, const PathTimingSettings& settings,
                            const CancelToken* cancel)
{
    const auto t0 = std::chrono::steady_clock::now();
    if (!(settings.iota >= 0)) throw std::invalid_argument("iota must be >= 0");
    if (!(settings.startFraction > 0 && settings.startFraction < 1)) throw std::invalid_argument("the start fraction must be in (0, 1)");
    if (settings.U.rows() != arm.dof() || settings.U.cols() != arm.dof() || !(settings.U.minCoeff() >= 0))
        throw std::invalid_argument("u: the torque weight must be a non-negative dof x dof matrix");
    PathTiming timing;
    timing.grid = std::make_shared<PathTimingGrid>(pathTimingGrid(arm, path, ik, settings.limits, settings.smoothing));
    const PathTimingGrid& grid = *timing.grid;
    timing.timeOptimal = timeOptimalByReachability(grid);
    PlanResult& r = timing.result;
    auto seconds = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    auto finish = [&](const Eigen::VectorXd& b) {
        r.z = b;
        timing.samples = pathTimingSamples(grid, b, settings.U);
        timing.travelTime = timing.samples.back().t;
        r.inequalityViolation = pathRowViolation(grid, b);
        r.equalityViolation = 0.0;  // rest at both ends and the path hold by construction
        r.seconds = seconds();
    };
    if (!timing.timeOptimal.feasible) {
        r.status = PlanStatus::Infeasible;
        r.message = timing.timeOptimal.message;
        r.method = "TOPP-RA reachability";
        finish(Eigen::VectorXd::Zero(grid.knots()));
        return timing;
    }
    const bool timeOptimal = settings.objective == PathObjective::TimeOptimal;
    if (settings.solver == PathSolver::Reachability) {
        if (!timeOptimal) throw std::invalid_argument("reachability (TOPP-RA) gives the time-optimal timing only: choose time-optimal or another solver");
        r.status = PlanStatus::Optimal;
        r.method = "TOPP-RA reachability (one backward and one forward pass, no iteration)";
        r.message = "time-optimal profile of the greedy forward pass";
        finish(timing.timeOptimal.b);
        r.objective = timing.travelTime;
        return timing;
    }
    const Eigen::MatrixXd U = timeOptimal ? Eigen::MatrixXd::Zero(arm.dof(), arm.dof()) : settings.U;
    const double iota = timeOptimal ? 1.0 : settings.iota;
    if (!timeOptimal && !(iota > 0) && !(U.maxCoeff() > 0))
        throw std::invalid_argument("iota and u are both 0: the time-energy cost is zero for any timing");
    PathTimingProblem problem(timing.grid, U, iota, strictlyFeasibleStart(grid, timing.timeOptimal.b, settings.startFraction));
    std::string note;
    timing.solver = settings.solver;
    if (settings.solver == PathSolver::Barrier) {
        BarrierOptions o;
        o.cancel = cancel;
        r = solveByBarrier(problem, o);
        r.method = "VariPlan's log-barrier interior point on the convex path-timing problem";
        if (r.status == PlanStatus::Failed && r.iterations == 0) {
            // The start touches a limit (the static load at a torque limit): Ipopt starts from anywhere.
            note = " (Ipopt: the barrier method needs a start strictly inside the limits: " + r.message + ")";
        }
    }
    if (settings.solver == PathSolver::Ipopt || !note.empty()) {
        timing.solver = PathSolver::Ipopt;
        IpoptOptions o = settings.ipopt;
        o.cancel = cancel;
        r = solveWithIpopt(problem, o);
        r.method = "Ipopt (exact Hessian) on the convex path-timing problem" + note;
    }
    finish(problem.profile(r.z));
    r.objective = problem.objective(r.z.segment(1, grid.knots() - 2));
    return timing;
}

}  // namespace variplan
