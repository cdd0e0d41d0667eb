#include "planning/PlannedMotion.h"

#include <algorithm>
#include <cmath>

namespace variplan {

PlannedSample plannedStateAt(const std::vector<PlannedSample>& samples, double t, std::size_t* interval)
{
    std::size_t k = 0;
    while (k + 1 < samples.size() && samples[k + 1].t <= t) ++k;
    const PlannedSample& s = samples[k];
    const double tau = k + 1 < samples.size() ? std::clamp(t - s.t, 0.0, s.h) : 0.0;
    PlannedSample state = s;
    state.t = s.t + tau;
    state.p = s.p + tau * s.w + 0.5 * tau * tau * s.v;
    state.w = s.w + tau * s.v;
    if (interval) *interval = k;
    return state;
}

int animationFrameCount(double duration, double fps)
{
    if (!(duration > 0.0) || !(fps > 0.0)) return 1;
    // A hair of slack: T = 1.0 s at 30 fps ends on frame 30 (t = T), not 31, despite rounding in T.
    return static_cast<int>(std::ceil(duration * fps * (1.0 - 1e-12))) + 1;
}

double animationFrameTime(int k, double fps, double duration) { return std::min(k / fps, duration); }

}  // namespace variplan
