#include "parallel/PathIkSolver.h"

#include <QThread>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>

#include "parallel/ThreadSanitizer.h"
#include <stdexcept>

namespace variplan {

std::string toString(WorkSharing s)
{
    return s == WorkSharing::Chunked ? "chunked" : "point-by-point";
}
std::string toString(WarmStart w)
{
    return w == WarmStart::PreviousPoint ? "previous" : "initial";
}
WorkSharing trajectorySchemeFromString(const std::string& name)
{
    if (name == "chunked") return WorkSharing::Chunked;
    if (name == "point-by-point" || name == "seed-dynamic") return WorkSharing::PointByPoint;  // "seed-dynamic": its former name
    throw std::invalid_argument("unknown scheme '" + name + "' (chunked, point-by-point)");
}
WarmStart warmStartFromString(const std::string& name)
{
    if (name == "previous") return WarmStart::PreviousPoint;
    if (name == "initial") return WarmStart::InitialConfiguration;
    throw std::invalid_argument("unknown warm start '" + name + "' (previous, initial)");
}

void PathIkOptions::validate() const
{
    if (threads < 0 || threads > 1024) throw std::invalid_argument("trajectory.threads must be 0 (auto) .. 1024");
    if (chunkSize < 1) throw std::invalid_argument("trajectory.chunk_size must be >= 1");
    if (anchorStride < 1) throw std::invalid_argument("trajectory.anchor_stride must be >= 1");
    if (reportInterval < 1) throw std::invalid_argument("trajectory.report_interval must be >= 1");
    if (iterationBudgetPerPoint < 1) throw std::invalid_argument("trajectory.iteration_budget_per_point must be >= 1");
}

int PathIkOptions::resolvedThreads() const
{
    return threads > 0 ? threads : std::max(1, QThread::idealThreadCount());
}

PathIkSolver::PathIkSolver() = default;

namespace {

/// Shared state of one solve: the output slots (each point written by exactly one worker) and the
/// serialised progress reporting.
class SolveRun {
public:
    SolveRun(const SerialArm& arm, const Path& path, const IkSolver& solver, PathIkResult& result,
             const ProgressCallback& progress, const CancelToken* cancel, long long iterationBudget)
        : result(result), arm_(arm), path_(path), solver_(solver), progress_(progress), cancel_(cancel), stop_(cancel),
          budget_(iterationBudget)
    {
        // Reuse the caller's buffers when their size fits: a fresh 10^6-point result costs more in
        // first-touch page faults than the solve itself. No serial fill either: every slot is
        // written by the worker that takes it, or marked not-solved after a cancelled run.
        const auto cols = static_cast<Eigen::Index>(path.size());
        if (result.joints.rows() != arm.dof() || result.joints.cols() != cols) result.joints.resize(arm.dof(), cols);
        if (result.points.size() != path.size()) result.points.resize(path.size());
    }

    /// Marks points [begin, end) as never attempted (NaN joints, status not-solved).
    void markNotSolved(std::size_t begin, std::size_t end)
    {
        for (std::size_t i = begin; i < end; ++i) {
            result.joints.col(static_cast<Eigen::Index>(i)).setConstant(std::numeric_limits<double>::quiet_NaN());
            result.points[i] = PointRecord{};
        }
    }

    /// Cancelled by the caller, or stopped on an exhausted budget: the workers stop either way.
    bool cancelled() const { return stop_.isCancelled(); }
    bool cancelledByCaller() const { return cancel_ && cancel_->isCancelled(); }
    bool budgetExhausted() const { return exhausted_.load(std::memory_order_relaxed); }
    /// What the workers' IK loops check inside a point.
    const CancelToken* stopToken() const { return &stop_; }

    void solvePoint(std::size_t i, const IkWarmStart& start, IkWorkspace& ws, IkResult& r) const
    {
        solver_.solve(arm_, path_.points[i], start, ws, r);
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
        const long long spent = spent_.fetch_add(r.iterations, std::memory_order_relaxed) + r.iterations;
        if (spent > budget_ && !exhausted_.exchange(true, std::memory_order_relaxed)) stop_.cancel();
    }

    void report(int worker, std::vector<std::uint32_t>& indices)
    {
        if (progress_) {
            // Counted under the lock the call holds, so `solved` grows from call to call (a count
            // taken before the lock let a later call report fewer points than an earlier one).
            std::lock_guard lock(progressMutex_);
            solved_ += indices.size();
            progress_(ProgressBatch{solved_, path_.size(), worker, indices, &result});
        }
        indices.clear();
    }

    PathIkResult& result;

private:
    const SerialArm& arm_;
    const Path& path_;
    const IkSolver& solver_;
    const ProgressCallback& progress_;
    const CancelToken* cancel_;
    CancelToken stop_;  ///< follows cancel_; set on its own when the budget is spent
    const long long budget_;
    std::atomic<long long> spent_{0};
    std::atomic<bool> exhausted_{false};
    // Written once per batch by any worker: on their own cache line, away from the fields that
    // every point reads (false sharing cost a few microseconds per chunk).
    alignas(64) std::mutex progressMutex_;
    std::size_t solved_ = 0;  ///< points reported so far, guarded by progressMutex_
};

}  // namespace

PathIkResult PathIkSolver::solve(const SerialArm& arm, const Path& path,
                                         const IkSolver& solver, const PathIkOptions& options,
                                         const ProgressCallback& progress, const CancelToken* cancel)
{
    PathIkResult result;
    solveInto(arm, path, solver, options, result, progress, cancel);
    return result;
}

void PathIkSolver::solveInto(const SerialArm& arm, const Path& path, const IkSolver& solver,
                                 const PathIkOptions& options, PathIkResult& result,
                                 const ProgressCallback& progress, const CancelToken* cancel)
{
    arm.validate();
    options.validate();
    if (static_cast<long long>(arm.dof()) * static_cast<long long>(path.size()) > kMaxJointValues)
        throw std::invalid_argument(std::to_string(arm.dof()) + " links x " + std::to_string(path.size()) + " path points = " +
                                    std::to_string(static_cast<long long>(arm.dof()) * static_cast<long long>(path.size())) +
                                    " joint values, more than the " + std::to_string(kMaxJointValues) +
                                    " a solve may hold (fewer points or links)");
    const auto t0 = std::chrono::steady_clock::now();
    const int threads = options.serial ? 1 : options.resolvedThreads();
    const long long budget = static_cast<long long>(options.iterationBudgetPerPoint) * static_cast<long long>(std::max<std::size_t>(1, path.size()));
    SolveRun run(arm, path, solver, result, progress, cancel, budget);
    result.threads = threads;
    const std::size_t n = path.size();
    const IkWarmStart initial{arm.initialConfiguration, 0.0};
    const bool fromPrevious = options.warmStart == WarmStart::PreviousPoint;

    alignas(64) std::atomic<std::size_t> next{0};  // own cache line: see SolveRun::solved_
    pool_.setMaxThreadCount(threads);
    // Every worker runs the same body: workers 1..p-1 on the pool, worker 0 in this thread (it
    // would only wait otherwise, and a short solve saves a thread wake-up). The serial mode is
    // worker 0 alone.
    auto launch = [&](auto body) {
                if (!options.serial)
            for (int w = 1; w < threads; ++w) {
                std::function<void()> task = [&body, w] {
                    tsan::acquire(&tsan::poolHandOver);
                    body(w);
                    tsan::release(&tsan::poolHandOver);
                };
                tsan::release(&tsan::poolHandOver);  // the task as built is what the pool thread runs
                pool_.start(std::move(task));
            }
        body(0);
        pool_.waitForDone();  // here, while the tasks' captures are alive
        tsan::acquire(&tsan::poolHandOver);
    };

    const std::size_t reportEvery = static_cast<std::size_t>(options.reportInterval);
    if (options.scheme == WorkSharing::Chunked) {
        const std::size_t chunk = static_cast<std::size_t>(options.chunkSize);
        const std::size_t chunks = (n + chunk - 1) / chunk;
        // Anchors: the first point of each chunk, each solved from the anchor before it. The chain
        // is sequential, so it is computed lazily under a lock by whichever worker first needs the
        // next anchor; there is no extra thread competing for the cores, and the values do not
        // depend on which worker computed them.
        std::vector<IkResult> anchors(fromPrevious ? chunks : 0);
        alignas(64) std::atomic<std::size_t> anchorsReady{0};
        std::mutex anchorMutex;
        IkWarmStart anchorStart = initial;  // guarded by anchorMutex
        IkWorkspace anchorWorkspace;        // guarded by anchorMutex
        anchorWorkspace.cancel = run.stopToken();
        // Compute a few anchors ahead each time, so the other workers seldom find theirs missing
        // and block on the lock (a wake-up costs more than an anchor).
        const std::size_t lookahead = 4 * static_cast<std::size_t>(threads);
        const std::size_t anchorStride = std::max<std::size_t>(1, static_cast<std::size_t>(options.anchorStride));
        auto anchor = [&](std::size_t c) -> IkResult& {
            if (anchorsReady.load(std::memory_order_acquire) <= c) {
                std::lock_guard lock(anchorMutex);
                const std::size_t last = std::min(anchors.size(), c + lookahead);
                for (std::size_t k = anchorsReady.load(std::memory_order_relaxed); k < last; ++k) {
                    // Walk to the anchor through intermediate points of the previous chunk, so
                    // the anchor drifts along the self-motion manifold as the chunk's own walk
                    // does (a single 50-point jump left a joint-step glitch at every boundary).
                    int walkIterations = 0;  // counted with the anchor: work spent to reach it
                    if (k > 0)
                        for (std::size_t i = (k - 1) * chunk + anchorStride; i < k * chunk; i += anchorStride) {
                            run.solvePoint(i, anchorStart, anchorWorkspace, anchors[k]);
                            walkIterations += anchors[k].iterations;
                            anchorStart.q = anchors[k].q;
                            anchorStart.gain = anchors[k].gain;
                        }
                    run.solvePoint(k * chunk, anchorStart, anchorWorkspace, anchors[k]);
                    anchors[k].iterations += walkIterations;
                    anchorStart.q = anchors[k].q;
                    anchorStart.gain = anchors[k].gain;
                    anchorsReady.store(k + 1, std::memory_order_release);
                }
            }
            return anchors[c];
        };
        launch(
            [&](int w) {
                IkWorkspace ws;
                ws.cancel = run.stopToken();
                IkResult r;                  // reused: no allocation per point
                IkWarmStart start = initial;
                std::vector<std::uint32_t> done;
                for (std::size_t c; (c = next.fetch_add(1)) < chunks;) {
                    const std::size_t begin = c * chunk, end = std::min(n, begin + chunk);
                    start.q = initial.q;
                    start.gain = initial.gain;
                    for (std::size_t i = begin; i < end; ++i) {
                        if (run.cancelled()) {
                            run.markNotSolved(i, end);
                            break;
                        }
                        if (fromPrevious && i == begin) r = anchor(c);
                        else run.solvePoint(i, start, ws, r);
                        if (r.interrupted) {  // cancelled inside the point
                            run.markNotSolved(i, end);
                            break;
                        }
                        run.store(i, r, w);
                        if (fromPrevious) {
                            start.q = r.q;
                            start.gain = r.gain;
                        }
                        done.push_back(static_cast<std::uint32_t>(i));
                    }
                    if (done.size() >= reportEvery) run.report(w, done);
                    if (run.cancelled()) break;
                }
                if (!done.empty()) run.report(w, done);
            });
        // Chunks no worker took (cancelled run): fetch_add handed out 0 .. next-1.
        run.markNotSolved(std::min(n, std::min(next.load(), chunks) * chunk), n);
    } else {
        // The parallel variational-IK paper's scheme: one point at a time; each worker continues from its own last point.
        launch(
            [&](int w) {
                IkWorkspace ws;
                ws.cancel = run.stopToken();
                IkResult r;
                std::vector<std::uint32_t> done;
                IkWarmStart start = initial;
                for (std::size_t i; !run.cancelled() && (i = next.fetch_add(1)) < n;) {
                    run.solvePoint(i, start, ws, r);
                    if (r.interrupted) {  // cancelled inside the point
                        run.markNotSolved(i, i + 1);
                        break;
                    }
                    run.store(i, r, w);
                    if (fromPrevious) {
                        start.q = r.q;
                        start.gain = r.gain;
                    }
                    done.push_back(static_cast<std::uint32_t>(i));
                    if (done.size() >= reportEvery) run.report(w, done);
                }
                if (!done.empty()) run.report(w, done);
            });
        run.markNotSolved(std::min(next.load(), n), n);  // below `next`: solved, or marked when interrupted
    }
    result.cancelled = run.cancelledByCaller() && result.solvedCount() < n;
    result.budgetExhausted = !result.cancelled && run.budgetExhausted() && result.solvedCount() < n;
    result.iterationBudget = budget;
    result.tolerance = solver.tolerance();
    result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace variplan
