// PlotBoard's measurement plots: the IK's speed-up over the workers (against the paper's Table III)
// and a study's Pareto front or sensitivity; the plan's and the IK's plots are PlotBoard.cpp's.

#include "PlotBoard.h"

#include "studies/Seed000Tables.h"
#include "studies/SpeedUpMeasurement.h"

#include <limits>
#include <qcustomplot.h>

namespace variplan::gui {

namespace {
QColor colour(int i) { return PlotBoard::seriesColour(i); }
const double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

void PlotBoard::beginSpeedUp(const QString& pathShape)
{
    cells_.clear();
    speedUpNote_.clear();
    speedUpPath_ = pathShape;
    panel("Speed-up")->clearAll();
}

void PlotBoard::addSpeedUpCells(const std::vector<SpeedUpCell>& cells)
{
    cells_.insert(cells_.end(), cells.begin(), cells.end());
    auto* p = panel("Speed-up");
    p->clearAll();
    const std::vector<SpeedUpRow> rows = summarizeSpeedUp(cells_);
    if (rows.empty()) return;
    // Every repeat's speed-up (the spread) and the mean with its range as error bars.
    double serial = 0.0;
    int serialRepeats = 0;
    for (const SpeedUpCell& c : cells_)
        if (c.threads == 0) { serial += c.seconds; ++serialRepeats; }
    serial /= serialRepeats;
    QVector<double> x, y, mx, my, eff, lo, hi;
    for (const SpeedUpCell& c : cells_)
        if (c.threads > 0) { x << c.threads; y << serial / c.seconds; }
    for (const SpeedUpRow& r : rows) {
        mx << r.threads; my << r.meanSpeedUp;
        eff << (r.efficiency > 0 ? r.efficiency : kNaN);
        lo << r.meanSpeedUp - r.minSpeedUp; hi << r.maxSpeedUp - r.meanSpeedUp;
    }
    const int maxP = rows.back().threads;
    p->graph(0, "every repeat", colour(0), false, true);
    p->setData(0, x, y);
    // Each named by its baseline: the speed-up against the serial solve (the paper's Table III's
    // ratio), the efficiency against one pool worker (a 1.06 speed-up at one worker read as
    // contradicting an efficiency of 1).
    p->graph(1, "speed-up T_serial / T_p (ours, mean of repeats)", colour(0));
    p->setData(1, mx, my);
    auto* bars = new QCPErrorBars(p->plot()->xAxis, p->plot()->yAxis);
    bars->removeFromLegend();
    bars->setDataPlottable(p->plot()->graph(1));
    bars->setData(lo, hi);
    p->graph(2, "efficiency T_1 / (p T_p) (ours)", colour(2), true);
    p->setData(2, mx, eff);
    // The two baselines differ: a pool of one worker is not the serial solve (a user read a speed-up
    // of 1.25 and an efficiency of 1 at one worker as a contradiction); the title says by how much,
    // the legend names each one's baseline.
    speedUpNote_.clear();
    for (const SpeedUpRow& r : rows)
        if (r.threads == 1) speedUpNote_ = QObject::tr("at 1 worker T_serial / T_1 = %1").arg(r.meanSpeedUp, 0, 'f', 2);
    p->setNote(speedUpNote_);
    // The parallel variational-IK paper's Table III beside ours, for the matching path (all three paths otherwise).
    int gi = 3;
    for (const PaperScalingRow& row : kPaperTable3) {
        const QString name = row.path;
        if (!speedUpPath_.isEmpty() && !speedUpPath_.contains(name, Qt::CaseInsensitive) &&
            (speedUpPath_.contains("square") || speedUpPath_.contains("lozenge") || speedUpPath_.contains("circle")))
            continue;
        QVector<double> px, py;
        for (int k = 0; k < 4; ++k) { px << k + 1; py << row.serial / row.parallel[static_cast<std::size_t>(k)]; }
        p->graph(gi, QString("seed 000 Table III, %1").arg(name), colour(gi));
        p->plot()->graph(gi)->setPen(QPen(colour(gi), 1.4, Qt::DashDotLine));
        p->setData(gi++, px, py);
    }
    p->refresh();
    p->plot()->xAxis->setRange(0.5, std::max(4, maxP) + 0.5);
}

void PlotBoard::showStudy(bool timeWeight, const StudyRun* run, const QString& note)
{
    auto* p = panel(timeWeight ? "Pareto front" : "Sensitivity");
    p->clearAll();
    if (!timeWeight) p->plot()->xAxis->setLabel(run ? QString::fromStdString(run->axis) : QObject::tr("parameter studied"));
    if (!run) {
        p->setHint(timeWeight ? QObject::tr("Run > Run study (F9) with the time weight ι to see the front here")
                              : QObject::tr("Run > Run study (F9) with a mass or a limit to see its sensitivity here"));
        p->replot();
        return;
    }
    // Only the plans that succeeded are points of the front or the sensitivity (a failed solve has
    // no T and work to speak of); the note says how many did not.
    QVector<double> t, w, x;
    int failed = 0;
    // Which values failed, by how (a user saw "6 of 16 plans failed" and could not tell which), and
    // why, the first of each kind's message ("infeasible at 5, 1e+30" said nothing of the reason,
    // nothing bounding the path speed at 1e30 N m, that the CLI's plan gave).
    std::map<std::string, QStringList> failedBy;
    struct Why {
        QString at, message;  ///< the first value of a kind that said why, and what it said
    };
    std::map<std::string, Why> firstWhy;
    // The plans a Cancel stopped while they ran did not fail ("2 of 13 plans failed: cancelled at 5, 15").
    QStringList cancelled;
    for (const StudyPoint& pt : run->points) {
        if (pt.status == PlanStatus::Cancelled) {
            cancelled << QString::number(pt.parameter, 'g', 6);
            continue;
        }
        if (pt.status != PlanStatus::Optimal && pt.status != PlanStatus::Acceptable) {
            ++failed;
            const std::string status = toString(pt.status);
            failedBy[status] << QString::number(pt.parameter, 'g', 6);
            if (!firstWhy.count(status) && !pt.message.empty() && pt.message != status)
                firstWhy[status] = {QString::number(pt.parameter, 'g', 6), QString::fromStdString(pt.message)};
            continue;
        }
        t << pt.travelTime;
        w << pt.work;
        x << pt.parameter;
    }
    const QString solver = QString::fromStdString(displayName(run->settings.solver));
    if (timeWeight) {
        p->graph(0, QObject::tr("time weight ι swept (%1)").arg(solver), colour(4), false, true);
        p->plot()->graph(0)->setLineStyle(QCPGraph::lsLine);
        p->setData(0, t, w);
        // The front's points by the weight that made each: the read-out names it ("ι = 0.5").
        QStringList weights;
        for (double v : x) weights << QObject::tr("ι = %1").arg(v, 0, 'g', 6);
        p->setPointLabels(0, t, w, weights);
    } else {
        // Each on its own axis, autoscaled: two quantities linear in the parameter fall on the same
        // pixels, and the second hid the first. Solid with small discs, dashed with large hollow
        // squares: both show where they coincide.
        QCPGraph* work = p->graph(0, QObject::tr("work (%1)").arg(solver), colour(3), false, true);
        work->setLineStyle(QCPGraph::lsLine);
        work->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, colour(3), colour(3), 5));
        QCPGraph* time = p->graph(1, QObject::tr("travel time (%1)").arg(solver), colour(0), true, true);
        time->setLineStyle(QCPGraph::lsLine);
        time->setPen(QPen(colour(0), 1.6, Qt::DashLine));
        time->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssSquare, QPen(colour(0), 1.6), Qt::NoBrush, 11));
        p->setData(0, x, w);
        p->setData(1, x, t);
    }
    QStringList notes;
    if (!note.isEmpty()) notes << note;
    if (failed > 0) {
        QStringList how;
        for (auto& [status, values] : failedBy) {
            constexpr int kShown = 6;  // the note is one line over the plot; the study CSV has them all
            if (values.size() > kShown) values = values.mid(0, kShown) << QStringLiteral("...");
            // The value named once: "infeasible at 400 (converged to ...)", where it said "(at 400: ...)"
            // after "at 400" too.
            const auto why = firstWhy.find(status);
            how << QObject::tr("%1 at %2").arg(QString::fromStdString(status), values.join(", ")) +
                       (why == firstWhy.end()  ? QString()
                        : values.size() == 1 ? QObject::tr(" (%1)").arg(why->second.message)
                                             : QObject::tr(" (at %1: %2)").arg(why->second.at, why->second.message));
        }
        notes << QObject::tr("%1 of %2 plans failed (not drawn): %3").arg(failed).arg(run->points.size()).arg(how.join("; "));
    }
    if (!cancelled.isEmpty())
        notes << QObject::tr("%1 cancelled while solving (not drawn): at %2").arg(cancelled.size()).arg(cancelled.join(", "));
    p->setNote(notes.join("; "));
    p->refresh();
}

void PlotBoard::setSpeedUpStale(bool stale)
{
    auto* p = panel("Speed-up");
    // The stale mark beside the measurement's own note (an edit's refresh wiped that one).
    const QString staleNote = QObject::tr("stale: the path or the IK set-up changed since this measurement");
    if (p->plot()->graphCount() > 0)
        p->setNote(!stale ? speedUpNote_ : speedUpNote_.isEmpty() ? staleNote : staleNote + "; " + speedUpNote_);
    p->replot();
}

}  // namespace variplan::gui
