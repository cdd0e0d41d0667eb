#include "PlotBoard.h"

#include "model/Kinematics.h"

#include <array>
#include <map>
#include <numbers>
#include <qcustomplot.h>

namespace variplan::gui {

namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;

/// The Timing plot's reference lines, after the plan's own profile (graph 0): the h bounds (graph 2,
/// the upper one, has no entry), or along a path the velocity limit curve and TOPP-RA's profile.
constexpr std::array<int, 2> kTimingReferenceGraphs{1, 2};

/// Moves the graphs' legend entries (those that have one) after every other: the reference lines a
/// plan draws (its limits, the h bounds) stay below the solvers' entries a Compare adds after them.
void moveToLegendEnd(QCustomPlot* plot, const std::vector<int>& graphs)
{
    for (const int i : graphs) {
        QCPGraph* g = i < plot->graphCount() ? plot->graph(i) : nullptr;
        if (g && plot->legend->hasItemWithPlottable(g)) {
            g->removeFromLegend();
            g->addToLegend();
        }
    }
}
const QColor kColours[] = {QColor(31, 119, 180), QColor(255, 127, 14), QColor(44, 160, 44), QColor(214, 39, 40),
                           QColor(148, 103, 189), QColor(140, 86, 75), QColor(227, 119, 194), QColor(127, 127, 127)};
QColor colour(int i) { return kColours[i % 8]; }
const double kNaN = std::numeric_limits<double>::quiet_NaN();

/// How the plots' legends name a plan's solver: along the arm's path what timed it (the barrier
/// method, Ipopt or TOPP-RA alone; ProjectRuns.h), else the planner.
QString legendName(const PlanRun& run)
{
    return QString::fromStdString(solverDisplayName(run));
}
}  // namespace

PlotBoard::PlotBoard()
{
    deferredIkReplot_.setSingleShot(true);
    deferredIkReplot_.setTimerType(Qt::PreciseTimer);
    QObject::connect(&deferredIkReplot_, &QTimer::timeout, [this] { replotIk(); });
    add("Error and iterations", "path point", "error [mm]");
    add("Joint angles", "path point", "joint angle [deg]");
    add("Torques", "time [s]", "actuator force / torque [N, N m]");
    add("Power and energy", "time [s]", "power [W]");
    add("Timing", "interval k", "h_k [ms]");
    add("Leg lengths", "time [s]", "leg length [mm]");
    add("Manipulability", "path point", "manipulability");
    add("Convergence", "AL inner iterations", "objective");  // (its inner loop the interior point, the DDP or L-BFGS: the project says)
    add("Speed-up", "workers", "speed-up");
    add("Workers", "worker", "points solved");
    add("Pareto front", "travel time T [s]", "actuator work [J]");
    add("Sensitivity", "mass [kg]", "actuator work [J]");
    panel("Power and energy")->setRightAxisTitle("work ∫|P| dt [J]");  // power is signed, the work counts both directions
    panel("Error and iterations")->setRightAxisTitle("iterations");
    panel("Convergence")->setRightAxisTitle("max violation");
    panel("Convergence")->plot()->yAxis2->setScaleType(QCPAxis::stLogarithmic);
    panel("Convergence")->plot()->yAxis2->setTicker(QSharedPointer<QCPAxisTickerLog>(new QCPAxisTickerLog));
    panel("Speed-up")->setRightAxisTitle("efficiency");
    panel("Speed-up")->setHint(QObject::tr("Run > Measure speed-up (the arm's IK with 1 .. n workers) to see it here"));
    panel("Speed-up")->replot();  // drawn with its hint when first shown
    panel("Sensitivity")->setRightAxisTitle("travel time T [s]");
    // The board's timer is the connection's context: a panel that outlives the board (the window's
    // docks delete theirs after its members; a board made alone leaves them) no longer calls into it.
    QObject::connect(panel("Error and iterations")->plot(), &QCustomPlot::beforeReplot, &deferredIkReplot_, [this] { lastIkReplot_.start(); });
}

PlotBoard::~PlotBoard()
{
    // Panels that no dock took (a board made alone, in a test) are the board's to delete.
    for (widgets::PlotPanel* p : panels_)
        if (!p->parent()) delete p;
}

widgets::PlotPanel* PlotBoard::add(const QString& name, const QString& x, const QString& y)
{
    panels_.push_back(new widgets::PlotPanel(name, x, y));
    return panels_.back();
}

QColor PlotBoard::seriesColour(int i) { return colour(i); }

widgets::PlotPanel* PlotBoard::panel(const QString& name) const
{
    for (auto* p : panels_)
        if (p->title() == name) return p;
    return nullptr;
}

void PlotBoard::beginIk(int points, int dof, int workers)
{
    // Every graph covers the whole path from the start (NaN: not solved yet, drawn as a gap) and
    // a batch writes its points in place; above a few thousand points the graphs hold min/max
    // bins until the run ends (LiveSeries), so a tick costs its batch and the bins, not the path.
    points_ = points;
    pointsSet_ = 0;
    ikStale_ = false;  // a new IK: its points are of the inputs on screen
    workerPoints_ = QVector<double>(std::max(1, workers), 0.0);
    auto* e = panel("Error and iterations");
    e->clearAll();
    // Their axes' titles each time: another robot's plots (the five-bar's joint angles) retitle them.
    e->plot()->xAxis->setLabel("path point");
    e->plot()->yAxis->setLabel("error [mm]");
    e->setRightAxisTitle("iterations");
    e->graph(0, "error [mm]", colour(0), false, true);
    e->graph(1, "iterations", colour(1), true, true);
    auto* j = panel("Joint angles");
    j->clearAll();
    j->plot()->xAxis->setLabel("path point");
    j->plot()->yAxis->setLabel("joint angle [deg]");
    for (int d = 0; d < dof; ++d) j->graph(d, QString("q%1").arg(d + 1), colour(d));
    errorSeries_.resize(2);
    jointSeries_.resize(dof);
    errorSeries_[0].begin(e->plot()->graph(0), points);
    errorSeries_[1].begin(e->plot()->graph(1), points);
    for (int d = 0; d < dof; ++d) jointSeries_[static_cast<std::size_t>(d)].begin(j->plot()->graph(d), points);
    for (QCustomPlot* plot : {e->plot(), j->plot()}) plot->xAxis->setRange(-0.5, std::max(1, points) - 0.5);
    const bool binned = errorSeries_[0].binned();
    const QString note = binned ? QObject::tr("live: min and max of every %1 points").arg(errorSeries_[0].binSize()) : QString();
    e->setNote(note);
    j->setNote(note);
    panel("Workers")->clearAll();
}

void PlotBoard::setIkPoint(int i, const PointRecord& r, const double* jointsRad, int dof)
{
    if (i < 0 || i >= points_) return;
    ++pointsSet_;
    errorSeries_[0].set(i, r.error * 1e3);
    errorSeries_[1].set(i, r.iterations);
    for (int d = 0; d < dof && d < static_cast<int>(jointSeries_.size()); ++d)
        jointSeries_[static_cast<std::size_t>(d)].set(i, jointsRad[d] * kDeg);
    if (r.worker >= workerPoints_.size()) workerPoints_.resize(r.worker + 1);
    if (r.worker >= 0) workerPoints_[r.worker] += 1;
}

void PlotBoard::replotIk()
{
    // At most one replot per kMinReplotGap, counted from the start of the last one (a queued
    // replot runs when the event loop gets to it): a tick that comes early (a late previous
    // replot, timer slack) is folded into one replot at the end of the gap.
    constexpr int kMinReplotGapMs = 30;
    if (lastIkReplot_.isValid() && lastIkReplot_.elapsed() < kMinReplotGapMs) {
        if (!deferredIkReplot_.isActive()) deferredIkReplot_.start(kMinReplotGapMs - static_cast<int>(lastIkReplot_.elapsed()));
        return;
    }
    deferredIkReplot_.stop();
    setIkRanges();
    auto* e = panel("Error and iterations");
    auto* j = panel("Joint angles");
    auto* w = panel("Workers");
    auto* bars = w->plot()->plottableCount() > 0 ? qobject_cast<QCPBars*>(w->plot()->plottable(0)) : nullptr;
    if (!bars) {
        bars = new QCPBars(w->plot()->xAxis, w->plot()->yAxis);
        bars->setName("points per worker");
        bars->setBrush(colour(0));
        bars->setWidth(0.6);
        // Workers are counted: one tick per worker, none between.
        auto ticker = QSharedPointer<QCPAxisTickerFixed>::create();
        ticker->setTickStep(1.0);
        ticker->setScaleStrategy(QCPAxisTickerFixed::ssMultiples);
        w->plot()->xAxis->setTicker(ticker);
        w->plot()->xAxis->setSubTicks(false);
    }
    QVector<double> ws(workerPoints_.size());
    double most = 0.0;
    for (int i = 0; i < ws.size(); ++i) {
        ws[i] = i;
        most = std::max(most, workerPoints_[i]);
    }
    bars->setData(ws, workerPoints_);
    w->plot()->xAxis->setRange(-0.5, std::max<qsizetype>(1, ws.size()) - 0.5);
    w->plot()->yAxis->setRange(0.0, std::max(1.0, 1.15 * most));  // room for the legend above the bars
    w->replot();
    for (auto* p : {e, j}) p->replot();
}

void PlotBoard::setIkRanges()
{
    // Axis ranges from the running extremes (a rescale would scan every point on every tick).
    auto* e = panel("Error and iterations");
    e->plot()->yAxis->setRange(0.0, std::max(1e-9, 1.1 * std::max(0.0, errorSeries_[0].maximum())));
    e->plot()->yAxis2->setRange(0.0, std::max(1.0, 1.1 * std::max(0.0, errorSeries_[1].maximum())));
    auto* j = panel("Joint angles");
    double qMin = std::numeric_limits<double>::infinity(), qMax = -qMin;
    for (const auto& series : jointSeries_) {
        qMin = std::min(qMin, series.minimum());
        qMax = std::max(qMax, series.maximum());
    }
    if (qMin <= qMax) j->plot()->yAxis->setRange(qMin - 5.0, qMax + 5.0);
}

void PlotBoard::addIkBatch(const LiveIkBatch& b)
{
    for (std::size_t k = 0; k < b.indices.size(); ++k)
        setIkPoint(b.indices[k], b.record(k), b.joints(k), b.dof);
    replotIk();
}

void PlotBoard::showIk(const IkRun& run, const SerialArm& arm, bool cancelled, bool pointsAlreadyDrawn)
{
    const PathIkResult& r = run.result;
    const int n = static_cast<int>(r.size());
    const int dof = arm.dof();
    // After a live run the batches have counted every point already; otherwise (a re-solve while
    // dragging) count them now.
    if (!pointsAlreadyDrawn || points_ != n || pointsSet_ != static_cast<int>(r.solvedCount())) {
        beginIk(n, dof, r.threads);
        for (int i = 0; i < n; ++i)
            if (r.points[static_cast<std::size_t>(i)].status != IkStatus::NotSolved)
                setIkPoint(i, r.points[static_cast<std::size_t>(i)], r.joints.col(i).data(), dof);
    }
    // Binned live graphs show every point from now on, for zooming in.
    for (auto& series : errorSeries_) series.finish();
    for (auto& series : jointSeries_) series.finish();
    // The legend off the data of these ranges (placed before them, it went by the last plot's: over
    // the data after a switch of robot).
    setIkRanges();
    for (const char* name : {"Error and iterations", "Joint angles"}) panel(name)->placeLegendOffData();
    replotIk();
    // Manipulability along the path, from the solved joints.
    auto* mp = panel("Manipulability");
    mp->clearAll();
    mp->plot()->xAxis->setLabel("path point");
    mp->plot()->yAxis->setLabel("manipulability sqrt(det J J^T) [m²]");
    manipulabilitySeries_.begin(mp->graph(0, "manipulability", colour(2)), n);
    for (int i = 0; i < n; ++i)
        if (r.points[static_cast<std::size_t>(i)].status != IkStatus::NotSolved)
            manipulabilitySeries_.set(i, manipulability(arm, r.joints.col(i)));
    manipulabilitySeries_.finish();
    mp->refresh();
    ikNote_ = cancelled ? QObject::tr("partial: cancelled at %1 of %2 points").arg(r.solvedCount()).arg(n) : QString();
    ikStale_ = false;
    noteIkPanels();
    // Throughput per worker in the legend.
    auto* w = panel("Workers");
    if (w->plot()->plottableCount() > 0)
        w->plot()->plottable(0)->setName(QObject::tr("points per worker (%1 points in %2 ms)").arg(r.solvedCount()).arg(r.wallSeconds * 1e3, 0, 'f', 2));
}

void PlotBoard::beginPlan(bool keepOtherSolver)
{
    if (!keepOtherSolver) {
        for (Convergence* c : {&al_, &ipopt_, &interiorPoint_}) c->clear();
        alLevels_.clear();
        alLevel_ = -1;
    }
    auto* c = panel("Convergence");
    c->clearAll();
    convergenceLive_ = true;  // a new solve's: the shown plan's note is not of it
    c->graph(0, "AL objective", colour(0));
    c->graph(1, "Ipopt objective", colour(1));
    c->graph(2, "AL violation", colour(0).lighter(140), true);
    c->graph(3, "Ipopt violation", colour(1).lighter(140), true);
    c->graph(4, "interior-point objective", colour(2));
    c->graph(5, "interior-point violation", colour(2).lighter(140), true);
    c->plot()->graph(2)->setPen(QPen(colour(0), 1.2, Qt::DashLine));
    c->plot()->graph(3)->setPen(QPen(colour(1), 1.2, Qt::DashLine));
    c->plot()->graph(5)->setPen(QPen(colour(2), 1.2, Qt::DashLine));
    // The interior points' ~30-400 iterations (Ipopt's and VariPlan's) on an axis of their own (top),
    // not squeezed against ~1000 AL inner ones.
    for (int g : {1, 3, 4, 5}) c->plot()->graph(g)->setKeyAxis(c->plot()->xAxis2);
    c->plot()->xAxis2->setLabel("interior-point iterations (Ipopt, VariPlan's)");
    // Iterations are counted: whole-number ticks (an axis of 0 .. 10 read 2.5, 7.5).
    for (QCPAxis* axis : {c->plot()->xAxis, c->plot()->xAxis2}) {
        auto counted = QSharedPointer<QCPAxisTickerFixed>::create();
        counted->setTickStep(1.0);
        counted->setScaleStrategy(QCPAxisTickerFixed::ssMultiples);
        axis->setTicker(counted);
    }
    showConvergenceAxes();
    drawLevelMarks();
}

void PlotBoard::overlayPlan(const PlanRun& other, RobotWorkbench& robot, Qt::PenStyle style)
{
    // The other solver's forces, power, work and timing over the plots of the plan drawn last, in
    // its own line style (Compare: Ipopt dashed, the interior point dash-dotted) and its own h_k
    // marker (Ipopt's diamonds, any other style's triangles).
    const auto& s = other.samples;
    if (s.empty()) return;
    // A solve that did not succeed is named so (a cancelled Ipopt's partial plan read as its result).
    const QString solver = other.result.usable() ? legendName(other)
                                                 : QString("%1, %2").arg(legendName(other), QString::fromStdString(toString(other.result.status)));
    const int dof = static_cast<int>(s.front().tau.size());
    QVector<double> t, k, h, power, work;
    std::vector<QVector<double>> tau(static_cast<std::size_t>(dof));
    for (std::size_t i = 0; i < s.size(); ++i) {
        t << s[i].t;
        power << s[i].power;
        work << s[i].work;
        for (int d = 0; d < dof; ++d) tau[static_cast<std::size_t>(d)] << s[i].tau[d];
        if (i + 1 < s.size()) { k << static_cast<double>(i); h << s[i].h * 1e3; }
    }
    auto dashed = [style](QCPGraph* g, const QColor& c) { g->setPen(QPen(c, 1.6, style)); };
    auto* tp = panel("Torques");
    // Past three forces (the hexapod's six) the overlay has one legend entry, its line style: the
    // colours are the plan's entries' (19 entries over a Compare did not fit a dock).
    const bool oneEntry = dof > 3;
    for (int d = 0; d < dof; ++d) {
        const int gi = tp->plot()->graphCount();
        const QString name = oneEntry ? QString("%1%2..%1%3 (%4)").arg(robot.forceSymbol()).arg(1).arg(dof).arg(solver)
                                      : QString("%1%2 (%3)").arg(robot.forceSymbol()).arg(d + 1).arg(solver);
        QCPGraph* g = tp->graph(gi, name, colour(d));
        dashed(g, colour(d).darker(130));
        if (oneEntry && d > 0) g->removeFromLegend();
        tp->setData(gi, t, tau[static_cast<std::size_t>(d)]);
    }
    // The same robot's limits hold for the whole of the longer motion.
    if (!t.isEmpty() && t.back() > forceLimitEnd_) {
        forceLimitEnd_ = t.back();
        for (int limit : forceLimitGraphs_) {
            QCPGraph* g = limit < tp->plot()->graphCount() ? tp->plot()->graph(limit) : nullptr;
            if (!g || g->data()->isEmpty()) continue;
            const double v = g->data()->begin()->value;
            tp->setData(limit, {0.0, forceLimitEnd_}, {v, v});
        }
    }
    auto* pe = panel("Power and energy");
    int gi = pe->plot()->graphCount();
    dashed(pe->graph(gi, QString("power (%1)").arg(solver), colour(0)), colour(0).darker(130));
    pe->setData(gi, t, power);
    gi = pe->plot()->graphCount();
    dashed(pe->graph(gi, QString("work ∫|P| dt (%1): %2 J").arg(solver).arg(other.work, 0, 'f', 2), colour(3), true), colour(3).darker(130));
    pe->setData(gi, t, work);
    auto* hp = panel("Timing");
    gi = hp->plot()->graphCount();
    if (other.alongPath()) {
        QVector<double> sx, speed;
        for (int i = 0; i < other.pathTiming->grid->knots(); ++i) {
            sx << other.pathTiming->grid->joints.s[i] * 1e3;
            speed << std::sqrt(std::max(other.result.z[i], 0.0)) * 1e3;
        }
        dashed(hp->graph(gi, QString("ṡ (%1), T = %2 s").arg(solver).arg(other.travelTime, 0, 'f', 4), colour(1)), colour(1));
        hp->setData(gi, sx, speed);
    } else {
        auto* g = hp->graph(gi, QString("h_k (%1), T = %2 s").arg(solver).arg(other.travelTime, 0, 'f', 4), colour(1), false, true);
        // Outlines, unfilled: where the plans agree every marker shows (white-filled ones hid the
        // plan's own under them, a Compare's AL markers were nowhere to be seen).
        g->setScatterStyle(style != Qt::DashLine ? QCPScatterStyle(QCPScatterStyle::ssTriangle, QPen(colour(4), 1.2), Qt::NoBrush, 9)
                                                : QCPScatterStyle(QCPScatterStyle::ssDiamond, QPen(colour(1), 1.2), Qt::NoBrush, 9));
        hp->setData(gi, k, h);
    }
    // After a Compare the legend read "h_k (interior point), h bounds, h_k (Ipopt)".
    moveToLegendEnd(tp->plot(), forceLimitGraphs_);
    moveToLegendEnd(hp->plot(), {kTimingReferenceGraphs.begin(), kTimingReferenceGraphs.end()});
    for (const char* name : {"Torques", "Power and energy", "Timing"}) panel(name)->refresh();
}

void PlotBoard::drawLevelMarks()
{
    // One dotted vertical line per continuation level, labelled at the top: the objective and the
    // violation jump there (the same trajectory on more intervals), which is not the solver
    // diverging. clearAll() removes the items; this redraws every mark.
    QCustomPlot* plot = panel("Convergence")->plot();
    for (int i = plot->itemCount() - 1; i >= 0; --i)
        if (plot->item(i)->property("levelMark").toBool()) plot->removeItem(i);
    for (const LevelMark& m : alLevels_) {
        auto* line = new QCPItemStraightLine(plot);
        line->setProperty("levelMark", true);
        line->point1->setCoords(m.x, 0);
        line->point2->setCoords(m.x, 1);
        line->setPen(QPen(QColor(110, 110, 110), 1, Qt::DotLine));
        line->setSelectable(false);
        auto* text = new QCPItemText(plot);
        text->setProperty("levelMark", true);
        text->position->setTypeX(QCPItemPosition::ptPlotCoords);
        text->position->setTypeY(QCPItemPosition::ptAxisRectRatio);
        text->position->setCoords(m.x, 0.0);
        text->setPositionAlignment(Qt::AlignLeft | Qt::AlignTop);
        text->setPadding(QMargins(3, 2, 3, 2));
        text->setText(m.label);
        text->setFont(QFont("DejaVu Sans", 8));
        text->setColor(QColor(80, 80, 80));
        text->setBrush(QColor(255, 255, 255, 210));  // legible over the curves
        text->setSelectable(false);
    }
}

void PlotBoard::showConvergence(const std::vector<const PlanRun*>& runs)
{
    // The plans' own records, as their live reports drew them.
    beginPlan(false);
    std::vector<PlanProgress> reports;
    for (const PlanRun* run : runs) {
        if (!run) continue;
        for (const ConvergenceRecord& c : run->result.convergence) {
            PlanProgress r;
            r.solver = static_cast<PlanProgress::Solver>(c.solver);
            r.inner = c.inner;
            r.objective = c.objective;
            r.equalityViolation = c.equalityViolation;
            r.inequalityViolation = c.inequalityViolation;
            r.coarseIntervals = c.coarseIntervals;
            reports.push_back(r);
        }
    }
    if (!reports.empty()) addPlanProgress(reports);
    showConvergenceAxes();
    convergenceLive_ = false;  // the plans' own convergence: their note goes on it
}

void PlotBoard::addPlanProgress(const std::vector<PlanProgress>& reports)
{
    bool newLevel = false;
    for (const PlanProgress& r : reports) {
        const double v = std::max({r.equalityViolation, r.inequalityViolation, 1e-16});
        if (r.solver == PlanProgress::Solver::Ipopt) {
            ipopt_.add(r.inner, r.objective, v);
        } else if (r.solver == PlanProgress::Solver::InteriorPoint) {
            interiorPoint_.add(r.inner, r.objective, v);
        } else {
            al_.add(r.inner, r.objective, v);
            // A solve without continuation reports level 0 throughout: no marks.
            if (r.coarseIntervals != alLevel_ && (alLevel_ >= 0 || r.coarseIntervals > 0)) {
                // At the previous level's last report (its end), or at 0 for the first level.
                const double at = al_.x.size() >= 2 ? al_.x[al_.x.size() - 2] : 0.0;
                const QString label = r.coarseIntervals > 0 ? QObject::tr("N = %1").arg(r.coarseIntervals) : QObject::tr("finest level");
                alLevels_.push_back({at, label});
                newLevel = true;
            }
            alLevel_ = r.coarseIntervals;
        }
    }
    if (newLevel) drawLevelMarks();
    auto* c = panel("Convergence");
    // Graphs as beginPlan lays them out: objectives 0, 1, 4; violations 2, 3, 5.
    c->setData(0, al_.x, al_.objective);
    c->setData(1, ipopt_.x, ipopt_.objective);
    c->setData(2, al_.x, al_.violation);
    c->setData(3, ipopt_.x, ipopt_.violation);
    c->setData(4, interiorPoint_.x, interiorPoint_.objective);
    c->setData(5, interiorPoint_.x, interiorPoint_.violation);
    showConvergenceAxes();
    c->refresh();
}

void PlotBoard::showConvergenceAxes()
{
    // An axis shows where its solvers have drawn: an interior point's plan alone had an empty
    // "AL inner iterations" axis of 0 .. 1 under it, an AL plan alone an empty one on top. Before
    // any report (a run starting, a plan without records) both.
    const bool inner = !al_.x.isEmpty(), outer = !ipopt_.x.isEmpty() || !interiorPoint_.x.isEmpty();
    QCustomPlot* plot = panel("Convergence")->plot();
    plot->xAxis->setVisible(inner || !outer);
    plot->xAxis2->setVisible(outer || !inner);
    // The top axis names the interior points drawn on it (VariPlan's alone read "(Ipopt, VariPlan's)").
    const bool ipopt = !ipopt_.x.isEmpty(), ours = !interiorPoint_.x.isEmpty();
    plot->xAxis2->setLabel(ipopt && !ours   ? QObject::tr("Ipopt iterations")
                           : ours && !ipopt ? QObject::tr("interior-point iterations (VariPlan's)")
                                            : QObject::tr("interior-point iterations (Ipopt, VariPlan's)"));
}

void PlotBoard::showPlan(const PlanRun& run, const Project& project, RobotWorkbench& robot)
{
    const auto& s = run.samples;
    const int dof = static_cast<int>(s.front().tau.size());
    QVector<double> t, k, h, power, work;
    std::vector<QVector<double>> tau(static_cast<std::size_t>(dof));
    for (std::size_t i = 0; i < s.size(); ++i) {
        t << s[i].t;
        power << s[i].power;
        work << s[i].work;
        for (int d = 0; d < dof; ++d) tau[static_cast<std::size_t>(d)] << s[i].tau[d];
        if (i + 1 < s.size()) { k << static_cast<double>(i); h << s[i].h * 1e3; }
    }
    const QString solver = legendName(run);
    auto* tp = panel("Torques");
    tp->clearAll();
    Eigen::VectorXd lo, hi;
    if (run.alongPath()) {
        lo = run.pathTiming->grid->limits.torqueLower;
        hi = run.pathTiming->grid->limits.torqueUpper;
    } else {
        run.problem->robot().forceLimits(lo, hi);
    }
    for (int d = 0; d < dof; ++d) {
        tp->graph(d, QString("%1%2 (%3)").arg(robot.forceSymbol()).arg(d + 1).arg(solver), colour(d));
        tp->setData(d, t, tau[static_cast<std::size_t>(d)]);
    }
    // The limits as flat lines across the motion: one pair for every actuator when they share
    // their limits (the hexapod's six legs), else a pair each; the lower one out of the legend but
    // named for the read-out.
    const double tEnd = t.isEmpty() ? 1.0 : t.back();
    const bool shared = (lo.array() == lo[0]).all() && (hi.array() == hi[0]).all();
    forceLimitGraphs_.clear();
    forceLimitEnd_ = tEnd;
    for (int d = 0; d < (shared ? 1 : dof); ++d)
        for (int side = 0; side < 2; ++side) {
            const int gi = dof + 2 * d + side;
            const QString name = shared ? QObject::tr("limits (every %1)").arg(robot.forceSymbol()) : QObject::tr("limit %1").arg(d + 1);
            const QColor c = shared ? QColor(120, 120, 120) : colour(d);
            auto* g = tp->graph(gi, side == 0 ? name : name + QObject::tr(" (lower)"), c.lighter(150));
            g->setPen(QPen(c, 1, Qt::DashLine));
            const double v = side == 0 ? hi[d] : lo[d];
            tp->setData(gi, {0.0, tEnd}, {v, v});
            forceLimitGraphs_.push_back(gi);
            if (side == 1) g->removeFromLegend();
        }
    tp->plot()->yAxis->setLabel(robot.forceAxis());
    auto* pe = panel("Power and energy");
    pe->clearAll();
    pe->graph(0, QString("power (%1)").arg(solver), colour(0));
    pe->graph(1, QString("work ∫|P| dt (%1): %2 J").arg(solver).arg(run.work, 0, 'f', 2), colour(3), true);
    pe->setData(0, t, power);
    pe->setData(1, t, work);
    auto* hp = panel("Timing");
    hp->clearAll();
    QVector<double> speed, fastest;  // along the path: s-dot and TOPP-RA's, mm/s
    if (run.alongPath()) {
        // Along the path: the path speed s-dot over the path length, under the maximum velocity
        // curve (the fastest each point's own limits allow) and TOPP-RA's time-optimal profile.
        const PathTiming& pt = *run.pathTiming;
        QVector<double> sx, mvc;
        for (int i = 0; i < pt.grid->knots(); ++i) {
            sx << pt.grid->joints.s[i] * 1e3;
            speed << std::sqrt(std::max(run.result.z[i], 0.0)) * 1e3;
            const double m = pt.timeOptimal.maximumVelocity.size() > i ? pt.timeOptimal.maximumVelocity[i] : kNaN;
            mvc << (std::isfinite(m) ? std::sqrt(m) * 1e3 : kNaN);
            fastest << (pt.timeOptimal.feasible ? std::sqrt(std::max(pt.timeOptimal.b[i], 0.0)) * 1e3 : kNaN);
        }
        hp->plot()->xAxis->setLabel("path length s [mm]");
        hp->plot()->yAxis->setLabel("path speed ṡ [mm/s]");
        hp->graph(0, QString("ṡ (%1), T = %2 s").arg(solver).arg(run.travelTime, 0, 'f', 4), colour(2));
        hp->setData(0, sx, speed);
        hp->graph(1, "velocity limit curve", Qt::gray)->setPen(QPen(Qt::gray, 1, Qt::DashLine));
        hp->setData(1, sx, mvc);
        hp->graph(2, "time-optimal (TOPP-RA)", colour(0).lighter(140))->setPen(QPen(colour(0).lighter(140), 1, Qt::DotLine));
        hp->setData(2, sx, fastest);
    } else {
        hp->plot()->xAxis->setLabel("interval k");
        hp->plot()->yAxis->setLabel("h_k [ms]");
        // A filled disc under the outlines a Compare draws over it (a 3-pixel square was hidden).
        QCPGraph* steps = hp->graph(0, QString("h_k (%1), T = %2 s").arg(solver).arg(run.travelTime, 0, 'f', 4), colour(2), false, true);
        steps->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, colour(2), colour(2), 6));
        steps->setAntialiasedScatters(true);  // N + 1 discs, not 10^5
        hp->setData(0, k, h);
        const double hMin = run.problem->settings().hMin * 1e3, hMax = run.problem->settings().hMax * 1e3;
        hp->graph(1, "h bounds", Qt::gray)->setPen(QPen(Qt::gray, 1, Qt::DashLine));
        hp->setData(1, {0.0, double(k.size() - 1)}, {hMin, hMin});
        hp->graph(2, "", Qt::gray)->setPen(QPen(Qt::gray, 1, Qt::DashLine));
        hp->plot()->graph(2)->removeFromLegend();
        hp->setData(2, {0.0, double(k.size() - 1)}, {hMax, hMax});
    }
    for (const char* name : {"Torques", "Power and energy", "Timing"}) panel(name)->refresh();
    robot.plotPlan(*this, run, project, solver);
    planPanels_ = QStringList{"Torques", "Power and energy", "Timing", "Convergence"} + robot.planPlots();
    // What the plan is, on every plot it drew (the robot's own and the convergence too), kept beside
    // the stale mark (which the window sets right after: it used to wipe this one).
    planNote_ = planStatusNote(run.result.status);
    planStale_ = false;
    convergenceLive_ = false;
    notePlanPanels();
    if (run.alongPath()) {
        // The velocity limit curve shoots up where a joint barely moves (a drawn square: ~45 m/s):
        // the axis follows the profiles, not it.
        double top = 0.0;
        for (const double v : speed) top = std::max(top, v);
        for (const double v : fastest) if (std::isfinite(v)) top = std::max(top, v);
        auto* tp2 = panel("Timing");
        if (top > 0) tp2->plot()->yAxis->setRange(0.0, 1.3 * top);
        tp2->replot();
    }
}

QString PlotBoard::planStatusNote(PlanStatus status)
{
    switch (status) {
    case PlanStatus::Optimal:
    case PlanStatus::Acceptable: return {};
    case PlanStatus::Cancelled: return QObject::tr("partial: cancelled (last iterate)");
    case PlanStatus::MaxIterations: return QObject::tr("not converged: iteration limit (last iterate)");
    case PlanStatus::Infeasible: return QObject::tr("infeasible (last iterate)");
    case PlanStatus::Failed: return QObject::tr("failed (last iterate)");
    }
    return {};
}

void PlotBoard::notePlanPanels()
{
    // Every plot the plan drew (its forces, power, timing, convergence and the robot's own).
    const QString stale = planStale_ ? QObject::tr("stale: the set-up changed since this plan") : QString();
    QStringList notes;
    if (!stale.isEmpty()) notes << stale;
    if (!planNote_.isEmpty()) notes << planNote_;
    for (const QString& name : planPanels_) {
        auto* p = panel(name);
        if (p->plot()->graphCount() > 0) p->setNote(convergenceLive_ && name == "Convergence" ? stale : notes.join("; "));
        p->replot();
    }
}

void PlotBoard::setIkStale(bool stale)
{
    if (stale == ikStale_) return;
    ikStale_ = stale;
    noteIkPanels();
}

void PlotBoard::noteIkPanels()
{
    QStringList notes;
    if (ikStale_) notes << QObject::tr("stale: the set-up changed since this IK (solved again once it can run)");
    if (!ikNote_.isEmpty()) notes << ikNote_;
    for (const char* name : {"Error and iterations", "Joint angles", "Workers", "Manipulability"}) {
        if (planPanels_.contains(name)) continue;  // a parallel machine's manipulability is its plan's
        // An empty plot (after a switch of robot, the IK not drawn again) says nothing of an IK.
        panel(name)->setNote(panel(name)->hasData() ? notes.join("; ") : QString());
        panel(name)->replot();
    }
}

void PlotBoard::setPlanStale(bool stale)
{
    planStale_ = stale;
    notePlanPanels();
}

void PlotBoard::clearResults(const QStringList& robotPlanPlots, bool ikPath, const QString& forceAxis)
{
    // A robot switched to: nothing of another robot stays; its own results are drawn after this.
    planPanels_ = QStringList{"Torques", "Power and energy", "Timing", "Convergence"} + robotPlanPlots;
    planNote_.clear();
    planStale_ = false;
    ikNote_.clear();  // the IK's panels are emptied below: no note of another IK's stays for them
    ikStale_ = false;
    convergenceLive_ = false;
    forceLimitGraphs_.clear();
    const QStringList ikPanels{"Error and iterations", "Joint angles", "Manipulability", "Workers"};
    for (widgets::PlotPanel* p : panels_) {
        const QString name = p->title();
        // A plot that is the robot's own or that it leaves empty says no quantity of another
        // robot's (the arm's "manipulability ... over path point" stayed on the PKM's margin plot);
        // what it shows next sets its axes.
        if (robotPlanPlots.contains(name) || (ikPanels.contains(name) && !ikPath)) {
            p->plot()->xAxis->setLabel(QString());
            p->plot()->yAxis->setLabel(QString());
        }
        if (planPanels_.contains(name)) {
            p->clearAll();
            p->setHint(QObject::tr("Plan (F6) to see this robot's plan here"));
        } else if (ikPanels.contains(name)) {
            p->clearAll();
            if (ikPath) p->setHint(QObject::tr("Solve the IK (F5) to see it here"));
        } else {
            continue;
        }
        p->replot();
    }
    panel("Torques")->plot()->yAxis->setLabel(forceAxis);  // not the last robot's "slider force [N]"
    for (Convergence* c : {&al_, &ipopt_, &interiorPoint_}) c->clear();
    alLevels_.clear();
    alLevel_ = -1;
    points_ = 0;
    jointSeries_.clear();
}

}  // namespace variplan::gui
