#include "ComparisonTable.h"

#include "robots/RobotRuns.h"

#include <QHeaderView>
#include <algorithm>

namespace variplan::gui {

ComparisonTable::ComparisonTable(QWidget* parent) : QTableWidget(9, 3, parent)
{
    setObjectName("comparisonTable");
    // The status first: the figures of a failed or infeasible solve are its last iterate's, and the
    // table gave no sign of it (session 24's user compared three failed plans).
    setVerticalHeaderLabels({tr("status"), tr("travel time T [s]"), tr("objective"), tr("cost (weighted)"), tr("actuator work [J]"),
                             QString(), tr("max violation"), tr("iterations"), tr("wall time [s]")});
    clearRuns();  // the columns' names and the force row's, as an emptied table has them
    setEditTriggers(QAbstractItemView::NoEditTriggers);
    horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
}

void ComparisonTable::showRuns(const std::vector<const PlanRun*>& runs, const QString& forceUnit)
{
    clearContents();
    // A torque where the actuators are joints (N m), a force where they are legs or sliders (N).
    setVerticalHeaderItem(kForceRow, new QTableWidgetItem((forceUnit.contains('m') ? tr("peak torque [%1]") : tr("peak force [%1]")).arg(forceUnit)));
    // Each column named by the solver that ran (the arm timed along its path: "barrier", not "AL").
    names_.clear();
    for (const PlanRun* run : runs) names_ << QString::fromStdString(solverDisplayName(*run));
    setColumnCount(static_cast<int>(runs.size()));
    failed_.clear();
    for (const PlanRun* run : runs) failed_.push_back(!run->result.usable());
    int column = 0;
    for (const PlanRun* run : runs) {
        const PlanResult& r = run->result;
        const QString status = QString::fromStdString(toString(r.status)) +
                               (r.usable() ? QString() : tr(" (last iterate)"));
        const QStringList cells{status, QString::number(run->travelTime, 'f', 4), QString::number(r.objective, 'g', 9),
                                QString::number(run->cost, 'g', 6), QString::number(run->work, 'f', 3),
                                QString::number(run->peakForce, 'f', 3),
                                QString::number(std::max(r.equalityViolation, r.inequalityViolation), 'e', 1),
                                run->solver != PlannerKind::AugmentedLagrangian || run->alongPath() ? QString::number(r.iterations)
                                                                                : tr("%1 outer, %2 inner").arg(r.iterations).arg(r.innerIterations),
                                QString::number(r.seconds, 'f', 3)};
        for (int row = 0; row < cells.size(); ++row) setItem(row, column, new QTableWidgetItem(cells[row]));
        item(kStatusRow, column)->setToolTip(QString::fromStdString(r.message));
        ++column;
    }
    setStale(stale_);  // the colours, once the cells are in
}

void ComparisonTable::clearRuns()
{
    clearContents();
    setColumnCount(3);
    names_ = {tr("AL"), tr("interior point"), tr("Ipopt")};
    setVerticalHeaderItem(kForceRow, new QTableWidgetItem(tr("peak force / torque")));
    failed_.clear();
    setStale(false);
}

void ComparisonTable::setStale(bool stale)
{
    stale_ = stale;
    const QString mark = stale ? tr(" (stale)") : QString();
    QStringList labels;
    for (const QString& n : names_) labels << n + mark;
    setHorizontalHeaderLabels(labels);
    for (int r = 0; r < rowCount(); ++r)
        for (int c = 0; c < columnCount(); ++c)
            if (QTableWidgetItem* cell = item(r, c)) {
                // A solve that did not succeed in dark red, its figures those of its last iterate.
                const bool failed = c < static_cast<int>(failed_.size()) && failed_[static_cast<std::size_t>(c)];
                cell->setForeground(stale ? QColor(140, 140, 140) : failed ? QColor(170, 20, 20) : palette().text().color());
            }
    setToolTip(stale ? tr("Stale: the set-up changed since this Compare (F7 compares again)") : QString());
}

}  // namespace variplan::gui
