#pragma once
// The filter of VariPlan's interior point (InteriorPointSolver.h): the pairs (theta, phi) of
// constraint violation and barrier value that no trial point may be dominated by (Wächter & Biegler
// 2006, eq. 18-19), with Ipopt's reset heuristic. When, in kResetTrigger line searches in a row, the
// last trial refused was refused by the filter alone (it decreased theta or phi enough against the
// iterate), the filter is blocking progress with entries of where the iterates have been: it is
// cleared, at most kMaxResets times a solve (Ipopt's filter_reset_trigger, 5, and max_filter_resets, 5;
// Ipopt's code never counts its resets, so its cap never binds: VariPlan's does, and was measured so).
// Measured over six perturbed starts a row (docs/notebook/2026-12-24-filter-reset-and-the-inertia-lottery.md):
// without it one pkm-line N = 100 member ran into the 3000-iteration cap and the hexapod at N = 30 took
// 901 iterations over the six (594 with it). What it cures: a filter of ~2000 entries at one theta that
// let only steps of alpha ~ 1e-4 through (a five-bar-pick N = 100 run of 2091 iterations).

#include <utility>
#include <vector>

namespace variplan {

class InteriorPointFilter {
public:
    static constexpr int kResetTrigger = 5, kMaxResets = 5;

    /// A new entry; the entries it dominates go (every point they accept, it accepts too), so the
    /// filter stays as small as its front (as Ipopt's AddEntry keeps it).
    void add(double theta, double phi)
    {
        std::erase_if(entries_, [&](const auto& e) { return theta <= e.first && phi <= e.second; });
        entries_.push_back({theta, phi});
    }
    /// Whether (theta, phi) is acceptable to every entry: no larger than it in theta or in phi. A tie
    /// counts as no larger, as in Ipopt's FilterEntry::Acceptable (until 2026-12-24 VariPlan refused a
    /// trial with an entry's very theta and a larger phi, which Ipopt takes).
    bool accepts(double theta, double phi) const
    {
        for (const auto& e : entries_)
            if (theta > e.first && phi > e.second) return false;
        return true;
    }
    /// A new barrier parameter: no entries, and the reset heuristic's count starts again.
    void clear()
    {
        entries_.clear();
        lastRejectionByFilter_ = false;
        successive_ = 0;
    }

    /// The line search's bookkeeping: a trial refused by the filter, one refused before it (too little
    /// decrease against the iterate), and one accepted (which may clear the filter).
    void refusedByFilter() { lastRejectionByFilter_ = true; }
    void refusedForDecrease() { lastRejectionByFilter_ = false; }
    void accepted()
    {
        if (resets_ < kMaxResets) {
            if (!lastRejectionByFilter_) successive_ = 0;
            else if (++successive_ >= kResetTrigger) {
                entries_.clear();
                successive_ = 0;
                ++resets_;
            }
        }
        lastRejectionByFilter_ = false;
    }

    int size() const { return static_cast<int>(entries_.size()); }
    int resets() const { return resets_; }

private:
    std::vector<std::pair<double, double>> entries_;
    bool lastRejectionByFilter_ = false;
    int successive_ = 0, resets_ = 0;
};

}  // namespace variplan
