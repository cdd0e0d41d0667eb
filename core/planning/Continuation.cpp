#include "planning/Continuation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace variplan {

Eigen::VectorXd prolongControls(const Eigen::VectorXd& coarse, int dof, int fineIntervals, double hMin, double hMax)
{
    const int stage = dof + 1, m = static_cast<int>(coarse.size()) / stage;
    if (m < 1 || fineIntervals < m) return {};
    // Pieces per interval: one each, then one more at a time to the interval whose pieces are the
    // longest (the first on a tie), as long as its pieces stay >= h_min. Intervals held at h_min
    // stay whole; the long cruise intervals are cut the most.
    std::vector<int> pieces(static_cast<std::size_t>(m), 1);
    auto h = [&](int k) { return coarse[stage * k + dof]; };
    for (int given = m; given < fineIntervals; ++given) {
        int best = -1;
        for (int k = 0; k < m; ++k)
            if (h(k) / (pieces[static_cast<std::size_t>(k)] + 1) >= hMin &&
                (best < 0 || h(k) / pieces[static_cast<std::size_t>(k)] > h(best) / pieces[static_cast<std::size_t>(best)]))
                best = k;
        if (best < 0) return {};  // no interval can be cut again without a piece below h_min
        ++pieces[static_cast<std::size_t>(best)];
    }
    Eigen::VectorXd fine(stage * fineIntervals);
    int at = 0;
    for (int k = 0; k < m; ++k) {
        const int p = pieces[static_cast<std::size_t>(k)];
        const double piece = h(k) / p;
        if (!(piece >= hMin && piece <= hMax)) return {};
        for (int j = 0; j < p; ++j, ++at) {
            fine.segment(stage * at, dof) = coarse.segment(stage * k, dof);
            fine[stage * at + dof] = piece;
        }
    }
    return fine;
}

std::vector<int> continuationLevels(int intervals, int coarsest)
{
    std::vector<int> levels{intervals};
    if (coarsest <= 0) return levels;
    for (int next = (intervals + 2) / 3; next >= coarsest && next >= 2; next = (next + 2) / 3) levels.push_back(next);
    return levels;
}

PlanResult solveTimeEnergy(const TimeEnergyProblem& problem, const AugmentedLagrangianOptions& o)
{
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<int> levels = continuationLevels(problem.intervals(), o.start.size() > 0 ? 0 : o.continuationIntervals);
    if (levels.size() == 1) return solveWithAugmentedLagrangian(problem, o);
    const TimeEnergySettings& settings = problem.settings();
    const int dof = problem.dof();
    Eigen::VectorXd controls;  // the last level's solution
    int innerIterations = 0;
    std::string path;
    for (std::size_t i = levels.size() - 1; i >= 1; --i) {
        TimeEnergySettings s = settings;
        s.intervals = levels[i];
        for (PassagePoint& pp : s.passages)  // a passage pinned to a stage moves to the same time fraction
            if (pp.sample >= 0)
                pp.sample = std::clamp(static_cast<int>(std::lround(static_cast<double>(pp.sample) * levels[i] / levels[0])), 1, levels[i] - 1);
        const TimeEnergyProblem coarse(problem.sharedRobot(), s);
        AugmentedLagrangianOptions co = o;
        co.progress = nullptr;  // the live plots follow the finest level (iterates of another size here)
        co.describe = nullptr;
        const Eigen::VectorXd start = controls.size() ? prolongControls(controls, dof, levels[i], s.hMin, s.hMax) : Eigen::VectorXd();
        if (start.size()) coarse.expand(start, co.start);
        const PlanResult r = solveWithAugmentedLagrangian(coarse, co);
        innerIterations += r.innerIterations;
        if (r.status == PlanStatus::Cancelled) {
            PlanResult out = r;
            out.z = problem.initialPoint();
            out.message = "cancelled during the continuation at N = " + std::to_string(levels[i]);
            return out;
        }
        path += std::to_string(levels[i]) + (start.size() ? " (warm)" : "") + " -> ";
        // A level that did not reach a usable point gives no warm start (the next one starts cold).
        const bool usable = r.status == PlanStatus::Optimal || r.status == PlanStatus::Acceptable;
        controls = usable ? coarse.controlsOf(r.z) : Eigen::VectorXd();
        // Fixed-time regime: this level's T cannot be cut into N pieces of at least h_min, and the
        // finer levels' T will not grow past it; the finest level starts cold, now.
        if (controls.size() && coarse.travelTime(r.z) < levels[0] * settings.hMin) {
            controls.resize(0);
            path += "(T < N h_min: cold) ";
            break;
        }
    }
    AugmentedLagrangianOptions fo = o;
    const Eigen::VectorXd start = controls.size() ? prolongControls(controls, dof, levels[0], settings.hMin, settings.hMax) : Eigen::VectorXd();
    if (start.size()) problem.expand(start, fo.start);
    PlanResult result = solveWithAugmentedLagrangian(problem, fo);
    result.innerIterations += innerIterations;
    result.method += ", continuation in N: " + path + std::to_string(levels[0]) + (start.size() ? " (warm)" : " (cold)");
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
}

}  // namespace variplan
