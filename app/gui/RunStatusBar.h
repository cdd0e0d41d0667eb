#pragma once
// The window's status bar: the summary line (StatusSummary: the last run's result or message), the
// world position under the mouse on the canvas, the issue that keeps runs from starting, the elapsed
// time of the run going on and its progress. It follows the RunController itself (a run started, an
// IK batch, a planner iteration, a run finished); the window tells it everything else it says.

#include "RunController.h"

#include <QElapsedTimer>
#include <QObject>
#include <QPointF>

class QLabel;
class QProgressBar;
class QStatusBar;
class QTimer;

namespace variplan::gui {

class StatusSummary;

class RunStatusBar : public QObject {
    Q_OBJECT
public:
    /// Fills `bar` (the window's) and follows `runs`.
    RunStatusBar(QStatusBar* bar, RunController& runs, QObject* parent);

    StatusSummary* summary() const { return summary_; }
    /// "Cannot run: ..." while the set-up has an issue; empty: none.
    void setValidation(const QString& issue);
    /// The robot the run going on is of: its progress line names it once another robot is on screen.
    void setRunRobot(const QString& title) { runRobot_ = title; }
    /// The canvas' world position under the mouse (m; shown in mm), and none once it left the canvas.
    void showCursor(QPointF world);
    void clearCursor();
    /// An IK run of `points` points is about to start: the progress bar counts them.
    void expectIkPoints(int points);
    /// A switch of robot: the cursor, elapsed and progress read-outs were of another robot's canvas
    /// and run. The bar is emptied; a run going on keeps it busy, and ends with it empty (its result
    /// is not this robot's).
    void clearReadouts();

private:
    void showElapsed();

    RunController& runs_;
    QElapsedTimer clock_;
    QTimer* ticker_ = nullptr;
    QProgressBar* progress_ = nullptr;
    QLabel* elapsed_ = nullptr;
    StatusSummary* summary_ = nullptr;
    QLabel* validation_ = nullptr;
    QLabel* cursor_ = nullptr;
    bool runOffScreen_ = false;  ///< the run going on is of a robot no longer on screen
    QString runRobot_;           ///< its robot's title
};

}  // namespace variplan::gui
