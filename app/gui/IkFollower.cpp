#include "IkFollower.h"

#include "ProjectDocument.h"
#include "project/Project.h"
#include "robots/RobotRuns.h"
#include "run/ProjectRuns.h"

#include <utility>

namespace variplan::gui {

IkFollower::IkFollower(const ProjectDocument& doc, const RunController& runs, Window window)
    : doc_(doc), runs_(runs), window_(std::move(window))
{
}

bool IkFollower::underway(const Project& project) const
{
    return hasIkPath(project) && runs_.isRunning() && runs_.kind() == RunController::Kind::Ik &&
           runInputs_ == ikInputsFingerprint(*project.active().ikScenario());
}

void IkFollower::keepCurrent(bool evenWithoutIk)
{
    // Not during a drag (the window follows it with its live solve), not before the window is built.
    const Project& p = doc_.project();
    if (!enabled_ || doc_.dragInProgress() || !hasIkPath(p) || window_.ikOnScreen()) return;
    if (!window_.anyIk() && !evenWithoutIk && !owed_) return;  // none solved yet: the start-up or F5 solves it
    if (!validateIkInputs(p).ok()) return;                      // solved once its inputs are valid again
    if (runs_.isRunning() && runs_.kind() != RunController::Kind::Ik) {
        owed_ = true;
        return;
    }
    if (underway(p)) return;
    window_.solve();
}

bool IkFollower::deferUntilSolved(std::function<void()> run)
{
    if (!underway(doc_.project())) return false;
    queued_ = std::move(run);
    return true;
}

void IkFollower::forget(bool alsoTheOwedIk)
{
    queued_ = nullptr;
    if (alsoTheOwedIk) owed_ = false;
}

void IkFollower::started(const Project& project)
{
    runInputs_ = ikInputsFingerprint(*project.active().ikScenario());
    owed_ = false;
    inFlight_ = true;
}

void IkFollower::runStarted(RunController::Kind kind)
{
    if (kind == RunController::Kind::Ik) return;
    queued_ = nullptr;  // another run asked for since: the plan waits no more
    // A study or a speed-up started while an IK was solving superseded it (its points and plots
    // were reset): it is solved again after that run.
    if (inFlight_) owed_ = true;
    inFlight_ = false;
}

void IkFollower::runFinished(RunController::Kind kind, bool cancelled, const QString& error)
{
    const bool ended = !cancelled && error.isEmpty();
    if (kind == RunController::Kind::Ik && queued_) {
        // The plan asked for while this IK was solving: not after a cancelled or failed IK.
        const std::function<void()> run = std::move(queued_);
        queued_ = nullptr;
        if (ended) run();
        return;
    }
    // Not after Esc or a failure: the next edit or F5 solves it, and the run's line stays.
    if (owed_ && ended) keepCurrent(false);
}

}  // namespace variplan::gui
