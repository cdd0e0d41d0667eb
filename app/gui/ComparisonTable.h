#pragma once
// The Comparison dock's table: the AL's and Ipopt's plans of the same inputs side by side (travel
// time, objective, cost, work, peak force, violation, iterations, wall time), filled by a Compare
// and emptied by any other plan, so that it never sets plans of different set-ups side by side.

#include "run/ProjectRuns.h"

#include <QTableWidget>

namespace variplan::gui {

class ComparisonTable : public QTableWidget {
    Q_OBJECT
public:
    explicit ComparisonTable(QWidget* parent = nullptr);
    /// Both plans; `forceUnit` labels the peak force ("N", "N m").
    void showRuns(const PlanRun& al, const PlanRun& ipopt, const QString& forceUnit);
    void clearRuns() { clearContents(); }
};

}  // namespace variplan::gui
