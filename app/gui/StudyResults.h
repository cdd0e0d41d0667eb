#pragma once
// The studies the window has run or reopened, each with the inputs it was run on: per robot the
// last time-weight sweep (the Pareto front) and the last sensitivity, so a switch of robot shows
// that robot's, an edit marks them stale, and a saved project keeps them (studies/SavedStudies.h).

#include "RunController.h"
#include "studies/SavedStudies.h"

#include <optional>
#include <string>
#include <vector>

namespace variplan::gui {

class StudyResults {
public:
    struct Entry {
        SavedStudy study;
        std::string fingerprint;  ///< studyInputsFingerprint(study.inputs, study.run.robot, its settings)
        bool timeWeight() const { return study.run.settings.parameter == "iota"; }
    };

    /// A study starts on `inputs` (its active robot is the one studied).
    void begin(const Project& inputs, const StudySettings& settings, const std::string& axis);
    /// Finished points of the running study, as RunController delivers them.
    void add(const std::vector<StudySample>& samples);
    /// The running study with the points finished so far, in the order of its values (null: none).
    const Entry* running() const { return running_ ? &*running_ : nullptr; }
    /// The running study ended: kept, replacing the one of its robot and kind, when at least one
    /// point finished (a cancelled one keeps the points it has). Returns it (null: nothing kept).
    const Entry* finish(bool cancelled);
    /// The kept study of `robot` on the Pareto front (timeWeight) or the Sensitivity plot, or null.
    const Entry* find(const std::string& robot, bool timeWeight) const;
    /// The settings last run for `robot`, to offer again (none: the time weight's default sweep).
    StudySettings lastSettings(const std::string& robot) const;
    std::vector<SavedStudy> toSave() const;
    /// How many studies are kept (what toSave() would write).
    std::size_t count() const { return kept_.size(); }
    /// The studies a project keeps (throws ScenarioError for a section that cannot be read).
    void restore(const Project& project);
    void clear();

private:
    std::vector<Entry> kept_;
    std::optional<Entry> running_;
    std::vector<std::optional<StudyPoint>> runningPoints_;  ///< by value index
};

}  // namespace variplan::gui
