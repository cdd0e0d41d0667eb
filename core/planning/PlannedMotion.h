#pragma once
// The planned motion between its samples: on interval k the planner's motion has the constant
// acceleration v_k, so p(t) = p_k + w_k tau + v_k tau^2 / 2 with tau = t - t_k. The window's player
// and the animation export show the robot at any time t, not only at the samples.

#include "planning/TimeEnergyProblem.h"

#include <cstddef>
#include <vector>

namespace variplan {

/// The state at time t (s), clamped to [0, T]: p and w from the interval's constant acceleration, v
/// that acceleration; tau, cost, power and work are the interval's first sample's (not the plan's at
/// t). `interval`: receives k. `samples` must not be empty.
PlannedSample plannedStateAt(const std::vector<PlannedSample>& samples, double t, std::size_t* interval = nullptr);

/// Frames of an animation of `duration` seconds at `fps` frames per second: frame k shows time
/// min(k / fps, duration) (animationFrameTime), so the last frame is the end itself: ceil(T fps) + 1
/// frames (at least one).
int animationFrameCount(double duration, double fps);
double animationFrameTime(int k, double fps, double duration);

}  // namespace variplan
