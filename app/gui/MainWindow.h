#pragma once
// The workbench window: the active robot's canvas in the centre, editors and plots in dock panels,
// menus and a toolbar; every edit goes through the ProjectDocument (undoable), every solve through
// the RunController (off the GUI thread). What differs between robots -- editors, canvas, actions,
// plot tabs, drawing -- it asks the active robot's workbench (robots/RobotWorkbench.h); it wires
// widgets to the core and holds no numerics itself.

#include "AnimationExport.h"
#include "Autosave.h"
#include "Dialogs.h"
#include "IkFollower.h"
#include "MotionPlayer.h"
#include "PlanResults.h"
#include "PlotBoard.h"
#include "ProjectDocument.h"
#include "ProjectEditors.h"
#include "ProjectFiles.h"
#include "RunController.h"
#include "WindowExports.h"
#include "project/SavedPlans.h"
#include "robots/RobotWorkbench.h"

#include <QMainWindow>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

class QComboBox;
class QDockWidget;
class QLabel;
class QMenu;
class QStackedWidget;
class QTableView;
class QToolButton;

namespace variplan::widgets {
class FieldForm;
}

namespace variplan::gui {

class ComparisonTable;
class StatusSummary;
class StudyController;
class InputGuard;
class RunStatusBar;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    /// `dialogs`: the seam for modal questions (null: real dialogs). `autosaveDir`: empty = none.
    explicit MainWindow(Dialogs* dialogs = nullptr, const QString& autosaveDir = {}, QWidget* parent = nullptr);
    ~MainWindow() override;

    ProjectDocument& document() { return doc_; }
    RunController& runs() { return runs_; }
    PlotBoard& plots() { return plots_; }
    /// The active robot's workbench, and its canvas (the one on screen).
    RobotWorkbench& activeRobot() const;
    QWidget* canvas() const { return activeRobot().canvas(); }
    /// Every robot's workbench, in the registry's order.
    const std::vector<std::unique_ptr<RobotWorkbench>>& robots() const { return robots_; }
    widgets::FieldForm* form(const QString& name) const;
    QAction* action(const QString& name) const;
    QString statusSummary() const;
    std::shared_ptr<const IkRun> lastIk() const { return ik_; }
    /// The active robot's last plan by `solver`.
    std::shared_ptr<const PlanRun> lastPlan(PlannerKind solver) const { return plans_.last(doc_.project().activeKind(), solver); }
    /// The plan the canvas and the player show: the AL's, else Ipopt's, of the project's current robot.
    std::shared_ptr<const PlanRun> shownRun() const;
    bool planIsStale() const { return planStale_; }
    /// Runs a study of the active robot as Run > Run study does after its dialog (false: refused,
    /// the status line says why).
    bool runStudy(const StudySettings& settings);
    const StudyController& studies() const { return *studies_; }
    /// Offers the autosave back when the last session crashed (called once after show()).
    void offerRecovery();
    bool openProject(const QString& file);
    /// What `variplan [PROJECT]` does once shown: opens the file, or (none given, or one that does not
    /// open: its error said in a box) solves the start's project as a plain start does.
    void start(const QString& file);
    bool saveProjectAs(const QString& file);
    /// File > Export without its file dialogs (WindowExports.h): what the batch job and the tests call.
    bool exportJointsCsv(const QString& file) { return exports_->exportJointsCsv(file); }
    bool exportPlanCsv(const QString& file) { return exports_->exportPlanCsv(file); }
    bool exportStudyCsv(const QString& file, bool timeWeight) { return exports_->exportStudyCsv(file, timeWeight); }
    /// The shown plan (or, without one, the IK path) as an animation (AnimationExport.h), stale or
    /// not; the summary line says what was written.
    AnimationResult exportAnimation(const AnimationSettings& settings) { return exports_->exportAnimation(settings); }
    /// Every plot as PNG and PDF into `dir`; returns the files written.
    QStringList exportPlots(const QString& dir) { return exports_->exportPlots(dir); }
    /// Draws the robot at path point / sample `index` (the animation's scrub position).
    void showAt(int index);
    /// Draws the robot on the planned motion at time t (s), between samples too.
    void showAtTime(double t);

protected:
    bool event(QEvent* event) override;
    void closeEvent(QCloseEvent* event) override;
    void showEvent(QShowEvent* event) override;

private:
    void buildActions();
    void buildDocks();
    void refreshFromDocument();
    void refreshTitle();
    /// A validation issue as the status line shows it: the field as the editors name it, then the message.
    QString shownIssue(const FieldIssue& issue) const;
    /// The Comparison table: the AL's and Ipopt's plans side by side after a Compare, empty otherwise.
    void showComparison(bool compared);
    /// After an open: the plans the file kept, rebuilt without solving and shown (stale when the
    /// inputs changed after they were planned), or why they could not be.
    /// studiesNote: what the studies' restore said, to go on the same status line.
    void restoreSavedPlans(const QString& studiesNote);
    /// The plots, table, canvas and status line of the plans (latestPlan_; Compare's three).
    void showPlans();
    /// The status line of the shown plan ("interior point optimal: T = ..."; a Compare's with its gaps).
    QString planLine() const;
    /// The status line the active robot rests on: its plan's, its IK's, or "not planned yet".
    void showRestingSummary();
    void refreshValidation();
    /// Plan, Compare and the planners' actions named for what they run on the active robot.
    void refreshPlannerActionTexts();
    /// Shows the active robot's canvas, docks, plot tabs, actions and results, hides the others';
    /// returns whether another robot was shown before.
    bool showActiveRobot();
    /// Whether `run` (a plan) waits for the IK of its path being solved now (IkFollower), said on
    /// the status line.
    bool deferUntilIkSolved(std::function<void()> run);
    /// After a switch of robot: its own results drawn again, nothing of another robot's left.
    void showResultsOfActiveRobot();
    /// View > Reset layout: the docks as built, the active robot's shown.
    void resetLayout();
    /// The docks sized for the window: editors a fifth of its width each side, plots under a third of its height.
    void proportionDocks();
    /// markPlanStale, and the player refreshed for what it now plays.
    void setPlanStale(bool stale);
    /// Writes the crash-recovery copy (Autosave): after every step, plan and study.
    void autosave();
    /// The plans and studies on screen into `p`, with the inputs they were computed from: what Save
    /// and the autosave write.
    void storeResults(Project& p) const;
    /// The stale mark on the plots, canvases, Compare table and status line, the player left as it is
    /// (refreshFromDocument refreshes it after).
    void markPlanStale(bool stale);
    /// The player's range and read-out for what it scrubs: the current plan, else the IK's points.
    void refreshPlayer();
    /// What the player scrubs without a plan: the IK on screen, or a drag's live one.
    std::shared_ptr<const IkRun> ikForPlayer() const;
    void solveIk();
    /// The arm needs a fully solved IK of the current path and arm to plan; says why not in the status line.
    bool armIkReady();
    /// The arm's IK on screen when it is of the project's path and arm (else null: a run solves its own).
    std::shared_ptr<const IkRun> ikOnScreen() const;
    /// What a speed-up measurement depends on (the arm's IK scenario), to mark it stale.
    static std::string speedUpFingerprint(const Project& project);
    /// Before a run: what was typed in a field on screen and not yet entered is entered (the run
    /// would otherwise use the value the document still holds); text that is not a number stops
    /// the run, the status line says which field. False: not to run.
    bool commitTypedValues();
    void plan(PlannerKind solver);
    void compare();
    void onIkFinished(std::shared_ptr<const IkRun> run);
    void onPlanFinished(std::shared_ptr<const PlanRun> run);
    void liveResolve();
    void onProjectOpened();

    std::unique_ptr<Dialogs> ownDialogs_;
    Dialogs* dialogs_;
    ProjectDocument doc_;
    RunController runs_;
    PlotBoard plots_;
    std::unique_ptr<Autosave> autosave_;
    ProjectFiles* files_ = nullptr;  ///< a child of the window

    std::vector<std::unique_ptr<RobotWorkbench>> robots_;
    std::string shownRobot_;  ///< the robot whose canvas, docks and tabs are on screen
    QStackedWidget* canvasStack_ = nullptr;
    ProjectEditors* editors_ = nullptr;
    QMap<QString, QDockWidget*> editorDocks_, plotDocks_;  ///< by panel title
    QList<QAction*> ikPathActions_;  ///< shown only for a robot planned along an IK path
    MotionPlayer* player_ = nullptr;
    QMap<QString, QAction*> actions_;
    RunStatusBar* statusBar_ = nullptr;  ///< a child of the window
    StatusSummary* summary_ = nullptr;   ///< the status bar's summary line
    QMenu* helpMenu_ = nullptr;  ///< the last menu: View goes before it

    std::shared_ptr<const IkRun> ik_;
    bool liveIk_ = false;  ///< ik_ is a drag's live solve (liveResolve), until the full solve comes in
    std::unique_ptr<WindowExports> exports_;  ///< File > Export (after files_, which it writes through)
    PlanResults plans_;  ///< the plans, the one shown, their inputs
    bool planStale_ = false;
    bool workbenchPlaying_ = false;  ///< a workbench's replay plays (Cancel stops it)
    /// Keeps the IK on screen of the arm's inputs; what waits for it (after doc_ and runs_, which it reads).
    IkFollower ikFollower_;
    QString fileStatusLine_;         ///< the last "Saved ..." / "Opened ..." line
    QString cannotRunLine_;          ///< the status line a run refused for a field's text put up
    QString refusedLine_;            ///< the status line a table cell's refused text put up
    QString cancelledNote_;  ///< a cancelled run's line where it left a finished plan in place, said again when the run ends
    QString restoredNote_;   ///< what an open restored, kept for the status line after the IK it starts
    bool restoredPlanNote_ = false;  ///< restoredNote_ ends with the shown plan's line (its stale mark follows)
    ComparisonTable* comparison_ = nullptr;  ///< the Comparison dock's table
    StudyController* studies_ = nullptr;     ///< a child of the window
    std::string speedUpInputs_;              ///< speedUpFingerprint of the measurement shown ("": none)
    QByteArray defaultState_;  ///< the docks as built (View > Reset layout)
    bool proportionOnShow_ = false;
    bool shownOnce_ = false;  ///< the canvas is fitted on the first show  ///< no layout of the user's: the docks are sized when first shown
    InputGuard* inputGuard_ = nullptr;  ///< a child of the window
    static constexpr int kMinimumEditorWidth = 260, kMinimumPlotHeight = 160;
};

}  // namespace variplan::gui
