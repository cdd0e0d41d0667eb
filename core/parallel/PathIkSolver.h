#pragma once
// Solves the IK of every point of a path on QThreadPool workers (worker 0 is the calling thread).
// The only module that touches the thread pool. Work is handed out dynamically (the parallel variational-IK paper, List 1: a worker that finishes takes the
// next piece of work).
//
// Schemes:
//  - Chunked (default, deterministic): the path is cut into fixed chunks of `chunkSize` points.
//    With warm start "previous", the first point of every chunk (its anchor) is solved from the
//    previous anchor, a short sequential chain computed just in time by the workers; each chunk then walks from its anchor, every point
//    warm-starting from its predecessor. Chunks do not depend on the thread count, so the result
//    is bit-identical for 1, 2, 8, ... threads and a joint trajectory stays continuous.
//  - PointByPoint (the paper's own scheme): points are taken one at a time, and each worker
//    warm-starts from the last point *it* solved. Reproduces the paper's behaviour and its
//    efficiency loss; results depend on the thread count and the timing of the run.

#include "ik/IkSolver.h"
#include "common/CancelToken.h"
#include "parallel/ProgressBatch.h"
#include "parallel/PathIkResult.h"
#include "path/Path.h"

#include <QThreadPool>
#include <string>

namespace variplan {

enum class WorkSharing { Chunked, PointByPoint };
enum class WarmStart {
    PreviousPoint,         ///< start each point from the solution of the point before it
    InitialConfiguration,  ///< start every point from the arm's initial configuration
};

std::string toString(WorkSharing s);
std::string toString(WarmStart w);
WorkSharing trajectorySchemeFromString(const std::string& name);  ///< throws on unknown
WarmStart warmStartFromString(const std::string& name);                ///< throws on unknown

struct PathIkOptions {
    int threads = 0;  ///< workers; 0 = QThread::idealThreadCount()
    WorkSharing scheme = WorkSharing::Chunked;
    WarmStart warmStart = WarmStart::PreviousPoint;
    /// Run every point in the calling thread without the pool (the paper's "serial" column);
    /// gives the same result as any thread count of the same scheme.
    bool serial = false;
    /// Chunked + previous: the anchor chain walks through every anchorStride-th point (1 = every
    /// point: anchors then match a serial walk exactly; chunkSize = one jump per anchor).
    int anchorStride = 10;
    int chunkSize = 50;  ///< points per chunk (Chunked); part of the result's definition, not a tuning knob for threads
    /// Points per progress batch, at least: the seed-dynamic scheme reports every reportInterval
    /// points, the chunked scheme whole chunks once reportInterval points have gathered. Smaller
    /// batches let a window watch the allocation closely, at some cost (each batch takes a lock).
    int reportInterval = 32;
    /// The whole solve's iteration budget, per point of the path on average: once the points have
    /// used more than iterationBudgetPerPoint x points iterations, the rest are left unsolved and
    /// the result says so (PathIkResult::budgetExhausted). The per-point cap alone multiplies
    /// into hours (2 x 10^5 iterations x 4 x 10^6 points); the paper's own slowest setting (Table I,
    /// K0 = 1e-7 mm units) averages 8300 a point, the defaults 60-100.
    int iterationBudgetPerPoint = 50000;

    void validate() const;
    int resolvedThreads() const;
};

class PathIkSolver {
public:
    PathIkSolver();
    /// Keeps the pool's threads alive between solves (a window that solves again and again):
    /// a fresh thread lands wherever the OS puts it, and on a two-core VM it was measured sharing
    /// the calling thread's core for the first ~10 ms of a 20 ms solve (+20 % wall time).
    void keepWorkersAlive() { pool_.setExpiryTimeout(-1); }
    /// Blocks until every point is solved or `cancel` is set; safe to call from any one thread.
    /// `progress` is called from worker threads, one call at a time (see ProgressBatch).
    PathIkResult solve(const SerialArm& arm, const Path& path, const IkSolver& solver,
                           const PathIkOptions& options, const ProgressCallback& progress = {},
                           const CancelToken* cancel = nullptr);
    /// Same, writing into `result` and reusing its storage (no fresh pages for repeated solves).
    void solveInto(const SerialArm& arm, const Path& path, const IkSolver& solver,
                   const PathIkOptions& options, PathIkResult& result,
                   const ProgressCallback& progress = {}, const CancelToken* cancel = nullptr);

private:
    QThreadPool pool_;
};

}  // namespace variplan
