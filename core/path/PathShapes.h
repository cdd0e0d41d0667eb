#pragma once
// Parametric path shapes, all anticlockwise, and the parallel variational-IK paper's three experiment trajectories.

#include "path/Path.h"

namespace variplan {

/// Axis-aligned square; starts at the middle of its right edge and runs anticlockwise.
Path squarePath(const Point2& centre, double side, std::size_t count);
/// Square rotated by 45 degrees (vertices right, top, left, bottom); starts at its right vertex.
Path lozengePath(const Point2& centre, double side, std::size_t count);
/// Circle starting at angle `startAngle` (rad, 0 = rightmost point), anticlockwise.
Path circlePath(const Point2& centre, double radius, std::size_t count, double startAngle = 0.0);
/// Straight line from `from` to `to`, both ends included.
Path linePath(const Point2& from, const Point2& to, std::size_t count);
/// Polyline or polygon through `vertices`, resampled by arc length.
Path polylinePath(const std::vector<Point2>& vertices, std::size_t count, bool closed);

/// The parallel variational-IK paper section V, 1000 points each, first point (0.5, 0.5) m:
/// square side 0.25 m centred (0.375, 0.5); lozenge side 0.25 sqrt 2 m centred (0.25, 0.5);
/// circle radius 0.2 m centred (0.3, 0.5).
Path seedSquare(std::size_t count = 1000);
Path seedLozenge(std::size_t count = 1000);
Path seedCircle(std::size_t count = 1000);

}  // namespace variplan
