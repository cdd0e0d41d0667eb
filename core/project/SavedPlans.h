#pragma once
// Plans kept in their project (issue 22: a reopened project shows its plans without solving again
// and knows whether they are stale). They live in the document's "results" section:
//   "results": { "plans": { "inputs": { the project document they were planned from, without results },
//                           "shown": index, "compared": bool,
//                           "runs": [ { "robot": kind, "solver": "al"|"interior-point"|"ipopt",
//                                       "result": { io/PlanResultJson.h } }, ... ] }, <other keys kept> }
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

struct SavedPlan {
    std::string robot;  ///< RobotCase::kind() of the robot planned
    PlannerKind solver = PlannerKind::InteriorPoint;
    PlanResult result;
};

struct SavedPlans {
    Project inputs;  ///< the project they were planned from
    std::vector<SavedPlan> runs;
    int shown = -1;          ///< the run the window showed (-1: the last)
    bool compared = false;   ///< the runs are one Compare of the same inputs
    bool empty() const { return runs.empty(); }
};

/// The plans in `project.results` (none when it has none). Throws ScenarioError naming the field
/// ("results.plans.runs[1].result.z[3]: expected a number") for a section that cannot be read.
SavedPlans savedPlans(const Project& project);
/// Writes them into project.results (replacing earlier ones; other results kept; none: removed).
void storePlans(Project& project, const SavedPlans& plans);

}  // namespace variplan
