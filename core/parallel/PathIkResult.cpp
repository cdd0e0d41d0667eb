#include "parallel/PathIkResult.h"

#include <algorithm>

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
    if (tolerance <= 0.0) return 0;
    std::size_t off = 0;
    for (const auto& p : points)
        if ((p.status == IkStatus::Converged || p.status == IkStatus::MaxIterations) && p.error > 100.0 * tolerance) ++off;
    return off;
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
