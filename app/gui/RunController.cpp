#include "RunController.h"

#include "parallel/TrajectorySolver.h"

#include <QCoreApplication>
#include <QMetaObject>
#include <QPointer>
#include <chrono>

namespace variplan::gui {

RunController::RunController(QObject* parent) : QObject(parent)
{
    drainTimer_.setInterval(30);
    connect(&drainTimer_, &QTimer::timeout, this, &RunController::drain);
}

RunController::~RunController()
{
    if (cancel_) cancel_->cancel();
    waitForIdle();
}

void RunController::waitForIdle()
{
    for (std::thread& t : threads_)
        if (t.joinable()) t.join();
    threads_.clear();
    QCoreApplication::sendPostedEvents(this);
}

void RunController::post(int gen, std::function<void()> f)
{
    QPointer<RunController> self(this);
    QMetaObject::invokeMethod(this, [self, gen, f = std::move(f)] {
        if (self && gen == self->generation_) f();
    }, Qt::QueuedConnection);
}

void RunController::cancel()
{
    if (cancel_) cancel_->cancel();
}

void RunController::launch(Kind kind, const QString& what, std::function<void(int, const CancelToken&)> body)
{
    // A new run supersedes the previous one: cancel it and drop whatever it still sends.
    if (cancel_) cancel_->cancel();
    for (auto it = threads_.begin(); it != threads_.end();) {  // reap the threads that have ended
        it->join();  // cancelled runs stop within one iteration
        it = threads_.erase(it);
    }
    const int gen = ++generationCounter_;
    generation_ = gen;
    {
        std::lock_guard lock(feed_.mutex);
        feed_.ik = {};
        feed_.plan.clear();
        feed_.cells.clear();
        feed_.study.clear();
        feed_.generation = gen;
    }
    auto cancel = std::make_shared<CancelToken>();
    cancel_ = cancel;
    running_ = true;
    kind_ = kind;
    drainTimer_.start();
    emit started(kind, what);
    threads_.emplace_back([this, gen, cancel, kind, body = std::move(body)] {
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
    });
}

void RunController::drain()
{
    LiveIkBatch ik;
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
    launch(Kind::Ik, tr("Solving the IK"), [this, project](int gen, const CancelToken& cancel) {
        const int dof = project.arm.arm.dof();
        auto run = std::make_shared<IkRun>(runIk(project, [this, gen, dof](const ProgressBatch& b) {
            // Worker thread: copy the batch's records into the feed, nothing more.
            std::lock_guard lock(feed_.mutex);
            if (feed_.generation != gen) return;
            LiveIkBatch& f = feed_.ik;
            f.dof = dof;
            f.solved = b.solved;
            f.total = b.total;
            for (std::size_t j = 0; j < b.indices.size(); ++j) {
                f.indices.push_back(static_cast<int>(b.indices[j]));
                f.records.push_back(b.record(j));
                const auto q = b.joints(j);
                f.joints.insert(f.joints.end(), q.data(), q.data() + dof);
            }
        }, &cancel));
        post(gen, [this, run] { drain(); emit ikFinished(run); });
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

void RunController::startPlan(const Project& project, PlannerKind solver, std::shared_ptr<const IkRun> ik)
{
    const QString what = solver == PlannerKind::Ipopt ? tr("Planning with Ipopt") : tr("Planning with the augmented Lagrangian");
    launch(Kind::Plan, what, [this, project, solver, ik](int gen, const CancelToken& cancel) {
        auto run = std::make_shared<PlanRun>(runPlan(project, solver, ik.get(), planFeed(gen), &cancel));
        post(gen, [this, run] { drain(); emit planFinished(run); });
    });
}

void RunController::startCompare(const Project& project, std::shared_ptr<const IkRun> ik)
{
    launch(Kind::Compare, tr("Comparing the augmented Lagrangian with Ipopt"), [this, project, ik](int gen, const CancelToken& cancel) {
        for (PlannerKind solver : {PlannerKind::AugmentedLagrangian, PlannerKind::Ipopt}) {
            if (cancel.isCancelled()) break;
            auto run = std::make_shared<PlanRun>(runPlan(project, solver, ik.get(), planFeed(gen), &cancel));
            post(gen, [this, run] { drain(); emit planFinished(run); });
        }
    });
}

void RunController::startSpeedUp(const Project& project, int maxThreads, int repeats)
{
    launch(Kind::SpeedUp, tr("Measuring the speed-up"), [this, project, maxThreads, repeats](int gen, const CancelToken& cancel) {
        const Scenario& s = project.arm;
        const Path path = s.buildPath();
        const auto solver = s.makeSolver();
        TrajectorySolver trajectory;
        TrajectoryResult result;
        // Cell by cell, so the plot fills as it goes and Cancel stops between solves (and inside one).
        for (int threads = 0; threads <= maxThreads && !cancel.isCancelled(); ++threads)
            for (int r = 0; r < repeats && !cancel.isCancelled(); ++r) {
                TrajectoryOptions o = s.resolvedTrajectory();
                o.serial = threads == 0;
                o.threads = std::max(1, threads);
                trajectory.solveInto(s.arm, path, *solver, o, result, {}, &cancel);
                if (result.cancelled) break;
                std::lock_guard lock(feed_.mutex);
                if (feed_.generation == gen) feed_.cells.push_back({threads, r, result.wallSeconds});
            }
    });
}

void RunController::startStudy(const Project& project, std::shared_ptr<const IkRun> ik)
{
    launch(Kind::Study, tr("Running the time-weight and mass studies (Ipopt)"), [this, project, ik](int gen, const CancelToken& cancel) {
        auto record = [&](const QString& study, double parameter, const PlanRun& run) {
            std::lock_guard lock(feed_.mutex);
            if (feed_.generation == gen)
                feed_.study.push_back({study, parameter, run.travelTime, run.work, run.cost,
                                       QString::fromStdString(toString(run.result.status))});
        };
        for (double iota : {0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0}) {
            if (cancel.isCancelled()) return;
            Project p = project;
            if (p.robot == ProjectRobot::Pkm) p.pkm.settings.weights.iota = iota;
            else p.armPlanning.iota = iota;
            record("iota", iota, runPlan(p, PlannerKind::Ipopt, ik.get(), {}, &cancel));
        }
        for (double mass : {0.0, 5.0, 10.0, 20.0, 30.0, 40.0}) {
            if (cancel.isCancelled()) return;
            Project p = project;
            if (p.robot == ProjectRobot::Pkm) p.pkm.pkm.endEffectorMass = std::max(1.0, mass);
            else p.arm.arm.payloadMass = mass / 10.0;  // the arm's payload range: 0 .. 4 kg
            const double shown = p.robot == ProjectRobot::Pkm ? p.pkm.pkm.endEffectorMass : p.arm.arm.payloadMass;
            record("mass", shown, runPlan(p, PlannerKind::Ipopt, ik.get(), {}, &cancel));
        }
    });
}

}  // namespace variplan::gui
