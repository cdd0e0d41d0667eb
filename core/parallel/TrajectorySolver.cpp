#include "parallel/TrajectorySolver.h"

#include <QThread>
#include <atomic>
#include <condition_variable>
#include <thread>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>

namespace variplan {

std::string toString(TrajectoryScheme s)
{
    return s == TrajectoryScheme::Chunked ? "chunked" : "seed-dynamic";
}
std::string toString(WarmStart w)
{
    return w == WarmStart::PreviousPoint ? "previous" : "initial";
}
TrajectoryScheme trajectorySchemeFromString(const std::string& name)
{
    if (name == "chunked") return TrajectoryScheme::Chunked;
    if (name == "seed-dynamic") return TrajectoryScheme::SeedDynamic;
    throw std::invalid_argument("unknown scheme '" + name + "' (chunked, seed-dynamic)");
}
WarmStart warmStartFromString(const std::string& name)
{
    if (name == "previous") return WarmStart::PreviousPoint;
    if (name == "initial") return WarmStart::InitialConfiguration;
    throw std::invalid_argument("unknown warm start '" + name + "' (previous, initial)");
}

void TrajectoryOptions::validate() const
{
    if (threads < 0 || threads > 1024) throw std::invalid_argument("threads must be 0 (auto) .. 1024");
    if (chunkSize < 1) throw std::invalid_argument("trajectory.chunk_size must be >= 1");
}

int TrajectoryOptions::resolvedThreads() const
{
    return threads > 0 ? threads : std::max(1, QThread::idealThreadCount());
}

TrajectorySolver::TrajectorySolver() = default;

namespace {

/// Shared state of one solve: the output slots (each point written by exactly one worker) and the
/// serialised progress reporting.
class SolveRun {
public:
    SolveRun(const SerialArm& arm, const Path& path, const IkSolver& solver,
             const ProgressCallback& progress, const CancelToken* cancel)
        : arm_(arm), path_(path), solver_(solver), progress_(progress), cancel_(cancel)
    {
        result.joints.setConstant(arm.dof(), static_cast<Eigen::Index>(path.size()),
                                  std::numeric_limits<double>::quiet_NaN());
        result.points.resize(path.size());
    }

    bool cancelled() const { return cancel_ && cancel_->isCancelled(); }

    IkResult solvePoint(std::size_t i, const IkWarmStart& start, IkWorkspace& ws) const
    {
        return solver_.solve(arm_, path_.points[i], start, ws);
    }

    void store(std::size_t i, const IkResult& r, int worker)
    {
        result.joints.col(static_cast<Eigen::Index>(i)) = r.q;
        PointRecord& p = result.points[i];
        p.reached = forwardKinematics(arm_, r.q);
        p.error = r.error;
        p.iterations = r.iterations;
        p.status = r.status;
        p.worker = static_cast<std::int16_t>(worker);
    }

    void report(int worker, std::vector<std::uint32_t>& indices)
    {
        const std::size_t done = solved_.fetch_add(indices.size()) + indices.size();
        if (progress_) {
            std::lock_guard lock(progressMutex_);
            progress_(ProgressBatch{done, path_.size(), worker, indices});
        }
        indices.clear();
    }

    const SerialArm& arm() const { return arm_; }
    std::size_t size() const { return path_.size(); }

    TrajectoryResult result;

private:
    const SerialArm& arm_;
    const Path& path_;
    const IkSolver& solver_;
    const ProgressCallback& progress_;
    const CancelToken* cancel_;
    std::atomic<std::size_t> solved_{0};
    std::mutex progressMutex_;
};

}  // namespace

TrajectoryResult TrajectorySolver::solve(const SerialArm& arm, const Path& path,
                                         const IkSolver& solver, const TrajectoryOptions& options,
                                         const ProgressCallback& progress, const CancelToken* cancel)
{
    arm.validate();
    options.validate();
    const auto t0 = std::chrono::steady_clock::now();
    const int threads = options.serial ? 1 : options.resolvedThreads();
    SolveRun run(arm, path, solver, progress, cancel);
    run.result.threads = threads;
    const std::size_t n = path.size();
    const IkWarmStart initial{arm.initialConfiguration, 0.0};
    const bool fromPrevious = options.warmStart == WarmStart::PreviousPoint;

    std::atomic<std::size_t> next{0};
    pool_.setMaxThreadCount(threads);
    // Every worker runs the same body; the serial mode calls it once in this thread.
    auto launch = [&](auto body) {
        if (options.serial) { body(0); return; }
        for (int w = 0; w < threads; ++w) pool_.start([&body, w] { body(w); });
        pool_.waitForDone();  // here, while the tasks' captures are alive
    };

    if (options.scheme == TrajectoryScheme::Chunked) {
        const std::size_t chunk = static_cast<std::size_t>(options.chunkSize);
        const std::size_t chunks = (n + chunk - 1) / chunk;
        // Anchor pass: the first point of each chunk, sequentially, each from the one before. It
        // runs in this thread while the workers walk the chunks whose anchors are ready (a pipeline),
        // so its serial cost overlaps the parallel work.
        std::vector<IkResult> anchors(fromPrevious ? chunks : 0);
        std::size_t anchorsReady = 0;  // guarded by anchorMutex
        std::mutex anchorMutex;
        std::condition_variable anchorReady;
        auto produceAnchors = [&] {
            IkWorkspace ws;
            IkWarmStart start = initial;
            for (std::size_t c = 0; c < anchors.size(); ++c) {
                IkResult r = run.cancelled() ? IkResult{} : run.solvePoint(c * chunk, start, ws);
                start = {r.q, r.gain};
                {
                    std::lock_guard lock(anchorMutex);
                    anchors[c] = std::move(r);
                    anchorsReady = c + 1;
                }
                anchorReady.notify_all();
            }
        };
        auto waitForAnchor = [&](std::size_t c) {
            std::unique_lock lock(anchorMutex);
            anchorReady.wait(lock, [&] { return anchorsReady > c; });
        };
        const std::size_t anchored = chunks;
        if (options.serial) produceAnchors();
        std::thread producer;
        if (!options.serial && fromPrevious) producer = std::thread(produceAnchors);
        launch([&](int w) {
                IkWorkspace ws;
                std::vector<std::uint32_t> done;
                for (std::size_t c; (c = next.fetch_add(1)) < anchored;) {
                    const std::size_t begin = c * chunk, end = std::min(n, begin + chunk);
                    IkWarmStart start = initial;
                    if (fromPrevious) waitForAnchor(c);
                    for (std::size_t i = begin; i < end; ++i) {
                        if (run.cancelled()) break;
                        IkResult r = (fromPrevious && i == begin) ? anchors[c]
                                                                  : run.solvePoint(i, start, ws);
                        if (fromPrevious) start = {r.q, r.gain};
                        run.store(i, r, w);
                        done.push_back(static_cast<std::uint32_t>(i));
                    }
                    if (!done.empty()) run.report(w, done);
                    if (run.cancelled()) break;
                }
        });
        if (producer.joinable()) producer.join();
    } else {
        // Seed 000's scheme: one point at a time; each worker continues from its own last point.
        constexpr std::size_t reportEvery = 32;
        launch([&](int w) {
                IkWorkspace ws;
                std::vector<std::uint32_t> done;
                IkWarmStart start = initial;
                for (std::size_t i; !run.cancelled() && (i = next.fetch_add(1)) < n;) {
                    IkResult r = run.solvePoint(i, start, ws);
                    if (fromPrevious) start = {r.q, r.gain};
                    run.store(i, r, w);
                    done.push_back(static_cast<std::uint32_t>(i));
                    if (done.size() >= reportEvery) run.report(w, done);
                }
                if (!done.empty()) run.report(w, done);
        });
    }
    run.result.cancelled = run.cancelled() && run.result.solvedCount() < n;
    run.result.wallSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return std::move(run.result);
}

}  // namespace variplan
