#include "RunController.h"

#include <QCoreApplication>
#include <QEvent>
#include <QMetaObject>
#include <chrono>
#include <stdexcept>

namespace variplan::gui {

namespace {
const QEvent::Type kStartPendingJob = static_cast<QEvent::Type>(QEvent::registerEventType());
}

RunController::RunController(QObject* parent) : QObject(parent)
{
    ikSolver_.keepWorkersAlive();
    drainTimer_.setTimerType(Qt::PreciseTimer);  // a coarse timer may fire 5 % early
    connect(&drainTimer_, &QTimer::timeout, this, [this] {
        if (drainTimer_.interval() != kTickMs) drainTimer_.setInterval(kTickMs);
        drain();
    });
}

RunController::~RunController()
{
    if (cancel_) cancel_->cancel();
    waitForIdle();
}

void RunController::waitForIdle()
{
    startPendingJob();  // a launched job not yet handed over runs too: the caller waits for its end
    runThread_.wait();
    QCoreApplication::sendPostedEvents(this);
}

void RunController::post(int gen, std::function<void()> f)
{
    {
        std::lock_guard lock(postedMutex_);
        posted_.push_back({gen, std::move(f)});
    }
    // By name, without arguments: the event is Qt's alone. A controller deleted before it is
    // delivered takes its posted events with it (QObject's destructor removes them).
    QMetaObject::invokeMethod(this, "runPosted", Qt::QueuedConnection);
}

void RunController::runPosted()
{
    std::vector<Posted> due;
    {
        std::lock_guard lock(postedMutex_);
        due.swap(posted_);
    }
    for (Posted& p : due)
        if (p.generation == generation_) p.f();
}

void RunController::cancel()
{
    if (cancel_) cancel_->cancel();
}

void RunController::supersede()
{
    // A new run supersedes the previous one: cancel it and drop whatever it still sends.
    if (cancel_) cancel_->cancel();
    pendingJob_ = nullptr;  // launched but not started: it never runs (and frees its IK buffer)
    runThread_.wait();  // a cancelled run stops within one iteration
}

std::shared_ptr<IkRun> RunController::takeIkBuffer()
{
    // A buffer only this controller still holds is free: the window has dropped it, no plan
    // run holds it, no queued delivery carries it (the run thread is idle and its job gone).
    for (const auto& b : ikBuffers_)
        if (b.use_count() == 1) return b;
    auto fresh = std::make_shared<IkRun>();
    if (ikBuffers_.size() < 3) ikBuffers_.push_back(fresh);
    return fresh;
}

void RunController::launch(Kind kind, const QString& what, std::function<void(int, const CancelToken&)> body)
{
    supersede();
    const int gen = ++generationCounter_;
    generation_ = gen;
    {
        std::lock_guard lock(feed_.mutex);
        clearIk(feed_.ik);  // keeps its capacity: the next run writes into pages already touched
        feed_.plan.clear();
        feed_.cells.clear();
        feed_.study.clear();
        feed_.generation = gen;
    }
    auto cancel = std::make_shared<CancelToken>();
    cancel_ = cancel;
    running_ = true;
    kind_ = kind;
    drainTimer_.start(kFirstTickMs);
    emit started(kind, what);
    pendingGeneration_ = gen;
    pendingJob_ = [this, gen, cancel, kind, body = std::move(body)] {
        QString error;
        try {
            body(gen, *cancel);
        } catch (const std::exception& e) {
            error = QString::fromUtf8(e.what());
        }
        const bool cancelled = cancel->isCancelled();
        post(gen, [this, kind, cancelled, error] {
            drain();
            running_ = false;
            drainTimer_.stop();
            emit finished(kind, cancelled, error);
        });
    };
    // Posted events run in priority order and a widget's repaint is posted at Qt::LowEventPriority:
    // below it, the job starts after the layout and the paint that `started` asked for.
    QCoreApplication::postEvent(this, new QEvent(kStartPendingJob), Qt::LowEventPriority - 1);
}

bool RunController::event(QEvent* e)
{
    if (e->type() != kStartPendingJob) return QObject::event(e);
    startPendingJob();
    return true;
}

void RunController::startPendingJob()
{
    if (!pendingJob_) return;
    std::function<void()> job = std::move(pendingJob_);
    pendingJob_ = nullptr;
    // A job launched and superseded before its start never runs (its generation is gone, and so
    // would be anything it delivered).
    if (pendingGeneration_ == generation_) runThread_.start(std::move(job));
}

void RunController::clearIk(LiveIkBatch& b)
{
    b.indices.clear();
    b.result = nullptr;
    b.batchSizes.clear();
    b.solved = b.total = 0;
}

void RunController::drain()
{
    // The IK buffers are swapped with a spare that keeps its capacity, so the workers do not
    // regrow them from nothing after every tick (measured: page faults in the solve's callbacks).
    LiveIkBatch& ik = spareIk_;
    clearIk(ik);
    std::vector<PlanProgress> plan;
    std::vector<SpeedUpCell> cells;
    std::vector<StudySample> study;
    {
        std::lock_guard lock(feed_.mutex);
        if (feed_.generation != generation_) return;
        std::swap(ik, feed_.ik);
        std::swap(plan, feed_.plan);
        std::swap(cells, feed_.cells);
        std::swap(study, feed_.study);
    }
    if (!ik.indices.empty()) emit ikPoints(ik);
    if (!plan.empty()) emit planProgress(plan);
    if (!cells.empty()) emit speedUpCells(cells);
    if (!study.empty()) emit studySamples(study);
}

void RunController::startIk(const Project& project)
{
    if (!hasIkPath(project)) {  // reported like any failed run, never a null path
        const std::string why = project.active().title() + " has no IK path to solve";
        launch(Kind::Ik, tr("Solving the IK"), [why](int, const CancelToken&) { throw std::invalid_argument(why); });
        return;
    }
    // Recycled result buffers: a fresh 10^5-point result is ~7 MB of new pages, and on this
    // kind of VM their first-touch faults cost more than the solve (measured: docs/design.md "The window's live runs").
    supersede();
    std::shared_ptr<IkRun> run = takeIkBuffer();
    // The feed is drained every 30 ms, so a large path needs no finer batches than ~1/256 of it:
    // each batch takes two locks on a worker (measured: ~4 % of a 10^5-point solve in 50-point
    // batches). A 1000-point path keeps the project's batches, which the replay shows one by one.
    Project live = project;
    ArmScenario& scenario = *live.active().ikScenario();
    PathIkOptions& t = scenario.trajectory;
    const PathSpec& spec = scenario.pathSpec;
    const std::size_t points = spec.count > 0 ? spec.count : spec.vertices.size();  // a CSV kept as given: unknown here
    t.reportInterval = std::max(t.reportInterval, static_cast<int>(std::min<std::size_t>(points, 1u << 30) / 256));
    launch(Kind::Ik, tr("Solving the IK"), [this, project = std::move(live), run](int gen, const CancelToken& cancel) {
        const int dof = project.active().ikScenario()->arm.dof();
        runIkInto(project, *run, ikSolver_, [this, gen, dof](const ProgressBatch& b) {
            // Worker thread: append the batch's indices to the feed, nothing more.
            std::lock_guard lock(feed_.mutex);
            if (feed_.generation != gen) return;
            LiveIkBatch& f = feed_.ik;
            f.result = b.result;
            f.dof = dof;
            f.solved = b.solved;
            f.total = b.total;
            f.batchSizes.push_back(static_cast<int>(b.indices.size()));
            // Room for every point still to come, once per buffer and run: growing the vectors
            // batch by batch cost more than the copying (measured: +130 % on a 10^5-point solve).
            const std::size_t coming = f.indices.size() + (b.total - b.solved) + b.indices.size();
            if (f.indices.capacity() < coming) f.indices.reserve(coming);
            f.indices.insert(f.indices.end(), b.indices.begin(), b.indices.end());
        }, &cancel);
        post(gen, [this, run = std::shared_ptr<const IkRun>(run)] { drain(); emit ikFinished(run); });
    });
}

PlanProgressCallback RunController::planFeed(int gen)
{
    return [this, gen](const PlanProgress& p) {
        std::lock_guard lock(feed_.mutex);
        if (feed_.generation != gen) return;
        feed_.plan.push_back(p);
        feed_.plan.back().iterate = nullptr;
    };
}

void RunController::startPlan(const Project& project, PlannerKind solver, std::shared_ptr<const IkRun> ik,
                              std::shared_ptr<const Eigen::VectorXd> warmStart)
{
    const QString what = solver == PlannerKind::Ipopt           ? tr("Planning with Ipopt")
                         : solver == PlannerKind::InteriorPoint ? tr("Planning with the interior point")
                                                                : tr("Planning with the augmented Lagrangian");
    launch(Kind::Plan, what, [this, project, solver, ik, warmStart](int gen, const CancelToken& cancel) {
        auto run = std::make_shared<PlanRun>(runPlan(project, solver, ik.get(), planFeed(gen), &cancel, warmStart.get()));
        post(gen, [this, run] { drain(); emit planFinished(run); });
    });
}

void RunController::startCompare(const Project& project, std::shared_ptr<const IkRun> ik)
{
    // Ipopt last: the reference the others are set against when it arrives.
    launch(Kind::Compare, tr("Comparing the planners (AL, interior point, Ipopt)"), [this, project, ik](int gen, const CancelToken& cancel) {
        bool alongPath = false;
        for (PlannerKind solver : {PlannerKind::AugmentedLagrangian, PlannerKind::InteriorPoint, PlannerKind::Ipopt}) {
            if (cancel.isCancelled()) break;
            // The arm timed along its path has one solver in the AL's and the interior point's
            // place (the barrier method): solved once.
            if (solver == PlannerKind::InteriorPoint && alongPath) continue;
            auto run = std::make_shared<PlanRun>(runPlan(project, solver, ik.get(), planFeed(gen), &cancel));
            alongPath = run->alongPath();
            post(gen, [this, run] { drain(); emit planFinished(run); });
        }
    });
}

void RunController::startSpeedUp(const Project& project, int maxThreads, int repeats)
{
    launch(Kind::SpeedUp, tr("Measuring the speed-up"), [this, project, maxThreads, repeats](int gen, const CancelToken& cancel) {
        const ArmScenario* scenario = project.active().ikScenario();
        if (!scenario) throw std::invalid_argument(project.active().title() + " has no IK path: the speed-up is measured on one");
        measureSpeedUpCells(*scenario, maxThreads, repeats, [this, gen](const SpeedUpCell& cell) {
            std::lock_guard lock(feed_.mutex);
            if (feed_.generation == gen) feed_.cells.push_back(cell);
        }, &cancel);
    });
}

void RunController::startStudy(const Project& project, const StudySettings& settings, const QString& parameterName,
                               std::shared_ptr<const IkRun> ik)
{
    const QString what = tr("Running the study of the %1 (%2, %3 plans)")
                             .arg(parameterName, QString::fromStdString(displayName(settings.solver)))
                             .arg(settings.values.size());
    launch(Kind::Study, what, [this, project, ik, settings](int gen, const CancelToken& cancel) {
        StudyOptions o;
        o.solver = settings.solver;
        o.warmStart = settings.warmStart;
        o.cancel = &cancel;
        o.done = [this, gen](int index, const StudyPoint& pt) {
            std::lock_guard lock(feed_.mutex);
            if (feed_.generation == gen) feed_.study.push_back({index, pt});
        };
        runProjectStudy(project, studyParameterFromString(settings.parameter), settings.values, o, ik.get());
    });
}

}  // namespace variplan::gui
