#include "parallel/PathIkResult.h"

#include <algorithm>
#include <cstdio>

namespace variplan {

std::size_t PathIkResult::count(IkStatus status) const
{
    return static_cast<std::size_t>(std::count_if(points.begin(), points.end(),
                                                  [&](const PointRecord& p) { return p.status == status; }));
}

long long PathIkResult::totalIterations() const
{
    long long total = 0;
    for (const auto& p : points) total += p.iterations;
    return total;
}

std::size_t PathIkResult::countOffThePath() const
{
    return static_cast<std::size_t>(std::count_if(points.begin(), points.end(), [this](const PointRecord& p) { return isOffThePath(p); }));
}

std::string PathIkResult::whyNotOnThePath(const std::string& consequence) const
{
    const auto some = [&](std::size_t k) { return std::to_string(k) + " of the IK path's " + std::to_string(size()) + (k == 1 ? " points is" : " points are"); };
    const auto first = [&](auto&& which) {
        const auto at = std::find_if(points.begin(), points.end(), which);
        char text[48];
        std::snprintf(text, sizeof text, "%.1e", at->error);
        return " (the first: point " + std::to_string(at - points.begin()) + ", " + text + " m off)";
    };
    if (const std::size_t k = count(IkStatus::NotSolved); k > 0)
        return some(k) + " not solved: " + consequence + "; solve the IK to the end first (it was cancelled or spent its iteration budget)";
    // A point out of reach by less than the off-the-path margin is reached as closely as a solved one.
    const auto outOfReach = [this](const PointRecord& p) { return p.status == IkStatus::Unreachable && beyondTheMargin(p); };
    if (const auto k = static_cast<std::size_t>(std::count_if(points.begin(), points.end(), outOfReach)); k > 0)
        return some(k) + " out of the arm's reach" + first(outOfReach) + ": " + consequence + "; bring the path within reach first";
    const auto off = [this](const PointRecord& p) { return isOffThePath(p); };
    if (const std::size_t k = countOffThePath(); k > 0)
        return some(k) + " over 100 x the tolerance from the path" + first(off) + ": " + consequence +
               "; solve the IK with a larger iteration budget or gain first";
    return {};
}

double PathIkResult::worstError() const
{
    double worst = 0.0;
    for (const auto& p : points)
        if (p.status != IkStatus::NotSolved) worst = std::max(worst, p.error);
    return worst;
}

double PathIkResult::largestJointStep(std::ptrdiff_t* atIndex) const
{
    double largest = 0.0;
    std::ptrdiff_t where = -1;
    for (std::size_t i = 1; i < points.size(); ++i) {
        if (points[i].status == IkStatus::NotSolved || points[i - 1].status == IkStatus::NotSolved)
            continue;
        const double step = (joints.col(static_cast<Eigen::Index>(i)) -
                             joints.col(static_cast<Eigen::Index>(i - 1))).cwiseAbs().maxCoeff();
        if (where < 0 || step > largest) {
            largest = step;
            where = static_cast<std::ptrdiff_t>(i);
        }
    }
    if (atIndex) *atIndex = where;
    return largest;
}

}  // namespace variplan
