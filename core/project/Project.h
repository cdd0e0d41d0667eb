#pragma once
// One project document: everything a design session edits, as versioned JSON (SI units) that the
// window saves and opens and `variplan-cli solve|plan|study` read.
// {
//   "format": "variplan-project", "version": 2, "name": "...", "description": "...",
//   "robot_kind": the active robot's kind (RobotCase::kind(), one of robots/RobotRegistry.h's),
//   <each registered robot's sections, named for its kind> (RobotCase::sections(): the kind, and
//        for the serial arm the kind + "-planning" too; version 1 files, read too, had shorter
//        names: RobotCase::formerSections()),
//   "planner": { the solver and its options: io/PlannerSettings.h },
//   "results": { optional: the window's saved plans (project/SavedPlans.h); other keys kept as written }
// }
// Every robot's case is kept whichever robot is active, so switching robots loses nothing (and is
// one edit). The single-robot formats ("variplan-" + the kind; also under their former names,
// RegisteredRobot::formerFileFormat) load into a project too.

#include "io/PlannerSettings.h"
#include "io/ArmScenario.h"
#include "robots/RobotCase.h"

#include <QJsonObject>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace variplan {

class Project {
public:
    /// 2: each robot's sections named for its kind (version 1's shorter names are still read).
    static constexpr int kVersion = 2;
    std::string name = "untitled";
    std::string description;
    PlannerSettings planner;
    QJsonObject results;  ///< optional, written by the window after a run

    /// Every registered robot with its default case; the first one active.
    Project();
    Project(const Project& other);
    Project& operator=(const Project& other);
    Project(Project&&) noexcept = default;
    Project& operator=(Project&&) noexcept = default;
    ~Project();

    /// The default project: the parallel variational-IK paper's arm on the circle active, every other robot's built-in beside it.
    static Project defaults();
    /// A project whose active robot is `c` (the others at their defaults), named after its case.
    static Project of(std::unique_ptr<RobotCase> c);
    template <class Case>
    static Project of(Case c)
    {
        return of(std::unique_ptr<RobotCase>(std::make_unique<Case>(std::move(c))));
    }

    /// The active robot's case.
    RobotCase& active() { return *cases_[active_]; }
    const RobotCase& active() const { return *cases_[active_]; }
    std::string activeKind() const { return active().kind(); }
    /// Makes the robot of that kind active, its case as it was. Throws std::invalid_argument for a
    /// kind not registered.
    void activate(const std::string& kind);
    template <class Case>
    bool isActive() const
    {
        return activeKind() == Case::kKind;
    }

    /// The case of the robot of that kind, active or not; throws std::invalid_argument when none.
    RobotCase& robotCase(const std::string& kind);
    const RobotCase& robotCase(const std::string& kind) const;
    template <class Case>
    Case& robotCase()
    {
        return static_cast<Case&>(robotCase(Case::kKind));
    }
    template <class Case>
    const Case& robotCase() const
    {
        return static_cast<const Case&>(robotCase(Case::kKind));
    }
    /// Every robot's case, in the registry's order (to edit in place: never reorder or replace them).
    const std::vector<std::unique_ptr<RobotCase>>& cases() const { return cases_; }
    std::vector<std::unique_ptr<RobotCase>>& cases() { return cases_; }
    /// Replaces the case of its robot (kept active if it was).
    void setCase(std::unique_ptr<RobotCase> c);

private:
    std::vector<std::unique_ptr<RobotCase>> cases_;
    std::size_t active_ = 0;
};

/// The name of the active robot's case (the arm's scenario, the PKM's or the hexapod's case).
inline std::string activeCaseName(const Project& project) { return project.active().caseName(); }
/// True when the project has a name of its own: not "untitled", not its active case's (a built-in it
/// was opened from); the CLI's summaries and default file names use it then.
inline bool namesItself(const Project& project)
{
    return !project.name.empty() && project.name != "untitled" && project.name != activeCaseName(project);
}

/// Every problem of the project at once, keyed by JSON path ("<kind>.robot.links[1].length",
/// "planner.al.initial_penalty"); only the active robot's sections are checked.
ValidationReport validateProject(const Project& project);
/// The problems of the other robots' sections: not checked to run the active robot (a broken arm
/// does not stop a plan of the hexapod), but reported on load (the CLI's warnings, the window's
/// status line) where they went unsaid until the robot was chosen.
/// run: the robot a command runs (empty: the active one; `solve` runs the arm beside another).
ValidationReport validateOtherRobots(const Project& project, const std::string& run = {});
/// "the serial arm: serial-arm.robot.links[1].length must be > 0 m (and 2 more in the robots not run)":
/// the first problem of validateOtherRobots, or empty.
std::string otherRobotsProblems(const Project& project, const std::string& run = {});

/// (former, current) name of every robot section renamed by version 2 (RobotCase::formerSections
/// against sections()), the longest current name first; computed once.
const std::vector<std::pair<std::string, std::string>>& formerSectionNames();
Project projectFromJson(const QJsonObject& json);  ///< throws ScenarioError naming the field
QJsonObject projectToJson(const Project& project);
/// A variplan-project file, a single-robot file or a built-in name (robots/RobotRegistry.h).
/// Throws ScenarioError listing every problem, one per line: type errors and unknown fields
/// together (JsonIssueCollector), or, when there are none, every value error.
Project loadProject(const std::string& nameOrFile);
/// loadProject without its value checks on a project file (type errors and unknown fields still throw;
/// a scenario file or a built-in is read by its robot's loader, which checks its values): what the window
/// opens. A project saved with a value out of range (the window keeps an edit it marks red) opens with
/// that field marked, where loadProject, the CLI's, refuses it; validateProject lists the values.
Project readProject(const std::string& nameOrFile);
/// True when the file is a variplan-project document.
bool isProjectFile(const std::string& fileName);
/// Atomic save (QSaveFile): a failed save leaves the previous file as it was. Throws ScenarioError.
void saveProjectFile(const Project& project, const std::string& fileName);
std::string projectJsonText(const Project& project);

}  // namespace variplan
