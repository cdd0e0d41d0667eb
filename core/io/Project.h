#pragma once
// One project document: everything a design session edits, for either robot, as versioned JSON
// (SI units) that the window saves and opens and `variplan-cli solve|plan` read.
// {
//   "format": "variplan-project", "version": 1, "name": "...", "description": "...",
//   "robot_kind": "serial-arm" | "planar-pkm" | "gough-stewart",
//   "arm": { a variplan-scenario object: robot, path, IK solver and trajectory settings },
//   "arm_planning": { "intervals", "passages", "passage_indices": [path index, ...], "passage_tolerance": rad,
//                     "torque_limit": N m, "u", "q", "iota", "h_min": s, "h_max": s, "max_time": s (0: no bound),
//                     "initial_speed": rad/s, "initial_acceleration": rad/s^2,
//                     "max_joint_speed": rad/s, "max_joint_acceleration": rad/s^2 (0: no bound),
//                     "timing": "passages" (joint space through passage configurations) | "path" (the IK
//                     path itself timed: the end effector stays on it),
//                     "path_objective": "time-energy" | "time-optimal" (timing "path"),
//                     "reachability_only": time-optimal by TOPP-RA's two passes alone (the fast mode) },
//   "pkm": { a variplan-planning object: PKM, planning settings and weights },
//   "hexapod": { a variplan-hexapod object: Gough-Stewart platform, planning settings and weights },
//   "planner": { "solver": "al" | "ipopt",
//                "al": { "initial_penalty", "penalty_increase", "max_penalty", "feasibility_tolerance",
//                        "optimality_tolerance", "max_outer_iterations",
//                        "inner": "ddp" (stagewise Newton, default) | "lbfgs" (the paper's),
//                        "max_stagewise_iterations", "max_total_inner_iterations" (0 = 20 x the inner cap), "max_inner_iterations" (L-BFGS),
//                        "continuation_intervals" (coarsest N of the continuation, default 10, 0 = off),
//                        "lbfgs_memory", "preconditioner": "newton" | "diagonal" | "none" },
//                "ipopt": { "tolerance", "constraint_tolerance", "max_iterations", "limited_memory_hessian" } },
//   "results": { optional summaries of the last runs, kept as written }
// }
// Every robot's section is kept whichever robot is active, so switching robots loses nothing. The
// single-robot formats (variplan-scenario, variplan-planning, variplan-hexapod) load into a project too.

#include "io/Scenario.h"
#include "planning/ArmPlanningCase.h"
#include "planning/AugmentedLagrangian.h"
#include "planning/HexapodPlanningCase.h"
#include "planning/IpoptSolver.h"
#include "planning/Seed001Scenarios.h"
#include "common/ValidationReport.h"

#include <QJsonObject>
#include <string>

namespace variplan {

enum class ProjectRobot { SerialArm, Pkm, Hexapod };
enum class PlannerKind { AugmentedLagrangian, Ipopt };
std::string toString(ProjectRobot r);   ///< "serial-arm", "planar-pkm", "gough-stewart"
std::string toString(PlannerKind k);    ///< "al", "ipopt"
PlannerKind plannerKindFromString(const std::string& name);  ///< throws std::invalid_argument
std::string toString(AugmentedLagrangianOptions::Preconditioner p);
AugmentedLagrangianOptions::Preconditioner preconditionerFromString(const std::string& name);  ///< throws

struct PlannerSettings {
    PlannerKind solver = PlannerKind::AugmentedLagrangian;
    AugmentedLagrangianOptions al;
    IpoptOptions ipopt;
};

struct Project {
    static constexpr int kVersion = 1;
    std::string name = "untitled";
    std::string description;
    ProjectRobot robot = ProjectRobot::SerialArm;
    Scenario arm;                    ///< serial arm, its path, IK and trajectory settings
    ArmPlanningOptions armPlanning;  ///< the arm's planning settings and weights (passages by path index too)
    PlanningCase pkm = seed001Case("seed001-line");
    HexapodPlanningCase hexapod = hexapodCase("seed001-hexapod");  ///< the 6-DOF Gough-Stewart platform
    PlannerSettings planner;
    QJsonObject results;             ///< optional, written by the window after a run

    /// The default project: seed 000's arm on the circle, seed 001's line case for the PKM.
    static Project defaults();
    static Project fromScenario(const Scenario& s);
    static Project fromPlanningCase(const PlanningCase& c);
    static Project fromHexapodCase(const HexapodPlanningCase& c);
};

/// The name of the active robot's case (the arm's scenario, the PKM's or the hexapod's case).
std::string activeCaseName(const Project& project);
/// The active robot's number of planning intervals N (the arm's joint-space plan; along its path
/// the path points are the grid).
int& activeIntervals(Project& project);
int activeIntervals(const Project& project);

/// Every problem of the project at once, keyed by JSON path ("arm.robot.links[1].length",
/// "pkm.robot.L", "planner.al.initial_penalty"); only the active robot's sections are checked.
ValidationReport validateProject(const Project& project);

Project projectFromJson(const QJsonObject& json);  ///< throws ScenarioError naming the field
QJsonObject projectToJson(const Project& project);
/// A variplan-project file, or a variplan-scenario / variplan-planning file, or a built-in name
/// (seed000-*, seed001-*). Throws ScenarioError listing every problem, one per line: type errors
/// and unknown fields together (JsonIssueCollector), or, when there are none, every value error.
Project loadProject(const std::string& nameOrFile);
/// True when the file is a variplan-project document.
bool isProjectFile(const std::string& fileName);
/// Atomic save (QSaveFile): a failed save leaves the previous file as it was. Throws ScenarioError.
void saveProjectFile(const Project& project, const std::string& fileName);
std::string projectJsonText(const Project& project);

}  // namespace variplan
