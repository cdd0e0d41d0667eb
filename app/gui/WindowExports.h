#pragma once
// File > Export: the joints CSV, the plan CSV, the study CSVs, the plots as PNG/PDF and the
// animation, of what the window shows. Each export says why when there is nothing to write, and asks before writing a
// result of other inputs (stale) or of a solve that did not succeed, marking the file's first line
// so; the CSVs are the CLI's, written atomically (ProjectFiles::writeExport). The window keeps the
// results; this class reads them through the accessors it is given.

#include "AnimationExport.h"
#include "StudyResults.h"

#include <QCoreApplication>
#include <QString>
#include <QStringList>
#include <functional>
#include <memory>
#include <optional>

class QAction;
class QWidget;

namespace variplan {
struct IkRun;
struct PlanRun;
}  // namespace variplan

namespace variplan::gui {

class Dialogs;
class PlotBoard;
class ProjectDocument;
class ProjectFiles;
class RobotWorkbench;

class WindowExports {
    Q_DECLARE_TR_FUNCTIONS(WindowExports)

public:
    /// What the exports read off the window and what they tell it.
    struct Window {
        std::function<std::shared_ptr<const PlanRun>()> shownRun;  ///< the plan on screen (null: none)
        std::function<std::shared_ptr<const IkRun>()> lastIk;      ///< the last IK solved (null: none)
        std::function<bool()> planStale;                           ///< the plan on screen is of other inputs
        std::function<RobotWorkbench&()> activeRobot;
        std::function<void()> redrawAtPlayer;  ///< the robot back where the player has it (after an animation)
        std::function<void(const QString&)> say;  ///< the status line
        std::function<const StudyResults&()> studies;  ///< the studies kept
    };

    WindowExports(QWidget* parent, Dialogs& dialogs, const ProjectDocument& doc, ProjectFiles& files, PlotBoard& plots, Window window);

    /// File > Export joints CSV / plan CSV: what there is (and whether it is stale) is asked first,
    /// then a file name.
    void askAndExportJoints();
    void askAndExportPlan();
    /// File > Export study CSV: the active robot's studies (its Pareto front's and its sensitivity's),
    /// a file asked for each.
    void askAndExportStudies();
    /// File > Export plots: a folder asked, then every plot of the active robot as PNG and PDF.
    void askAndExportPlots();
    /// File > Export animation: what to animate, the settings dialog, the export.
    void askAndExportAnimation();

    /// The same without the file dialogs (the batch job and the tests): false when nothing was written.
    bool exportJointsCsv(const QString& file);
    bool exportPlanCsv(const QString& file);
    /// The active robot's study on the Pareto front (timeWeight) or on the Sensitivity plot.
    bool exportStudyCsv(const QString& file, bool timeWeight);
    /// The shown plan (or, without one, the IK path) as an animation (AnimationExport.h).
    AnimationResult exportAnimation(const AnimationSettings& settings);
    /// The active robot's plots with data, as PNG and PDF into `dir`: the files written.
    QStringList exportPlots(const QString& dir);

    /// The animation action's text: whether videos can be made (ffmpeg looked for each time).
    void refreshAnimationAction(QAction* action) const;

private:
    /// Before an export: "" to write as it is, a "# stale ..." / "# failed ..." / "# cancelled ..." first line to write it
    /// labelled, or nothing (there is none, said in a dialog, or the user declined).
    std::optional<QString> jointsLabel();
    std::optional<QString> planLabel(const PlanRun* run);
    bool writeJointsCsv(const QString& file, const QString& label, const IkRun& ik);
    bool writePlanCsv(const QString& file, const QString& label, const PlanRun& run);
    std::optional<QString> studyLabel(const StudyResults::Entry& study);
    bool writeStudyCsv(const QString& file, const QString& label, const StudyResults::Entry& study);
    /// What exports are named after: "p1" (the project's name) or "seed001-line" (its built-in case).
    QString stem() const;
    /// The name an export of `what` ("joints", "ipopt-plan") is offered: "p1-ipopt-plan.csv".
    QString fileName(const QString& what) const;

    QWidget* parent_;
    Dialogs& dialogs_;  ///< the window's (a test's scripted ones in their place)
    const ProjectDocument& doc_;
    ProjectFiles& files_;
    PlotBoard& plots_;
    Window window_;
    AnimationSettings animationDefaults_;  ///< the last export's settings, offered again
};

}  // namespace variplan::gui
