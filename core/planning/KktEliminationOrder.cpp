#include "planning/KktEliminationOrder.h"

#include <algorithm>
#include <iterator>
#include <set>
#include <utility>

namespace variplan {

namespace {
const auto idx = [](int i) { return static_cast<size_t>(i); };

/// The sorted, duplicate-free neighbour lists of the KKT matrix's graph.
std::vector<std::vector<int>> kktGraph(int ny, int m, const std::vector<JacobianEntry>& jacobian,
                                       const std::vector<JacobianEntry>& hessian)
{
    std::vector<std::vector<int>> adjacent(idx(ny + m));
    for (const JacobianEntry& e : hessian)
        if (e.row != e.col) {
            adjacent[idx(e.row)].push_back(e.col);
            adjacent[idx(e.col)].push_back(e.row);
        }
    for (const JacobianEntry& e : jacobian) {
        adjacent[idx(ny + e.row)].push_back(e.col);
        adjacent[idx(e.col)].push_back(ny + e.row);
    }
    for (std::vector<int>& a : adjacent) {
        std::sort(a.begin(), a.end());
        a.erase(std::unique(a.begin(), a.end()), a.end());
    }
    return adjacent;
}
}  // namespace

std::vector<int> kktEliminationOrder(int ny, int m, const std::vector<JacobianEntry>& jacobian,
                                     const std::vector<JacobianEntry>& hessian, const std::vector<bool>& ownDiagonal, const std::vector<bool>& jacobianNonzero)
{
    const int n = ny + m;
    std::vector<std::vector<int>> adjacent = kktGraph(ny, m, jacobian, hessian);

    std::vector<int> rowsOfColumn(idx(ny), 0);
    std::vector<bool> inHessian(idx(ny), false);
    for (const JacobianEntry& e : jacobian) rowsOfColumn[idx(e.col)]++;
    for (const JacobianEntry& e : hessian) inHessian[idx(e.row)] = inHessian[idx(e.col)] = true;
    const auto slack = [&](int col) { return rowsOfColumn[idx(col)] == 1 && !inHessian[idx(col)]; };
    const auto waits = [&](int col) { return !ownDiagonal[idx(col)]; };

    // What each row waits for: its ordinary variables (counted down as they go), else (a row whose
    // only variables wait themselves) those.
    std::vector<int> pending(idx(m), 0);
    std::vector<std::vector<int>> rowsOf(idx(ny));
    for (int r = 0; r < m; ++r) {
        int ordinary = 0;
        for (int col : adjacent[idx(ny + r)])
            if (!waits(col) && !slack(col)) ++ordinary;
        const bool onOrdinary = ordinary > 0;
        for (int col : adjacent[idx(ny + r)])
            if (onOrdinary ? (!waits(col) && !slack(col)) : waits(col)) {
                rowsOf[idx(col)].push_back(r);
                ++pending[idx(r)];
            }
    }

    std::vector<std::vector<int>> givesDiagonal(idx(m));
    for (size_t e = 0; e < jacobian.size(); ++e)
        if (jacobianNonzero[e]) givesDiagonal[idx(jacobian[e].row)].push_back(jacobian[e].col);

    std::vector<bool> ready(idx(n), false), eliminated(idx(n), false);
    std::set<std::pair<int, int>> candidates;  // (neighbours left, unknown)
    const auto degree = [&](int u) { return static_cast<int>(adjacent[idx(u)].size()); };
    const auto makeReady = [&](int u) {
        if (ready[idx(u)] || eliminated[idx(u)]) return;
        ready[idx(u)] = true;
        candidates.emplace(degree(u), u);
    };
    for (int i = 0; i < ny; ++i)
        if (!waits(i)) makeReady(i);
    for (int r = 0; r < m; ++r)
        if (pending[idx(r)] == 0) makeReady(ny + r);

    std::vector<int> position(idx(n), -1);
    std::vector<int> merged;
    for (int next = 0; next < n; ++next) {
        int p = -1;
        if (!candidates.empty()) {
            p = candidates.begin()->second;
            candidates.erase(candidates.begin());
        } else {
            // Nothing the rules allow (a cycle of waiting unknowns): the fewest neighbours of all.
            for (int u = 0; u < n; ++u)
                if (!eliminated[idx(u)] && (p < 0 || degree(u) < degree(p))) p = u;
        }
        eliminated[idx(p)] = true;
        position[idx(p)] = next;
        // The fill: p's neighbours become one clique.
        const std::vector<int> neighbours = std::move(adjacent[idx(p)]);
        adjacent[idx(p)].clear();
        for (int a : neighbours) {
            std::vector<int>& list = adjacent[idx(a)];
            const bool listed = ready[idx(a)];
            if (listed) candidates.erase({degree(a), a});
            merged.clear();
            std::set_union(list.begin(), list.end(), neighbours.begin(), neighbours.end(), std::back_inserter(merged));
            merged.erase(std::remove_if(merged.begin(), merged.end(), [&](int u) { return u == a || u == p; }), merged.end());
            list.swap(merged);
            if (listed) candidates.emplace(degree(a), a);
        }
        if (p < ny) {
            for (int r : rowsOf[idx(p)])
                if (--pending[idx(r)] == 0) makeReady(ny + r);
        } else {
            // A row eliminated gives every waiting variable it holds a nonzero coefficient of a
            // positive diagonal (a coefficient zero at the start, like a holding force's derivative
            // along the velocity at rest, gives nothing).
            for (int col : givesDiagonal[idx(p - ny)])
                if (waits(col)) makeReady(col);
        }
    }
    return position;
}

}  // namespace variplan
