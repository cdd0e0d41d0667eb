#pragma once
// Timing the arm's drawn path itself: the IK solution along the path is the joint path, and
// only its timing is optimised (PathTimingGrid.h), so the end effector stays on the path to the
// IK's accuracy. Two objectives:
//   time-optimal:  min T under the limits (U = 0, iota = 1);
//   time-energy:   min sum dt (iota + tau^T U tau);
// both convex (PathTimingProblem.h), solved by VariPlan's log-barrier method (BarrierSolver.h) or
// by Ipopt, from a fraction of the profile of reachability analysis (Reachability.h, TOPP-RA).
// That profile is computed first either way: it proves feasibility (or names the path point where
// the limits cannot be met), gives the start and the maximum velocity curve, and is itself the
// fast mode (PathSolver::Reachability): time-optimal to within its greedy forward pass, which is
// exact wherever the next knot's reachable speed grows with this knot's (not quite at zero-inertia
// points: docs/design.md, "Timing along the path").

#include "model/SerialArm.h"
#include "common/CancelToken.h"
#include "parallel/PathIkResult.h"
#include "path/Path.h"
#include "planning/BarrierSolver.h"
#include "planning/IpoptSolver.h"
#include "planning/PathTimingGrid.h"
#include "planning/PlanResult.h"
#include "planning/Reachability.h"
#include "planning/TimeEnergyProblem.h"

#include <memory>
#include <vector>

namespace variplan {

enum class PathObjective { TimeEnergy, TimeOptimal };
std::string toString(PathObjective o);                       ///< "time-energy", "time-optimal"
PathObjective pathObjectiveFromString(const std::string& name);  ///< throws std::invalid_argument naming the choices

enum class PathSolver {
    Barrier,       ///< VariPlan's log-barrier interior point on the convex problem
    Ipopt,         ///< Ipopt on the same problem (the reference)
    Reachability,  ///< TOPP-RA's profile alone (time-optimal only): no iteration
};

std::string toString(PathSolver s);  ///< "barrier", "ipopt", "topp-ra"

struct PathTimingSettings {
    PathObjective objective = PathObjective::TimeEnergy;
    PathLimits limits;
    Eigen::MatrixXd U;   ///< dof x dof, on the joint torques
    double iota = 1.0;   ///< time weight
    PathSolver solver = PathSolver::Barrier;
    /// The Whittaker weight the IK's joints are smoothed with before timing (0: as solved; PathTimingGrid.h).
    double smoothing = kJointPathSmoothing;
    IpoptOptions ipopt;
    /// The convex solve starts from f b* + (1 - f) eps (0 < f < 1): b* the time-optimal profile, eps
    /// a slow constant speed strictly inside the limits (ArmPathTiming.cpp, strictlyFeasibleStart).
    double startFraction = 0.5;
};

struct PathTiming {
    std::shared_ptr<const PathTimingGrid> grid;
    ReachabilityResult timeOptimal;  ///< always computed (also when the time-energy optimum is asked)
    PlanResult result;               ///< z = b at every knot, (m/s)^2
    PathSolver solver = PathSolver::Reachability;  ///< what gave the result (Ipopt when the barrier could not start)
    std::vector<PlannedSample> samples;
    double travelTime = 0.0;
};

/// Throws std::invalid_argument for a path that cannot be timed (unsolved points, a change of
/// branch, coinciding points) and for bad settings, naming them; limits that cannot be met give
/// result.status Infeasible with the path point in the message.
PathTiming timeArmAlongPath(const SerialArm& arm, const Path& path, const PathIkResult& ik, const PathTimingSettings& settings,
                            const CancelToken* cancel = nullptr);

}  // namespace variplan
