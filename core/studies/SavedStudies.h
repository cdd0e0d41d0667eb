#pragma once
// Studies kept in their project (issue 22: a reopened project shows its Pareto front and
// sensitivity without solving again, and knows whether they are stale). In the document's "results":
//   "results": { "studies": [ { "inputs": { the project document it was run on, without results },
//                               "robot": kind, "parameter": "iota", "axis": "time weight ι [1/s]",
//                               "values": [...], "solver": "ipopt", "warm_start": bool, "cancelled": bool,
//                               "points": [ { "value", "status", "travel_time", "cost", "work",
//                                             "objective", "max_violation", "max_force", "iterations",
//                                             "inner_iterations", "warm_started", "along_path" }, ... ] }, ... ],
//                <other keys kept> }
// The points follow the values (a cancelled study lacks some). Each study keeps its own inputs (a Pareto front and a sensitivity may be of different set-ups);
// stale is inputsFingerprint(inputs) != inputsFingerprint(the project now). Doubles round-trip exactly.

#include "project/Project.h"
#include "studies/PlanningStudies.h"

#include <vector>

namespace variplan {

struct SavedStudy {
    Project inputs;  ///< the project the study was run on (its base: the parameter unswept)
    StudyRun run;
};

/// The studies in `project.results` (none when it has none). Throws ScenarioError naming the field
/// ("results.studies[0].points[3].work: expected a number") for a section that cannot be read.
std::vector<SavedStudy> savedStudies(const Project& project);
/// What a study of `robot` sweeping settings.parameter depends on: inputsFingerprint(project, robot)
/// with the swept parameter at the study's first value, since every point sets it anyway (an edit of
/// the payload does not make a payload sweep stale; an edit of anything else does).
std::string studyInputsFingerprint(const Project& project, const std::string& robot, const StudySettings& settings);
/// Writes them into project.results (replacing earlier ones; other results kept; none: removed).
void storeStudies(Project& project, const std::vector<SavedStudy>& studies);

}  // namespace variplan
