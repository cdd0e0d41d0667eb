#pragma once
// The window's side of a robot (the core's side is robots/RobotCase.h): its editors, by the panel
// they sit in, its canvas, its actions, the plot tabs it fills, and how it draws its set-up, its
// plans and its motion. Each registered robot has one (robots/RobotWorkbenches.cpp); the window,
// the editor panels, the plot board and the player ask the active robot's and never branch on the
// kind. A robot planned along an IK path (RobotCase::ikScenario) also shows the IK run as it goes.

#include "ProjectDocument.h"
#include "RunController.h"
#include "robots/CommandLineFlags.h"
#include "run/ProjectRuns.h"

#include <QList>
#include <QObject>
#include <QPointF>
#include <QVector>
#include <QSize>
#include <QString>
#include <QStringList>
#include <memory>
#include <string>
#include <vector>

class QAction;
class QWidget;

namespace variplan::gui {

class PlotBoard;

class RobotWorkbench : public QObject {
    Q_OBJECT
public:
    /// The editor panels, in the order they are docked (the planner's own panel follows them).
    enum class Panel { Project, Robot, IkAndTrajectory, Planning };
    struct EditorSection {
        Panel panel;
        QWidget* widget;
    };

    /// How `variplan --screenshot` pictures it (ScreenshotCommand.cpp).
    struct Showcase {
        int intervals = 0;          ///< planning intervals for the pictures (0: the case's own)
        QString run;                ///< the window action pictured: "compare", "planAl", "planIpopt"
        bool studies = false;       ///< the speed-up (along an IK path) and the studies too
        int sample = 6;             ///< the sample (or path point) the robot is drawn at
        QSize canvasSize{900, 700};
        QStringList plots;          ///< its plot tabs pictured alone: plot-<shortName>-<tab>.png
        /// Further set-ups pictured by their plots (plot-<shortName>-<name>-<tab>.png): command-line
        /// flags of the robot (RobotCase::applyFlags), the action run, then the studies.
        struct Variant {
            QString name;
            FlagValues flags;
            QString run;
            QStringList plots;
        };
        std::vector<Variant> variants;
    };

    explicit RobotWorkbench(ProjectDocument& document, QObject* parent = nullptr) : QObject(parent), doc_(document) {}

    /// Its RobotCase::kind().
    virtual std::string kind() const = 0;
    /// "Serial arm (the parallel variational-IK paper)": its item in the robot chooser.
    virtual QString title() const = 0;
    /// "arm": the stem of its pictures' file names (window-arm.png).
    virtual QString shortName() const = 0;
    virtual QWidget* canvas() const = 0;
    virtual Showcase showcase() const = 0;
    /// Its editors, built once; the panels take them over.
    virtual std::vector<EditorSection> editors() = 0;
    /// The plot tabs it fills (PlotBoard's panel names); the window hides the others while it is active.
    virtual QStringList plotTabs() const = 0;
    /// Run-menu actions of its own, shown while it is active (the window owns them once added).
    virtual QList<QAction*> actions() { return {}; }
    /// Widgets for the player's row (shown while it is active).
    virtual QList<QWidget*> playerWidgets() { return {}; }

    /// It became the active robot: its canvas shows its whole set-up.
    virtual void activated() {}
    /// Shows the project in its editors (the field being typed in keeps its text) and on its canvas.
    virtual void show(const Project& project) = 0;
    /// Marks the fields and cells the validation names.
    virtual void showIssues(const ValidationReport& report) = 0;
    /// Draws the plan on its canvas (null: none to draw).
    virtual void drawPlan(const PlanRun* run, const Project& project) = 0;
    /// Marks the plan on its canvas as stale (the set-up changed since).
    virtual void setPlanStale(bool stale) = 0;
    /// Draws the robot in a planned state: p, w (rate) and v (acceleration) of a sample, or between
    /// two (`atSample` false: tau is not the plan's there).
    virtual void showPlannedState(const Project& project, const PlannedSample& state, bool atSample) = 0;
    /// The force plot's axis ("joint torque [N m]") and a force's symbol ("tau": tau1, tau2, ...).
    virtual QString forceAxis() const = 0;
    virtual QString forceSymbol() const = 0;
    /// The force plot's title and tab: "Torques" for jointed robots, the actuators' forces otherwise.
    virtual QString forcesTitle() const { return tr("Torques"); }
    /// The "Manipulability" plot's title and tab: a parallel machine draws its singularity margins there.
    virtual QString manipulabilityTitle() const { return tr("Manipulability"); }
    /// Plots of its own for a plan (the board has drawn the forces, the power and the timing).
    virtual void plotPlan(PlotBoard& /*board*/, const PlanRun& /*run*/, const Project& /*project*/, const QString& /*solver*/) {}
    /// The plot tabs plotPlan draws (marked stale with the plan, emptied on a switch of robot).
    virtual QStringList planPlots() const { return {}; }

    // --- A robot planned along an IK path: the IK run as it goes.
    /// A new IK run of the project's path starts; returns the points the canvas shows.
    virtual int ikStarted() { return 0; }
    virtual void ikBatch(const LiveIkBatch& /*batch*/) {}
    /// The IK run (final, or a live re-solve while dragging).
    virtual void ikFinished(std::shared_ptr<const IkRun> /*run*/) {}
    /// The IK shown is gone with its project (File > Open, New): its points are drawn unsolved.
    virtual void clearIk() {}
    /// Draws the robot at IK point `index`; returns its read-out ("point 12: error ...").
    virtual QString showIkPoint(const Project& /*project*/, const IkRun& /*ik*/, int /*index*/) { return {}; }
    /// A cancel: its own animations stop.
    virtual void cancel() {}

signals:
    /// An edit that changes the IK path (path, links): the window re-solves it.
    void pathEdited();
    /// A drag moves the IK path: the window re-solves at once, on its own thread.
    void pathDragged();
    /// The user picked IK point `index` on the canvas.
    void pathPointPicked(int index);
    /// A line for the status bar.
    void status(const QString& text);
    /// A table cell's text refused ("'abc' is not a number; it stays 500"): for the status line, until
    /// the next edit.
    void refused(const QString& text);
    /// Something of the workbench's own plays on its canvas (the arm's batch replay), or stopped:
    /// Run > Cancel (Esc) stops it.
    void playing(bool active);

protected:
    ProjectDocument& doc_;
};

/// One workbench per registered robot, in the registry's order (robots/RobotRegistry.h).
std::vector<std::unique_ptr<RobotWorkbench>> makeRobotWorkbenches(ProjectDocument& document);

/// A planar machine's planned end-effector positions: its samples' first two coordinates (none
/// without a plan).
inline QVector<QPointF> plannedPositions(const PlanRun* run)
{
    QVector<QPointF> positions;
    if (run)
        for (const PlannedSample& s : run->samples) positions << QPointF(s.p[0], s.p[1]);
    return positions;
}

}  // namespace variplan::gui
