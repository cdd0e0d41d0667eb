#pragma once
// Plans kept in their project (issue 22: a reopened project shows its plans without solving again
// and knows whether they are stale). They live in the document's "results" section:
//   "results": { "plans": [ one group per robot planned:
//                 { "inputs": { the project document they were planned from, without results },
//                   "shown": index, "compared": bool,
//                   "runs": [ { "robot": kind, "solver": "al"|"interior-point"|"ipopt",
//                               "result": { io/PlanResultJson.h } }, ... ] }, ... ], <other keys kept> }
// (a single group object, as the first window that kept plans wrote it, is read too).
// The plans are rebuilt from the inputs they were planned from, not from the project as it is
// now, so a plan saved after an edit reopens as it was on screen: the same numbers, marked stale.

#include "io/PlannerSettings.h"
#include "planning/PlanResult.h"
#include "project/Project.h"

#include <string>
#include <vector>

namespace variplan {

/// What a result depends on: the whole document but its name, description and results, as a
/// SHA-256 (hex). Equal fingerprints: the same inputs.
std::string inputsFingerprint(const Project& project);
/// What a result of `robot` depends on: that robot's sections and the planner settings (not the
/// other robots', not which one is active), as a SHA-256 (hex).
std::string inputsFingerprint(const Project& project, const std::string& robot);

struct SavedPlan {
    std::string robot;  ///< RobotCase::kind() of the robot planned
    PlannerKind solver = PlannerKind::InteriorPoint;
    PlanResult result;
};

/// One robot's plans, planned from the same inputs.
struct SavedPlans {
    Project inputs;  ///< the project they were planned from
    std::vector<SavedPlan> runs;
    int shown = -1;          ///< the run the window showed (-1: the last)
    bool compared = false;   ///< the runs are one Compare of the same inputs
    bool empty() const { return runs.empty(); }
};

/// The plans in `project.results`, a group per robot (none when it has none). Throws ScenarioError
/// naming the field ("results.plans[0].runs[1].result.z[3]: expected a number") for a section that
/// cannot be read.
std::vector<SavedPlans> savedPlans(const Project& project);
/// Writes them into project.results (replacing earlier ones; other results kept; none: removed).
void storePlans(Project& project, const std::vector<SavedPlans>& groups);

}  // namespace variplan
