#pragma once
// The one orchestration layer: project -> IK path -> planning case -> problem -> solver -> result
// and summary. The CLI and the window both call these; neither assembles solvers by itself.
// Every function blocks its caller; progress callbacks run as the solvers document (IK: worker
// threads, serialised; planning: the calling thread) and a CancelToken stops any of them.

#include "io/Project.h"
#include "common/CancelToken.h"
#include "parallel/ProgressBatch.h"
#include "parallel/TrajectoryResult.h"
#include "parallel/TrajectorySolver.h"
#include "planning/ArmPathTiming.h"
#include "planning/PlanProgress.h"
#include "planning/PlanResult.h"
#include "planning/TimeEnergyProblem.h"

#include <memory>
#include <string>
#include <vector>

namespace variplan {

/// The IK of the project's arm along its path.
struct IkRun {
    Path path;
    TrajectoryResult result;
    std::string solverName;      ///< "seed", "newton"
    TrajectoryOptions options;   ///< as resolved (warm start per method)
};

/// Throws ScenarioError (path file) or std::invalid_argument (settings), naming the field.
IkRun runIk(const Project& project, const ProgressCallback& progress = {}, const CancelToken* cancel = nullptr);
/// The same into `run`, reusing its result buffers when the path's size and the dof match (a
/// window that solves again and again skips the fresh pages of a new 10^5-point result).
void runIkInto(const Project& project, IkRun& run, const ProgressCallback& progress = {}, const CancelToken* cancel = nullptr);
/// The same on `solver`'s workers (a caller that keeps its pool between runs).
void runIkInto(const Project& project, IkRun& run, TrajectorySolver& solver, const ProgressCallback& progress = {},
               const CancelToken* cancel = nullptr);

/// True when `ik` solves the project's arm along the project's path: the same path points, and every
/// solved configuration puts the current arm's end effector where the IK found it (within twice its
/// recorded error): an IK kept from before an undo, a redo or a change of the arm does not. `why`
/// says what differs.
bool ikMatchesProject(const IkRun& ik, const Project& project, std::string* why = nullptr);

struct PlanRun {
    ProjectRobot robot = ProjectRobot::SerialArm;
    PlannerKind solver = PlannerKind::AugmentedLagrangian;
    /// The joint-space (or PKM, hexapod) problem; null for the arm timed along its path.
    std::shared_ptr<const TimeEnergyProblem> problem;
    /// The arm timed along its path (arm_planning.timing "path"): the grid, TOPP-RA's profile and
    /// the maximum velocity curve; result.z is then s-dot^2 at every path point. Null otherwise.
    std::shared_ptr<const PathTiming> pathTiming;
    bool alongPath() const { return pathTiming != nullptr; }
    PlanResult result;
    std::vector<PlannedSample> samples;
    std::vector<std::size_t> passagePathIndices;  ///< arm: the path point of each passage configuration
    double travelTime = 0.0;  ///< s
    double cost = 0.0;        ///< weighted time-energy cost (not joules)
    double work = 0.0;        ///< J, actuator work
    double peakForce = 0.0;   ///< N (PKM) or N m (arm), largest |tau| over the samples
    double pathOffset = 0.0;  ///< arm: largest EE distance from the Cartesian path at a sample, m
    bool warmStarted = false; ///< AL: started from a neighbouring plan's solution (runPlan's warmStart)
    bool succeeded() const { return result.usable(); }
};

/// The planning problem of the project: the PKM's, or the arm's along `ik` (which must be fully
/// solved). Throws std::invalid_argument naming the field.
std::shared_ptr<const TimeEnergyProblem> buildPlanningProblem(const Project& project, const TrajectoryResult* ik,
                                                              std::vector<std::size_t>* passagePathIndices = nullptr);
/// Plans with `solver` (the project's AL / Ipopt options). A given `ik` that does not match the
/// project (ikMatchesProject) is refused (std::invalid_argument). For the arm timed along its path, the
/// AL's place is taken by VariPlan's barrier method on the convex timing problem (the AL plans
/// through passages only) and Ipopt solves the same problem. For the arm, `ik` is the solved path
/// (null: solved here first). Cancelling returns PlanStatus::Cancelled with the last iterate.
/// warmStart (AL only): the solution z of a neighbouring plan with the same N and robot, the start
/// point instead of the kinematic initial solution (and no continuation); ignored when its size differs.
PlanRun runPlan(const Project& project, PlannerKind solver, const IkRun* ik = nullptr,
                const PlanProgressCallback& progress = {}, const CancelToken* cancel = nullptr,
                const Eigen::VectorXd* warmStart = nullptr);

/// The planner's starting point without any optimisation: the kinematic initial solution (the
/// trapezoidal speed profile along start -> passages -> target, seed 001 Fig. 7), as a PlanRun whose
/// samples, forces, work and violations are those of that profile (result.iterations = 0), so it can
/// be exported as a plan CSV and plotted beside the optimum. For the arm, `ik` is the solved path.
PlanRun initialSolutionRun(const Project& project, const IkRun* ik = nullptr);

/// The solver by what ran: "al", "ipopt"; along the arm's path "barrier", "ipopt" or "topp-ra".
std::string solverLabel(const PlanRun& run);
/// The plan CSV of the run (see io/PlanCsv.h for the columns), byte-identical to the CLI's.
std::string planCsvText(const Project& project, const PlanRun& run);
/// Human-readable summary (several lines), as `variplan-cli plan` prints it.
std::string planSummaryText(const Project& project, const PlanRun& run, const IkRun* ik);
/// One line for a status bar (with the solver's message when the plan did not succeed).
std::string planStatusLine(const PlanRun& run);
std::string ikStatusLine(const IkRun& run);

}  // namespace variplan
