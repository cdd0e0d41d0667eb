#pragma once
// Run > Run study (F9) from question to plot: asks which of the active robot's parameters to sweep
// (StudyDialog through the Dialogs seam), runs it off the GUI thread (RunController), draws its
// points as they finish, keeps it with the inputs it was run on (StudyResults) and shows, for the
// robot on screen, its Pareto front and its sensitivity, marked stale while the inputs differ.

#include "Dialogs.h"
#include "PlotBoard.h"
#include "ProjectDocument.h"
#include "RunController.h"
#include "StudyResults.h"

#include <QObject>
#include <memory>
#include <string>

class QWidget;

namespace variplan::gui {

class StudyController : public QObject {
    Q_OBJECT
public:
    StudyController(ProjectDocument& document, RunController& runs, PlotBoard& plots, Dialogs& dialogs, QWidget* window);

    /// F9: the dialog, then the study. ik: the arm's IK on screen when it is of this path (else null).
    void askAndRun(std::shared_ptr<const IkRun> ik);
    /// Starts a study of the active robot; false (said through status) when the project or the
    /// settings cannot be studied.
    bool run(const StudySettings& settings, std::shared_ptr<const IkRun> ik);
    /// Draws the active robot's studies (or clears the plots), those of other inputs than the
    /// project's now marked stale (studyInputsFingerprint).
    void show();
    /// After an open: the studies the project keeps; an error message when they cannot be read.
    QString restore(const Project& project);
    /// Into a project about to be saved.
    void store(Project& project) const { storeStudies(project, results_.toSave()); }
    const StudyResults& results() const { return results_; }

signals:
    void status(const QString& message);

private:
    void onFinished(bool cancelled, const QString& error);
    ProjectDocument& document_;
    RunController& runs_;
    PlotBoard& plots_;
    Dialogs& dialogs_;
    QWidget* window_;
    StudyResults results_;
    QString shown_;  ///< what the plots show (robot, studies, stale): redrawn only when it changes
};

}  // namespace variplan::gui
