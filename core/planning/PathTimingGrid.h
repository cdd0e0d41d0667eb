#pragma once
// Path-exact timing of the serial arm (Verscheure et al., IEEE TAC 2009; Pham and Pham, T-RO 2018):
// the joint path q(s) is fixed, s the Cartesian arc length along the drawn path (m), and only its
// timing is free. With b = s-dot^2 and a = s-ddot,
//   q-dot = q'(s) s-dot,   q-ddot = q'(s) a + q''(s) b,   tau = m(s) a + c(s) b + g(s),
// m = M q', c = M q'' + C(q, q') q', g = G(q): every limit is linear in (a, b). This grid holds
// those coefficients at the path points (the knots s_0 .. s_K) and every limit as a linear row
//   lower <= a_coefficient a + b_coefficient b <= upper
// at each point. a is constant on each interval (b is piecewise linear in s, b_{i+1} = b_i + 2 a_i ds_i)
// and interval i keeps knot i's rows at (a_i, b_i), the last interval the last knot's too (at rest):
// TOPP-RA's collocation. Measured on seed000-circle (docs/notebook/2026-12-18-path-timing.md), the
// time-optimal T moves by 0.17 % from 1000 to 2000 knots and by 0.044 % from 2000 to 4000 (second
// order); rows at both ends of every interval (safe at every knot on both sides) are 12 % slow at
// 1000 knots and converge at first order; rows at the midpoints converge at first order from below.
// Docs: docs/design.md, "Timing along the path".

#include "model/SerialArm.h"
#include "parallel/PathIkResult.h"
#include "path/JointPathSpline.h"
#include "path/Path.h"

#include <Eigen/Core>
#include <vector>

namespace variplan {

/// The Whittaker weight the IK's joints are smoothed with before timing (SmoothJointPath.h).
inline constexpr double kJointPathSmoothing = 1e3;

/// A joint step between consecutive path points larger than this (rad) is a change of IK branch,
/// not a path: the arm would have to reconfigure there.
inline constexpr double kMaxBranchStep = 1.5707963267948966;  // pi / 2

/// lower <= a_coefficient a + b_coefficient b <= upper (lower may be -inf, upper +inf).
struct PathRow {
    double aCoefficient = 0.0, bCoefficient = 0.0, lower = 0.0, upper = 0.0;
};

struct PathLimits {
    Eigen::VectorXd torqueLower, torqueUpper;  ///< N m, one per joint
    double maxJointSpeed = 0.0;         ///< rad/s for every joint, 0 = none
    double maxJointAcceleration = 0.0;  ///< rad/s^2 for every joint, 0 = none
};

/// Where an interval's rows hold (the comparison above); Collocation is the product's.
enum class PathDiscretisation { BothEnds, Collocation, Midpoint };

struct PathTimingGrid {
    JointPathSpline joints;            ///< q, q', q'' at the knots (s = arc length, m)
    Eigen::MatrixXd m, c, g;           ///< dof x knots: tau = m a + c b + g
    std::vector<std::vector<PathRow>> rows;  ///< per knot, every limit
    /// Per interval j, its rows on (a_j, b_j) (the knot rows moved to where they hold: a row at
    /// b_j + theta 2 ds_j a_j has a coefficient p + theta 2 ds_j r).
    std::vector<std::vector<PathRow>> intervalRows;
    PathLimits limits;
    /// The IK grid's joint smoothing (SmoothJointPath.h): its largest change of a joint (rad) and the
    /// largest distance of the end effector from its path point afterwards (m); 0 for a given joint path.
    double smoothingChange = 0.0, smoothingError = 0.0;

    int dof() const { return static_cast<int>(m.rows()); }
    int knots() const { return static_cast<int>(m.cols()); }
    double ds(int i) const { return joints.s[i + 1] - joints.s[i]; }
    /// The interval whose a a sample at knot i reports (the one that starts there; the last knot: the one that ends there).
    int sampleInterval(int i) const { return i < knots() - 1 ? i : knots() - 2; }
};

/// Visits every row an interval keeps: visit(interval, row, a_j, b_j) for the profile b
/// (s-dot^2 at every knot).
template <class Visit>
void forEachIntervalRow(const PathTimingGrid& grid, const Eigen::VectorXd& b, Visit&& visit)
{
    for (int j = 0; j + 1 < grid.knots(); ++j) {
        const double a = (b[j + 1] - b[j]) / (2.0 * grid.ds(j));
        for (const PathRow& row : grid.intervalRows[static_cast<std::size_t>(j)]) visit(j, row, a, b[j]);
    }
}

/// The largest excess of any row over its bounds for the profile b (and of b below 0).
double pathRowViolation(const PathTimingGrid& grid, const Eigen::VectorXd& b);

/// The grid along the arm's solved IK path: knots at the path points in order (a closed path is
/// timed from its first point to its last; the closing segment is not travelled), the joints
/// smoothed with weight `smoothing` and put back on the path (SmoothJointPath.h; 0: as solved). Throws
/// std::invalid_argument when a point is unsolved, two points coincide, or the IK changes branch
/// between two points (a joint steps by more than kMaxBranchStep), naming the points.
PathTimingGrid pathTimingGrid(const SerialArm& arm, const Path& path, const PathIkResult& ik, const PathLimits& limits,
                              double smoothing = kJointPathSmoothing, PathDiscretisation scheme = PathDiscretisation::Collocation);
/// The grid of any joint path: configurations q (dof x knots) at arc lengths s (m, increasing).
PathTimingGrid pathTimingGrid(const SerialArm& arm, const Eigen::VectorXd& s, const Eigen::MatrixXd& q, const PathLimits& limits,
                              PathDiscretisation scheme = PathDiscretisation::Collocation);


}  // namespace variplan
