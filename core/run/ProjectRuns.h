#pragma once
// The one orchestration layer: project -> IK path -> the active robot's problem -> solver ->
// result and summary. The CLI and the window both call these; neither assembles solvers by itself,
// and the robot's own part is its RobotCase's. Every function blocks its caller; progress callbacks
// run as the solvers document (IK: worker threads, serialised; planning: the calling thread) and a
// CancelToken stops any of them.

#include "common/CancelToken.h"
#include "project/Project.h"
#include "robots/RobotRuns.h"

#include <memory>
#include <string>
#include <vector>

namespace variplan {

/// True when the active robot is planned along an IK path it solves first (the serial arm).
bool hasIkPath(const Project& project);
/// The problems that stop the active robot's IK (RobotCase::validateIk): those of its planning and
/// of the planner's options do not.
ValidationReport validateIkInputs(const Project& project);

/// The IK of the active robot along its path. Throws std::invalid_argument when it has none,
/// ScenarioError (path file) or std::invalid_argument (settings), naming the field.
IkRun runIk(const Project& project, const ProgressCallback& progress = {}, const CancelToken* cancel = nullptr);
/// The same into `run`, reusing its result buffers when the path's size and the dof match (a
/// window that solves again and again skips the fresh pages of a new 10^5-point result).
void runIkInto(const Project& project, IkRun& run, const ProgressCallback& progress = {}, const CancelToken* cancel = nullptr);
/// The same on `solver`'s workers (a caller that keeps its pool between runs).
void runIkInto(const Project& project, IkRun& run, PathIkSolver& solver, const ProgressCallback& progress = {},
               const CancelToken* cancel = nullptr);

/// True when `ik` solves the active robot along the project's path: the same path points, and every
/// solved configuration puts the current arm's end effector where the IK found it (within twice its
/// recorded error): an IK kept from before an undo, a redo or a change of the arm does not. `why`
/// says what differs.
bool ikMatchesProject(const IkRun& ik, const Project& project, std::string* why = nullptr);

/// The planning problem of the active robot (along `ik`, which must be fully solved, for a robot
/// planned along its IK path). Throws std::invalid_argument naming the field.
std::shared_ptr<const TimeEnergyProblem> buildPlanningProblem(const Project& project, const PathIkResult* ik,
                                                              std::vector<std::size_t>* passagePathIndices = nullptr);
/// Plans the active robot with `solver` (the project's AL / Ipopt options). A given `ik` that does
/// not match the project (ikMatchesProject) is refused (std::invalid_argument); null: solved here
/// first where the robot has an IK path. For the arm timed along its path, the AL's place is taken
/// by VariPlan's barrier method on the convex timing problem and Ipopt solves the same problem.
/// Cancelling returns PlanStatus::Cancelled with the last iterate. warmStart (AL only): the
/// solution z of a neighbouring plan with the same N and robot, the start point instead of the
/// kinematic initial solution (and no continuation); ignored when its size differs.
PlanRun runPlan(const Project& project, PlannerKind solver, const IkRun* ik = nullptr,
                const PlanProgressCallback& progress = {}, const CancelToken* cancel = nullptr,
                const Eigen::VectorXd* warmStart = nullptr);

/// A plan kept in the project made a run again without solving (PlanContext::saved): the problem
/// from the project as it is now (along `ik` for the arm: null, solved here), its samples and summary
/// from the saved result. Throws std::invalid_argument when the result does not fit the problem.
PlanRun restorePlan(const Project& project, PlannerKind solver, const PlanResult& saved, const IkRun* ik = nullptr);

/// The planner's starting point without any optimisation: the kinematic initial solution (the
/// trapezoidal speed profile along start -> passages -> target, Khoukhi et al. 2005, Fig. 7), as a PlanRun whose
/// samples, forces, work and violations are those of that profile (result.iterations = 0), so it can
/// be exported as a plan CSV and plotted beside the optimum. `ik`: the solved path, where there is one.
PlanRun initialSolutionRun(const Project& project, const IkRun* ik = nullptr);

/// The plan CSV of the run (see io/PlanCsv.h for the columns), byte-identical to the CLI's.
/// Throws std::invalid_argument when the run is of another robot than the project's active one.
std::string planCsvText(const Project& project, const PlanRun& run);
/// Human-readable summary (several lines), as `variplan-cli plan` prints it.
std::string planSummaryText(const Project& project, const PlanRun& run, const IkRun* ik);
/// One line for a status bar (with the solver's message when the plan did not succeed).
std::string planStatusLine(const PlanRun& run);
std::string ikStatusLine(const IkRun& run);

}  // namespace variplan
