#pragma once
// The workbench's plot panels and what each shows: how IK records, planned samples, solver
// progress, speed-up cells and study samples become graphs. Units on screen: mm, degrees, ms;
// energy in joules.

#include "RunController.h"
#include "PlotPanel.h"

#include <QMap>

class QCustomPlot;
#include <QString>
#include <limits>
#include <vector>

namespace variplan::gui {

class PlotBoard {
public:
    PlotBoard();
    /// Panels by name, in display order.
    const std::vector<widgets::PlotPanel*>& panels() const { return panels_; }
    widgets::PlotPanel* panel(const QString& name) const;

    /// A new IK run of `points` points with `dof` joints: live buffers reset.
    void beginIk(int points, int dof, int workers);
    void addIkBatch(const LiveIkBatch& batch);
    /// The finished IK: every point (unless the live batches of this run drew them already),
    /// manipulability, notes.
    void showIk(const IkRun& run, const SerialArm& arm, bool cancelled, bool pointsAlreadyDrawn);
    void beginPlan(bool keepOtherSolver);
    void addPlanProgress(const std::vector<PlanProgress>& reports);
    void showPlan(const PlanRun& run, const Project& project);
    void beginSpeedUp(const QString& pathName);
    void addSpeedUpCells(const std::vector<SpeedUpCell>& cells);
    void beginStudy();
    void addStudySamples(const std::vector<StudySample>& samples);
    /// Marks the planning plots as stale (the set-up changed since).
    void setPlanStale(bool stale);

private:
    widgets::PlotPanel* add(const QString& name, const QString& x, const QString& y);
    std::vector<widgets::PlotPanel*> panels_;
    /// Writes one solved point into the IK graphs, in place.
    void setIkPoint(int index, const PointRecord& record, const double* jointsRad, int dof);
    void replotIk();
    QCustomPlot* errorPlot_ = nullptr;  ///< looked up once per run, not once per point
    QCustomPlot* jointPlot_ = nullptr;
    int points_ = 0;
    int pointsSet_ = 0;  ///< points written since beginIk (the live batches)
    struct IkRanges {
        double error = 0.0, iterations = 0.0;
        double qMin = std::numeric_limits<double>::infinity(), qMax = -std::numeric_limits<double>::infinity();
    } ranges_;
    QVector<double> workerPoints_;
    // Convergence history per solver.
    QVector<double> alX_, alObjective_, alViolation_, ipX_, ipObjective_, ipViolation_;
    std::vector<SpeedUpCell> cells_;
    QString speedUpPath_;
    std::vector<StudySample> study_;
};

}  // namespace variplan::gui
