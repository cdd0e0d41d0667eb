#pragma once
// Live progress of a trajectory solve. Workers report whole batches of finished points (a chunk,
// or a handful of points in the seed's dynamic scheme), never one call per point, so a GUI can
// repaint at its own pace. The callback runs on a worker thread, serialised by the solver.

#include <cstdint>
#include <functional>
#include <vector>

namespace variplan {

struct ProgressBatch {
    std::size_t solved = 0;              ///< points finished so far, this batch included
    std::size_t total = 0;               ///< points in the path
    int worker = 0;                      ///< worker that finished this batch
    std::vector<std::uint32_t> indices;  ///< path indices finished in this batch
};

using ProgressCallback = std::function<void(const ProgressBatch&)>;

}  // namespace variplan
