#pragma once
// What running a robot's case gives: the IK along a path (the serial arm's) and a plan, whatever
// the robot. Their summaries and exports are the robot's (RobotCase) and run/ProjectRuns'.

#include "common/CancelToken.h"
#include "io/PlannerSettings.h"
#include "parallel/ProgressBatch.h"
#include "parallel/PathIkResult.h"
#include "parallel/PathIkSolver.h"
#include "io/ArmScenario.h"
#include "path/Path.h"
#include "planning/ArmPathTiming.h"
#include "planning/PlanProgress.h"
#include "planning/PlanResult.h"
#include "planning/TimeEnergyProblem.h"

#include <memory>
#include <string>
#include <vector>

namespace variplan {

/// The IK of an arm along its path.
struct IkRun {
    Path path;
    PathIkResult result;
    std::string solverName;      ///< "adaptive-gain", "newton"
    PathIkOptions options;   ///< as resolved (warm start per method)
    /// ikInputsFingerprint of the scenario solved: what tells a result of these inputs from one of
    /// others (an undone link length, a method changed) where the points alone cannot (a path out of
    /// reach is missed by every arm). Empty when not known.
    std::string inputs;
};

/// What an IK along a scenario's path depends on: the path, the arm's kinematics (lengths, joint
/// limits, initial configuration), the method and its options; not the names, the masses (the
/// dynamics) or the thread count (every count gives a solution of the same inputs).
std::string ikInputsFingerprint(const ArmScenario& scenario);

struct PlanRun {
    std::string robot;  ///< the kind of robot planned (RobotCase::kind(): "serial-arm", "planar-pkm", ...)
    PlannerKind solver = PlannerKind::AugmentedLagrangian;
    /// The time-energy problem in the robot's planning coordinates; null for the arm timed along its path.
    std::shared_ptr<const TimeEnergyProblem> problem;
    /// The arm timed along its path (serial-arm-planning.timing "path"): the grid, TOPP-RA's profile and
    /// the maximum velocity curve; result.z is then s-dot^2 at every path point. Null otherwise.
    std::shared_ptr<const PathTiming> pathTiming;
    bool alongPath() const { return pathTiming != nullptr; }
    PlanResult result;
    std::vector<PlannedSample> samples;
    std::vector<std::size_t> passagePathIndices;  ///< arm: the path point of each passage configuration
    double travelTime = 0.0;  ///< s
    double cost = 0.0;        ///< weighted time-energy cost (not joules)
    double work = 0.0;        ///< J, actuator work
    double peakForce = 0.0;   ///< N or N m, largest |tau| over the samples
    double pathOffset = 0.0;  ///< arm: largest EE distance from the Cartesian path at a sample, m
    bool warmStarted = false; ///< AL: started from a neighbouring plan's solution (warmStart)
    bool succeeded() const { return result.usable(); }
};

/// The IK of `scenario`'s arm along its path on `solver`'s workers, into `run` (its buffers reused
/// when the path's size and the dof match). Throws ScenarioError (path file) or std::invalid_argument.
void solveIkPath(const ArmScenario& scenario, IkRun& run, PathIkSolver& solver, const ProgressCallback& progress = {},
                 const CancelToken* cancel = nullptr);

/// The solver by what ran: "al", "ipopt"; along the arm's path "barrier", "ipopt" or "topp-ra".
std::string solverLabel(const PlanRun& run);
/// How a person reads it (status lines, plot legends, captions): "AL", "Ipopt", "interior point", "TOPP-RA".
std::string solverDisplayName(const PlanRun& run);

/// What a plan is asked with, besides the robot's own case.
struct PlanContext {
    const PlannerSettings* planner = nullptr;  ///< the project's AL / Ipopt options
    PlannerKind solver = PlannerKind::AugmentedLagrangian;
    /// The robot's solved IK path, for a robot planned along one (RobotCase::ikScenario); null: solved first.
    const IkRun* ik = nullptr;
    PlanProgressCallback progress;
    const CancelToken* cancel = nullptr;
    /// AL only: the solution z of a neighbouring plan with the same N and robot, the start point
    /// instead of the kinematic initial solution (and no continuation); ignored when its size differs.
    const Eigen::VectorXd* warmStart = nullptr;
    /// A plan kept in its project (project/SavedPlans.h): the run is rebuilt from this result
    /// (problem, samples, summary) without solving. The arm timed along its path is solved again
    /// instead: its timing is convex, solved in milliseconds, and gives the same result.
    const PlanResult* saved = nullptr;
};

}  // namespace variplan
