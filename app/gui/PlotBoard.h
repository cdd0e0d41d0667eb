#pragma once
// The workbench's plot panels and what each shows: how IK records, planned samples, solver
// progress, speed-up cells and study samples become graphs (the IK's and the plan's in PlotBoard.cpp,
// the speed-up's and the studies' in PlotBoardStudies.cpp). Units on screen: mm, degrees, ms; energy
// in joules.

#include "RunController.h"
#include "LiveSeries.h"
#include "PlotPanel.h"
#include "robots/RobotWorkbench.h"

#include <QElapsedTimer>
#include <QMap>
#include <QTimer>

class QCustomPlot;
#include <QString>
#include <limits>
#include <vector>

namespace variplan::gui {

class PlotBoard {
public:
    PlotBoard();
    ~PlotBoard();
    PlotBoard(const PlotBoard&) = delete;
    PlotBoard& operator=(const PlotBoard&) = delete;
    /// Panels by name, in display order.
    const std::vector<widgets::PlotPanel*>& panels() const { return panels_; }
    widgets::PlotPanel* panel(const QString& name) const;
    /// The i-th colour of the plots' palette (a robot's own plots use it too).
    static QColor seriesColour(int i);

    /// A new IK run of `points` points with `dof` joints: live buffers reset.
    void beginIk(int points, int dof, int workers);
    void addIkBatch(const LiveIkBatch& batch);
    /// True when the IK graphs are laid out for `points` points of `dof` joints.
    bool ikRunMatches(int points, int dof) const { return points_ == points && static_cast<int>(jointSeries_.size()) == dof; }
    /// The finished IK: every point (unless the live batches of this run drew them already),
    /// manipulability, notes.
    void showIk(const IkRun& run, const SerialArm& arm, bool cancelled, bool pointsAlreadyDrawn);
    void beginPlan(bool keepOtherSolver);
    void addPlanProgress(const std::vector<PlanProgress>& reports);
    /// The Convergence plot of finished plans from the reports they keep (PlanResult::convergence):
    /// a plan shown again, after a switch of robot or a reopen, with its convergence.
    void showConvergence(const std::vector<const PlanRun*>& runs);
    /// The plan's forces, power, timing; then `robot`'s own plots of it (RobotWorkbench::plotPlan).
    void showPlan(const PlanRun& run, const Project& project, RobotWorkbench& robot);
    /// Another solver's plan of the same problem (Compare), over the plots showPlan drew: dashed
    /// (Ipopt) or dash-dotted (the interior point).
    void overlayPlan(const PlanRun& other, RobotWorkbench& robot, Qt::PenStyle style = Qt::DashLine);
    /// A speed-up measurement begins on a path of this shape (PathSpec::type): the paper's Table III
    /// row of that shape is drawn beside it, all three of them for a shape the paper did not measure.
    void beginSpeedUp(const QString& pathShape);
    void addSpeedUpCells(const std::vector<SpeedUpCell>& cells);
    /// A study's points: a time-weight sweep on the Pareto front (work over T), any other on the
    /// Sensitivity plot (work and T over the parameter, its axis named by the run). Null clears
    /// the plot. `note` ("stale: ...", "partial: cancelled") is shown over it.
    void showStudy(bool timeWeight, const StudyRun* run, const QString& note);
    /// Marks the speed-up measurement as of another path or IK set-up.
    void setSpeedUpStale(bool stale);
    /// Marks the IK's plots as of other inputs (an edit the IK cannot follow yet: a link length the
    /// validation refuses); a new IK takes the mark off.
    void setIkStale(bool stale);
    /// Marks every plot the plan drew as stale (the set-up changed since).
    void setPlanStale(bool stale);
    /// Empties the plan and IK plots (another robot's results are never left on screen), each
    /// with a hint of how to fill it; `robotPlanPlots`: the robot's own plots of a plan
    /// (RobotWorkbench::planPlots), `ikPath`: the robot has an IK path (the IK plots' hint).
    /// forceAxis: the robot's force axis ("leg force [N]"), what its empty Torques plot says.
    void clearResults(const QStringList& robotPlanPlots, bool ikPath, const QString& forceAxis);

private:
    widgets::PlotPanel* add(const QString& name, const QString& x, const QString& y);
    std::vector<widgets::PlotPanel*> panels_;
    /// Writes one solved point into the IK graphs, in place.
    void setIkPoint(int index, const PointRecord& record, const double* jointsRad, int dof);
    void replotIk();
    std::vector<widgets::LiveSeries> errorSeries_{2};  ///< error [mm], iterations
    std::vector<widgets::LiveSeries> jointSeries_;     ///< one per joint [deg]
    widgets::LiveSeries manipulabilitySeries_;
    QElapsedTimer lastIkReplot_;
    QTimer deferredIkReplot_;
    int points_ = 0;
    int pointsSet_ = 0;  ///< points written since beginIk (the live batches)
    QVector<double> workerPoints_;
    /// One solver's convergence history: iteration, objective, largest violation.
    struct Convergence {
        QVector<double> x, objective, violation;
        void add(double at, double f, double v) { x << at; objective << f; violation << v; }
        void clear() { x.clear(); objective.clear(); violation.clear(); }
    };
    Convergence al_, ipopt_, interiorPoint_;
    /// Where the AL's continuation moved to another level (inner iteration, label), kept with the
    /// history so that a compare run's Ipopt start redraws them.
    struct LevelMark {
        double x;
        QString label;
    };
    QVector<LevelMark> alLevels_;
    int alLevel_ = -1;  ///< coarseIntervals of the last AL report (-1: none yet)
    void drawLevelMarks();
    /// The Convergence plot's iteration axes: the ones its solvers have drawn on.
    void showConvergenceAxes();
    /// The IK plots' value axes from the series' running extremes.
    void setIkRanges();
    QStringList planPanels_{"Torques", "Power and energy", "Timing", "Convergence"};  ///< what the plan shown drew
    /// The shown plan's own note (a cancelled or unconverged one's) and whether it is stale: both
    /// go in the title of every plot it drew.
    QString planNote_;
    bool planStale_ = false;
    /// The IK's plots' own note (a cancelled IK's) and whether they are stale (setIkStale).
    QString ikNote_;
    bool ikStale_ = false;
    void noteIkPanels();
    /// The Torques panel's limit lines (graph indices) and where they end: a plan overlaid by
    /// Compare that runs longer stretches them to its end.
    std::vector<int> forceLimitGraphs_;
    double forceLimitEnd_ = 0.0;
    bool convergenceLive_ = false;  ///< Convergence shows a solve going on, not the plan shown
    void notePlanPanels();
    static QString planStatusNote(PlanStatus status);
    std::vector<SpeedUpCell> cells_;
    QString speedUpPath_;
    QString speedUpNote_;  ///< the measurement's T_serial / T_1, kept under the stale mark
};

}  // namespace variplan::gui
