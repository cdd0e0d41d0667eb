#pragma once
// The arm's IK kept of its inputs, as the window shows it: an edit of anything the IK depends on (a
// form, a choice such as its method, an undo or redo) solves it again, as an edit of a link or of the
// path always did (the method changed left the last method's IK on screen, unmarked), and a switch to
// the arm with no IK of its own (after an Open while another robot was on screen) solves it. A run of
// another kind going on is never cancelled for it: the IK follows that run's end. A plan asked for
// while the IK of its path solves waits for it and starts when it is in.
//
// The window keeps the IK itself (MainWindow::solveIk and its ik_); this class holds only the rules
// and what waits: whether an IK is owed after a run, the plan queued behind an IK, the inputs of the
// IK run going.

#include "RunController.h"

#include <functional>
#include <string>

namespace variplan {
struct Project;
}

namespace variplan::gui {

class ProjectDocument;

class IkFollower {
public:
    struct Window {
        std::function<bool()> ikOnScreen;  ///< an IK of the project's inputs is shown
        std::function<bool()> anyIk;       ///< some IK was solved (of these inputs or others)
        std::function<void()> solve;       ///< solves the project's IK (MainWindow::solveIk, which calls started())
    };
    IkFollower(const ProjectDocument& doc, const RunController& runs, Window window);

    /// From here on (the window's constructor done) edits solve; before, main() and the tests do.
    void enable() { enabled_ = true; }

    /// Solves the IK again when the one on screen is not of the inputs (evenWithoutIk: also when
    /// none was solved yet, as after an edit of the path or a switch to the arm).
    void keepCurrent(bool evenWithoutIk);
    /// Whether an IK run of the project's inputs is going on (none need start again).
    bool underway(const Project& project) const;
    /// `run` (a plan) waits when the IK of its path is being solved; returns whether it does.
    bool deferUntilSolved(std::function<void()> run);
    /// Forgets the plan queued and the IK owed (another robot on screen, another project).
    void forget(bool alsoTheOwedIk);

    /// The window's IK run starts with these inputs / has delivered.
    void started(const Project& project);
    void delivered() { inFlight_ = false; }
    /// The run controller's started and finished, seen after the window's own handling (finished
    /// may start the queued plan or the IK owed).
    void runStarted(RunController::Kind kind);
    void runFinished(RunController::Kind kind, bool cancelled, const QString& error);

private:
    const ProjectDocument& doc_;
    const RunController& runs_;
    Window window_;
    bool enabled_ = false;
    bool owed_ = false;      ///< the IK waits for the run going (a switch to the arm during a plan)
    bool inFlight_ = false;  ///< an IK run was started and has not delivered
    std::string runInputs_;  ///< the inputs of the IK run last started (ikInputsFingerprint)
    std::function<void()> queued_;  ///< a plan asked for while the IK of its path was solving
};

}  // namespace variplan::gui
