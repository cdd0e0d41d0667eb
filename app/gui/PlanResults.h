#pragma once
// The plans the window holds, apart from how it shows them: the last plan of each solver, the one
// computed last (what the canvas, the player and the exports show), whether they are one Compare,
// and the inputs they were planned from with their fingerprint -- so a plan is stale exactly while
// the project differs from those inputs, and a saved project keeps them (project/SavedPlans.h).

#include "project/SavedPlans.h"
#include "run/ProjectRuns.h"

#include <QStringList>
#include <map>
#include <memory>
#include <string>

namespace variplan::gui {

class PlanResults {
public:
    /// A plan (or a Compare) starts on `inputs`.
    void begin(const Project& inputs) { pending_ = std::make_shared<const Project>(inputs); }
    /// A plan of the run begun last arrived. `ofCompare`: it is part of a Compare; when its last
    /// (Ipopt's) arrives with the AL's and the interior point's of the same robot, the three are
    /// one comparison and the AL's is the one shown.
    void add(std::shared_ptr<const PlanRun> run, bool ofCompare);
    std::shared_ptr<const PlanRun> last(PlannerKind solver) const;
    /// The plan computed last (null: none).
    std::shared_ptr<const PlanRun> latest() const { return latest_; }
    /// The plan to draw for `robot`: the one computed last when it is that robot's, else the last
    /// of another solver of it; never another robot's.
    std::shared_ptr<const PlanRun> shownFor(const std::string& robot) const;
    /// The three plans shown are one Compare of the same inputs.
    bool compared() const;
    bool empty() const { return plans_.empty(); }
    /// inputsFingerprint of the inputs they were planned from ("" without plans).
    const std::string& fingerprint() const { return fingerprint_; }
    /// Stale against the project whose fingerprint is `now`.
    bool staleAgainst(const std::string& now) const { return !plans_.empty() && now != fingerprint_; }
    SavedPlans toSave() const;
    /// The plans a project kept, rebuilt from the inputs they were planned from (without solving;
    /// relative path files found in `folder`). Returns how many were restored; the ones that could
    /// not be are in `failed` ("al plan: why"). None restored: nothing held.
    int restore(const SavedPlans& saved, const std::string& folder, QStringList& failed);
    void clear();

private:
    std::map<PlannerKind, std::shared_ptr<const PlanRun>> plans_;
    std::shared_ptr<const PlanRun> latest_;
    std::shared_ptr<const Project> inputs_, pending_;
    std::string fingerprint_;
    bool compared_ = false;
};

}  // namespace variplan::gui
