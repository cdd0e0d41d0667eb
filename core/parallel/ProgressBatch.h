#pragma once
// Live progress of a trajectory solve. Workers report whole batches of finished points (a chunk,
// or a handful of points in the seed's dynamic scheme), never one call per point, so a GUI can
// repaint at its own pace.
// Threads: the callback runs on whichever worker thread finished the batch (worker 0 is the thread
// that called solve), one call at a time (the solver serialises them); the solve waits for it.

#include "parallel/PathIkResult.h"

#include <cstdint>
#include <functional>
#include <span>

namespace variplan {

struct ProgressBatch {
    std::size_t solved = 0;              ///< points finished so far, this batch included
    std::size_t total = 0;               ///< points in the path
    int worker = 0;                      ///< worker that finished this batch
    /// Path indices finished in this batch: a view of the worker's own list, valid during the call
    /// only (copy it to keep it; no allocation per batch on the workers' side).
    std::span<const std::uint32_t> indices;
    /// Read-only view of the result being filled. During the call only the columns and records
    /// of `indices` (and of earlier batches) are final; other slots are being written by other
    /// workers and must not be read. Null when the solver gives none.
    const PathIkResult* result = nullptr;

    const PointRecord& record(std::size_t j) const { return result->points[indices[j]]; }
    auto joints(std::size_t j) const { return result->joints.col(static_cast<Eigen::Index>(indices[j])); }
};

using ProgressCallback = std::function<void(const ProgressBatch&)>;

}  // namespace variplan
