#include "studies/SpeedUpMeasurement.h"

#include "parallel/PathIkSolver.h"

#include <algorithm>
#include <limits>
#include <map>

namespace variplan {

std::vector<SpeedUpCell> measureSpeedUpCells(const ArmScenario& s, int maxThreads, int repeats,
                                             const std::function<void(const SpeedUpCell&)>& onCell, const CancelToken* cancel)
{
    const Path path = s.buildPath();
    const auto ik = s.makeSolver();
    PathIkSolver solver;
    PathIkResult result;  // reused: no fresh pages per repeat
    std::vector<SpeedUpCell> cells;
    for (int threads = 0; threads <= maxThreads; ++threads)
        for (int r = 0; r < std::max(1, repeats); ++r) {
            if (cancel && cancel->isCancelled()) return cells;
            PathIkOptions o = s.resolvedTrajectory();
            o.serial = threads == 0;
            o.threads = std::max(1, threads);
            solver.solveInto(s.arm, path, *ik, o, result, {}, cancel);
            if (result.cancelled) return cells;
            cells.push_back({threads, r, result.wallSeconds});
            if (onCell) onCell(cells.back());
        }
    return cells;
}

std::vector<SpeedUpRow> summarizeSpeedUp(const std::vector<SpeedUpCell>& cells)
{
    std::map<int, std::vector<double>> byThreads;
    for (const SpeedUpCell& c : cells) byThreads[c.threads].push_back(c.seconds);
    std::vector<SpeedUpRow> rows;
    if (!byThreads.count(0)) return rows;
    auto mean = [](const std::vector<double>& v) {
        double s = 0.0;
        for (double x : v) s += x;
        return s / static_cast<double>(v.size());
    };
    const double serial = mean(byThreads[0]);
    double one = 0.0;
    for (const auto& [threads, times] : byThreads) {
        if (threads == 0) continue;
        SpeedUpRow row;
        row.threads = threads;
        row.repeats = static_cast<int>(times.size());
        row.meanSeconds = mean(times);
        row.bestSeconds = *std::min_element(times.begin(), times.end());
        row.meanSpeedUp = serial / row.meanSeconds;
        row.maxSpeedUp = serial / row.bestSeconds;
        row.minSpeedUp = serial / *std::max_element(times.begin(), times.end());
        if (threads == 1) one = row.meanSeconds;
        row.efficiency = one > 0 ? one / (threads * row.meanSeconds) : 0.0;
        rows.push_back(row);
    }
    return rows;
}

}  // namespace variplan
