#pragma once
// The parallel variational-IK paper's speed-up experiment (Table III) as a sequence of cells: the serial solve and then
// 1..P workers, each repeated R times. Cells are reported one by one as they finish (a window plots
// them live), every repeat's time is kept (the spread, not only the best), and a CancelToken stops
// the measurement between cells and inside a solve.

#include "io/ArmScenario.h"
#include "common/CancelToken.h"

#include <functional>
#include <vector>

namespace variplan {

struct SpeedUpCell {
    int threads = 0;  ///< workers; 0 = serial (the calling thread, no pool)
    int repeat = 0;
    double seconds = 0.0;  ///< wall time of the solve
};

/// Runs the cells in order (serial first) and returns those that finished. `onCell` is called
/// in the calling thread after each cell.
std::vector<SpeedUpCell> measureSpeedUpCells(const ArmScenario& scenario, int maxThreads, int repeats,
                                             const std::function<void(const SpeedUpCell&)>& onCell = {},
                                             const CancelToken* cancel = nullptr);

/// The cells of one worker count, summarised against the mean serial time.
struct SpeedUpRow {
    int threads = 0;
    int repeats = 0;
    double meanSeconds = 0.0, bestSeconds = 0.0;
    double meanSpeedUp = 0.0, minSpeedUp = 0.0, maxSpeedUp = 0.0;  ///< serial / time
    double efficiency = 0.0;  ///< mean time with 1 worker / (threads x mean time), 0 before the 1-worker row
};
/// One row per worker count present in `cells` (ascending); empty without serial cells.
std::vector<SpeedUpRow> summarizeSpeedUp(const std::vector<SpeedUpCell>& cells);

}  // namespace variplan
