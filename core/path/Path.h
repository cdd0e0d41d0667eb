#pragma once
// A Cartesian reference path: an ordered list of points (m) for the end effector.
// Paths may contain unreachable points: reporting them is the IK solver's job, not the loader's.

#include "model/Kinematics.h"

#include <cmath>
#include <string>
#include <vector>

namespace variplan {

/// The most points a path may have: 4 x 10^6 points take ~420 MB solved (88 bytes of result and
/// 16 of reference per point) and ~640 MB as a joints CSV; a larger count is an error naming the
/// field or file, not an exhausted machine.
inline constexpr int kMaxPathPoints = 4000000;
/// The most joint values a solve holds (links x points, 8 bytes each: 400 MB): a 1000-link arm on a
/// 4 x 10^6-point path would need 32 GB. PathIkSolver refuses more, naming both sizes.
inline constexpr long long kMaxJointValues = 50000000;
/// The farthest a path's point may lie from the origin in x or y (m): beyond it a segment's length
/// squared overflows long before (1e155 m), and the resampling then made NaN points that crashed the
/// IK's workers. The longest arm the editors take (1000 links of <= 100 m) reaches a tenth of it.
inline constexpr double kMaxPathCoordinate = 1e6;
/// Whether a point's coordinates are finite and within kMaxPathCoordinate.
inline bool withinPathRange(const Point2& p) { return p.allFinite() && p.cwiseAbs().maxCoeff() <= kMaxPathCoordinate; }
/// Whether a square, lozenge or circle of `size` (side or radius) about `centre` stays within it
/// (its farthest point is nearer than |centre| + size in x and in y).
inline bool shapeWithinPathRange(const Point2& centre, double size)
{
    return withinPathRange(centre) && std::isfinite(size) && centre.cwiseAbs().maxCoeff() + size <= kMaxPathCoordinate;
}

struct Path {
    std::string name;
    std::vector<Point2> points;
    bool closed = false;  ///< the shape returns to its start (the last point is not repeated)

    std::size_t size() const { return points.size(); }
    /// Length along the points in order (closing segment included when closed).
    double length() const;
};

/// Resample a polyline through `vertices` to `count` points equally spaced by arc length.
/// Open: the first and last vertex are kept (count >= 2). Closed: point i sits at arc length
/// i L / count from the first vertex and the start is not repeated (count >= 1).
/// Zero-length segments are skipped; throws std::invalid_argument on bad input.
std::vector<Point2> resampleByArcLength(const std::vector<Point2>& vertices, std::size_t count,
                                        bool closed);

}  // namespace variplan
