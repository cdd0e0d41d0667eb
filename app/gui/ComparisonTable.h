#pragma once
// The Comparison dock's table: the three planners' plans of the same inputs side by side (the AL,
// the interior point, Ipopt: how each ended, travel time, objective, cost, work, peak force,
// violation, iterations, wall time; a solve that did not succeed in dark red), filled by a Compare and emptied by any other plan, so that it never sets plans of
// different set-ups side by side.

#include "run/ProjectRuns.h"

#include <QStringList>
#include <QTableWidget>
#include <vector>

namespace variplan::gui {

class ComparisonTable : public QTableWidget {
    Q_OBJECT
public:
    explicit ComparisonTable(QWidget* parent = nullptr);
    /// The plans in the columns' order (AL, interior point, Ipopt); `forceUnit` labels the peak force ("N", "N m").
    void showRuns(const std::vector<const PlanRun*>& runs, const QString& forceUnit);
    /// Empty; the peak row names no robot's unit (the last one's "peak torque [N m]" stayed on the PKM's).
    void clearRuns();
    /// The plans are of an earlier set-up: every column's header says so, the numbers greyed.
    void setStale(bool stale);
    bool isStale() const { return stale_; }
    static constexpr int kStatusRow = 0, kForceRow = 5;

private:
    std::vector<bool> failed_;  ///< per column: the solve did not end usable
    bool stale_ = false;
    QStringList names_;  ///< the columns' solvers (clearRuns: the three planners)
};

}  // namespace variplan::gui
