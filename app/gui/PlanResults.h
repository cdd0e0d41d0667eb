#pragma once
// The plans the window holds, apart from how it shows them, per robot: the last plan of each
// solver, the one computed last (what the canvas, the player and the exports show), whether they
// are one Compare, and the inputs they were planned from with their fingerprint (the robot's own
// sections and the planner: inputsFingerprint(project, robot)) -- so a robot's plan is stale
// exactly while its inputs differ, a switch to another robot and back changes nothing, an undo back
// over a re-plan brings the earlier plans back, and a saved project keeps every robot's plans
// (project/SavedPlans.h).

#include "project/SavedPlans.h"
#include "run/ProjectRuns.h"

#include <QStringList>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace variplan::gui {

class PlanResults {
public:
    /// A plan (or a Compare) starts on `inputs`, of its active robot.
    void begin(const Project& inputs) { pending_ = std::make_shared<const Project>(inputs); }
    /// What became of a plan that arrived.
    enum class Arrival {
        Held,          ///< kept, and the robot's plan shown from now on
        FinishedKept,  ///< a cancelled run that would have replaced a finished plan: dropped, the finished one stays
        Refused,       ///< the run began before clear() (of a project replaced since): nothing kept
    };
    /// A plan of the run begun last arrived. `ofCompare`: it is part of a Compare; when its last
    /// (Ipopt's) arrives with the AL's and the interior point's of the same robot, the three are
    /// one comparison and the AL's is the one shown. A cancelled run never replaces a finished plan
    /// (as the CLI's never replaces --out): not the same solver's of the same inputs, nor any of
    /// other inputs (their plans would all go); with nothing finished to lose, its last iterate is held.
    Arrival add(std::shared_ptr<const PlanRun> run, bool ofCompare);
    /// `robot`'s last plan by `solver` (null: none).
    std::shared_ptr<const PlanRun> last(const std::string& robot, PlannerKind solver) const;
    /// The plan to draw for `robot`: the one computed last for it (null: it has none). Never
    /// another robot's.
    std::shared_ptr<const PlanRun> shownFor(const std::string& robot) const;
    /// `robot`'s three plans shown are one Compare of the same inputs.
    bool compared(const std::string& robot) const;
    bool has(const std::string& robot) const { return robots_.count(robot) > 0; }
    /// How many plans (one per solver) `robot` holds.
    int planCount(const std::string& robot) const;
    /// `robot`'s plans are of inputs other than those whose fingerprint is `now`
    /// (inputsFingerprint(project, robot)); false when it has none.
    bool staleAgainst(const std::string& robot, const std::string& now) const;
    /// Makes `robot`'s plans of the inputs whose fingerprint is `now` the ones held again, where they
    /// were replaced by plans of other inputs (an undo back over a re-plan: the earlier plans, a
    /// Compare's table too, come back current, as the stale mark promises). True when it changed them.
    bool recall(const std::string& robot, const std::string& now);
    std::vector<SavedPlans> toSave() const;
    /// The plans a project kept, rebuilt from the inputs they were planned from (without solving;
    /// relative path files found in `folder`). Returns how many were restored; the ones that could
    /// not be are in `failed` ("al plan: why").
    int restore(const std::vector<SavedPlans>& saved, const std::string& folder, QStringList& failed);
    void clear();

private:
    struct OfRobot {
        std::map<PlannerKind, std::shared_ptr<const PlanRun>> plans;
        std::shared_ptr<const PlanRun> latest;
        std::shared_ptr<const Project> inputs;
        std::string fingerprint;
        bool compared = false;
    };
    const OfRobot* of(const std::string& robot) const;
    /// Keeps `set` among `robot`'s earlier ones (one per fingerprint, the last kEarlierSets).
    void keepEarlier(const std::string& robot, OfRobot set);
    /// The earlier set of `fingerprint` held again, the one held kept among the earlier (false: none).
    bool bringBack(const std::string& robot, const std::string& fingerprint);
    static constexpr std::size_t kEarlierSets = 8;
    std::map<std::string, OfRobot> robots_;
    std::map<std::string, std::vector<OfRobot>> earlier_;  ///< per robot, replaced sets, oldest first
    std::shared_ptr<const Project> pending_;
};

}  // namespace variplan::gui
