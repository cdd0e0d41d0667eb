#include "planning/Continuation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

namespace variplan {

std::vector<int> prolongationPieces(const Eigen::VectorXd& coarse, int dof, int fineIntervals, double hMin, double hMax,
                                    const std::vector<SamplePin>& pins)
{
    const int stage = dof + 1, m = static_cast<int>(coarse.size()) / stage;
    if (m < 1 || fineIntervals < m) return {};
    auto h = [&](int k) { return coarse[stage * k + dof]; };
    // Segments between pinned samples (and the ends): coarse intervals [c0, c1) get exactly
    // s1 - s0 pieces, so each pinned coarse sample lands on its fine sample.
    std::vector<SamplePin> bounds{{0, 0}};
    for (const SamplePin& pin : pins) {
        if (pin.coarse == bounds.back().coarse && pin.fine == bounds.back().fine) continue;  // the same pin twice
        if (pin.coarse <= bounds.back().coarse || pin.fine <= bounds.back().fine || pin.coarse >= m || pin.fine >= fineIntervals) return {};
        bounds.push_back(pin);
    }
    bounds.push_back({m, fineIntervals});
    // Pieces per interval within a segment: one each, then one more at a time to the interval whose
    // pieces are the longest (the first on a tie), as long as its pieces stay >= h_min. Intervals
    // held at h_min stay whole; the long cruise intervals are cut the most.
    std::vector<int> pieces(static_cast<std::size_t>(m), 1);
    for (std::size_t b = 0; b + 1 < bounds.size(); ++b) {
        const int c0 = bounds[b].coarse, c1 = bounds[b + 1].coarse, wanted = bounds[b + 1].fine - bounds[b].fine;
        if (wanted < c1 - c0) return {};
        for (int given = c1 - c0; given < wanted; ++given) {
            int best = -1;
            for (int k = c0; k < c1; ++k)
                if (h(k) / (pieces[static_cast<std::size_t>(k)] + 1) >= hMin &&
                    (best < 0 || h(k) / pieces[static_cast<std::size_t>(k)] > h(best) / pieces[static_cast<std::size_t>(best)]))
                    best = k;
            if (best < 0) return {};  // no interval can be cut again without a piece below h_min
            ++pieces[static_cast<std::size_t>(best)];
        }
    }
    for (int k = 0; k < m; ++k) {
        const double piece = h(k) / pieces[static_cast<std::size_t>(k)];
        if (!(piece >= hMin && piece <= hMax)) return {};
    }
    return pieces;
}

Eigen::VectorXd cutIntervals(const Eigen::VectorXd& coarse, int dof, const std::vector<int>& pieces)
{
    const int stage = dof + 1, m = static_cast<int>(coarse.size()) / stage;
    int total = 0;
    for (int p : pieces) total += p;
    Eigen::VectorXd fine(stage * total);
    int at = 0;
    for (int k = 0; k < m && k < static_cast<int>(pieces.size()); ++k) {
        const int p = pieces[static_cast<std::size_t>(k)];
        for (int j = 0; j < p; ++j, ++at) {
            fine.segment(stage * at, dof) = coarse.segment(stage * k, dof);
            fine[stage * at + dof] = coarse[stage * k + dof] / p;
        }
    }
    return fine;
}

Eigen::VectorXd prolongControls(const Eigen::VectorXd& coarse, int dof, int fineIntervals, double hMin, double hMax,
                                const std::vector<SamplePin>& pins)
{
    const std::vector<int> pieces = prolongationPieces(coarse, dof, fineIntervals, hMin, hMax, pins);
    return pieces.empty() ? Eigen::VectorXd() : cutIntervals(coarse, dof, pieces);
}

void prolongMultipliers(const TimeEnergyProblem& coarse, const TimeEnergyProblem& fine, const std::vector<int>& pieces,
                        const PlanResult& coarseResult, Eigen::VectorXd& rows, Eigen::VectorXd& bounds)
{
    const Eigen::VectorXd& y = coarseResult.constraintMultipliers;
    const Eigen::VectorXd& yz = coarseResult.boundMultipliers;
    rows.setZero(fine.constraintCount());
    bounds.setZero(fine.variableCount());
    if (y.size() != coarse.constraintCount() || yz.size() != coarse.variableCount()) return;
    const int d = fine.dof(), mc = fine.marginCount(), m = coarse.intervals(), n = fine.intervals();
    rows.head(2 * d) = y.head(2 * d);
    rows.segment(fine.targetRow(), 2 * d) = y.segment(coarse.targetRow(), 2 * d);
    int at = 0;
    for (int k = 0; k < m; ++k) {
        const int p = pieces[static_cast<std::size_t>(k)];
        for (int j = 0; j < p; ++j, ++at) {
            rows.segment(fine.forceRow(at), d) = y.segment(coarse.forceRow(k), d) / p;
            if (mc > 0) rows.segment(fine.marginRow(at), mc) = y.segment(coarse.marginRow(k), mc) / p;
            if (p == 1) bounds.segment(fine.p(at), 3 * d + 1) = yz.segment(coarse.p(k), 3 * d + 1);
        }
    }
    if (mc > 0) rows.segment(fine.marginRow(n), mc) = y.segment(coarse.marginRow(m), mc);
    bounds.segment(fine.p(n), 2 * d) = yz.segment(coarse.p(m), 2 * d);
    const int tail = coarse.constraintCount() - coarse.passageRow(0);  // passages, T_max, rest: one-off rows
    rows.segment(fine.passageRow(0), tail) = y.segment(coarse.passageRow(0), tail);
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
    // The continuation takes the DDP's lottery away (Continuation.h); the interior point's inner
    // loop has none: every level would be one more whole solve.
    const bool lottery = o.innerSolver != AugmentedLagrangianOptions::InnerSolver::InteriorPoint;
    const std::vector<int> levels =
        continuationLevels(problem.intervals(), o.start.size() > 0 || !lottery ? 0 : o.continuationIntervals);
    if (levels.size() == 1) return solveWithAugmentedLagrangian(problem, o);
    const TimeEnergySettings& settings = problem.settings();
    const int dof = problem.dof();
    Eigen::VectorXd controls;  // the last level's solution
    std::vector<int> controlsPassages;  // its passage samples
    std::unique_ptr<TimeEnergyProblem> previous;  // the last level's problem and result, for its multipliers
    PlanResult previousResult;
    // Warm-starts `level` from the last level's solution: controls and multipliers prolonged
    // (measured against the controls alone: seed000-circle N = 100 7 -> 2 outer iterations,
    // seed001-passage N = 30 21 -> 10, seed001-line N = 100 3 -> 2).
    auto warmStart = [&](const TimeEnergyProblem& level, AugmentedLagrangianOptions& lo) {
        if (!controls.size()) return false;
        std::vector<SamplePin> pins;
        for (std::size_t j = 0; j < level.passageSamples().size() && j < controlsPassages.size(); ++j)
            pins.push_back({controlsPassages[j], level.passageSamples()[j]});
        std::sort(pins.begin(), pins.end(), [](const SamplePin& a, const SamplePin& b) { return a.coarse < b.coarse || (a.coarse == b.coarse && a.fine < b.fine); });
        const std::vector<int> pieces = prolongationPieces(controls, dof, level.intervals(), level.settings().hMin, level.settings().hMax, pins);
        if (pieces.empty()) return false;
        level.expand(cutIntervals(controls, dof, pieces), lo.start);
        if (previous) prolongMultipliers(*previous, level, pieces, previousResult, lo.startConstraintMultipliers, lo.startBoundMultipliers);
        return true;
    };
    int innerIterations = 0;
    std::string path;
    // A level's progress reaches the caller's callback (the window's convergence plot and status
    // bar) as one solve: inner iterations and seconds counted from the coarsest level's start, the
    // coarse levels marked by their N and without their iterates (of another size).
    auto relayed = [&](int intervals) -> PlanProgressCallback {
        if (!o.progress) return nullptr;
        const int before = innerIterations;
        const double offset = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        return [&o, before, offset, coarse = intervals == levels[0] ? 0 : intervals](const PlanProgress& p) {
            PlanProgress q = p;
            q.inner += before;
            q.seconds += offset;
            q.coarseIntervals = coarse;
            if (coarse) q.iterate = nullptr;
            o.progress(q);
        };
    };
    for (std::size_t i = levels.size() - 1; i >= 1; --i) {
        TimeEnergySettings s = settings;
        s.intervals = levels[i];
        for (PassagePoint& pp : s.passages)  // a passage pinned to a stage moves to the same time fraction
            if (pp.sample >= 0)
                pp.sample = std::clamp(static_cast<int>(std::lround(static_cast<double>(pp.sample) * levels[i] / levels[0])), 1, levels[i] - 1);
        auto level = std::make_unique<TimeEnergyProblem>(problem.sharedRobot(), s);
        const TimeEnergyProblem& coarse = *level;
        AugmentedLagrangianOptions co = o;
        co.progress = relayed(levels[i]);
        co.describe = nullptr;
        const bool warm = warmStart(coarse, co);
        PlanResult r = solveWithAugmentedLagrangian(coarse, co);
        innerIterations += r.innerIterations;
        if (r.status == PlanStatus::Cancelled) {
            // The level's last iterate, prolonged to the problem's N as a warm start would be (a
            // Cancelled result's z is its last iterate; this level's is of another size). The
            // kinematic start where it cannot be prolonged.
            PlanResult out = r;
            out.innerIterations = innerIterations;
            // The level's multipliers are of its own rows and variables: none go with the fine z.
            out.constraintMultipliers.resize(0);
            out.boundMultipliers.resize(0);
            out.method += ", continuation in N: " + path + std::to_string(levels[i]) + " (cancelled)";
            controls = coarse.controlsOf(r.z);
            controlsPassages = coarse.passageSamples();
            previous.reset();  // its multipliers are of another level: not prolonged
            AugmentedLagrangianOptions prolonged;
            const bool fromLevel = warmStart(problem, prolonged);
            out.z = fromLevel ? prolonged.start : problem.initialPoint();
            out.message = "cancelled during the continuation at N = " + std::to_string(levels[i]) +
                          (fromLevel ? " (its last iterate, prolonged to N = " + std::to_string(levels[0]) + ")"
                                     : " (the initial profile: its last iterate could not be prolonged)");
            try {
                out.objective = problem.objective(out.z);
                const Violation v = constraintViolation(problem, out.z);
                out.equalityViolation = v.equality;
                out.inequalityViolation = std::max(v.inequality, v.bounds);
            } catch (const std::exception&) {
                out.objective = out.equalityViolation = out.inequalityViolation = std::numeric_limits<double>::infinity();
            }
            out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            return out;
        }
        path += std::to_string(levels[i]) + (warm ? " (warm)" : "") + " -> ";
        // A level that did not reach a usable point ends the continuation: the finest level starts
        // cold. The coarse problems then do not stand for the fine one (seed001-passage N = 100: its
        // N = 12 level, three passages pinned to the samples of a 12-interval path, is infeasible for
        // Ipopt too), and warm-starting N = 100 from the N = 34 level solved cold after it led to worse
        // local optima in 16-27 s, where the cold N = 100 solve takes 0.5-2.5 s.
        if (!r.usable()) {
            controls.resize(0);
            path += "(not solved: cold) ";
            break;
        }
        controls = coarse.controlsOf(r.z);
        controlsPassages = coarse.passageSamples();
        previous = std::move(level);
        previousResult = std::move(r);
        // Fixed-time regime: this level's T cannot be cut into N pieces of at least h_min, and the
        // finer levels' T will not grow past it; the finest level starts cold, now.
        if (controls.size() && previous->travelTime(previousResult.z) < levels[0] * settings.hMin) {
            controls.resize(0);
            path += "(T < N h_min: cold) ";
            break;
        }
    }
    AugmentedLagrangianOptions fo = o;
    fo.progress = relayed(levels[0]);
    const bool warm = warmStart(problem, fo);
    PlanResult result = solveWithAugmentedLagrangian(problem, fo);
    result.innerIterations += innerIterations;
    result.method += ", continuation in N: " + path + std::to_string(levels[0]) + (warm ? " (warm)" : " (cold)");
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return result;
}

}  // namespace variplan
