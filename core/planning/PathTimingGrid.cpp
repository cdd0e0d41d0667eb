#include "planning/PathTimingGrid.h"

#include "dynamics/SerialArmDynamics.h"
#include "planning/SmoothJointPath.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace variplan {

double pathRowViolation(const PathTimingGrid& grid, const Eigen::VectorXd& b)
{
    double worst = std::max(0.0, -b.minCoeff());
    forEachIntervalRow(grid, b, [&](int, const PathRow& row, double a, double bk) {
        const double v = row.aCoefficient * a + row.bCoefficient * bk;
        worst = std::max({worst, row.lower - v, v - row.upper});
    });
    return worst;
}

PathTimingGrid pathTimingGrid(const SerialArm& arm, const Path& path, const PathIkResult& ik, const PathLimits& limits,
                              double smoothing, PathDiscretisation scheme)
{
    const std::size_t n = ik.size();
    if (n < 3) throw std::invalid_argument("timing along the path needs at least three path points");
    if (path.size() != n) throw std::invalid_argument("the IK result and the path differ in size");
    if (const std::string why = ik.whyNotOnThePath("the timing would leave the path there"); !why.empty()) throw std::invalid_argument(why);
    Eigen::VectorXd s(static_cast<Eigen::Index>(n));
    s[0] = 0.0;
    for (std::size_t i = 1; i < n; ++i) {
        s[static_cast<Eigen::Index>(i)] = s[static_cast<Eigen::Index>(i - 1)] + (path.points[i] - path.points[i - 1]).norm();
        const double step = (ik.joints.col(static_cast<Eigen::Index>(i)) - ik.joints.col(static_cast<Eigen::Index>(i - 1))).cwiseAbs().maxCoeff();
        if (step > kMaxBranchStep)
            throw std::invalid_argument("the IK changes branch between path points " + std::to_string(i - 1) + " and " + std::to_string(i) +
                                        " (a joint steps by " + std::to_string(step) + " rad): the path cannot be followed there without a reconfiguration");
    }

    const SmoothedJointPath smooth = smoothJointPathOnPath(arm, path, ik.joints, smoothing);
    PathTimingGrid grid = pathTimingGrid(arm, s, smooth.joints, limits, scheme);
    grid.smoothingChange = smooth.largestChange;
    grid.smoothingError = smooth.largestError;
    return grid;
}

namespace {
/// tau = m a + c b + g at a configuration q with path derivatives q', q''.
void pathCoefficients(const SerialArm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const Eigen::VectorXd& ddq,
                      Eigen::VectorXd& m, Eigen::VectorXd& c, Eigen::VectorXd& g)
{
    // tau(q, q' s-dot, q' a + q'' b) = M q' a + (M q'' + C(q, q') q') b + G: the Coriolis and
    // centripetal terms are quadratic in the joint rates, so C(q, q' s-dot) q' s-dot = C(q, q') q' b.
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(q.size());
    m = inverseDynamics(arm, q, zero, dq, false);
    c = inverseDynamics(arm, q, dq, ddq, false);
    g = serialGravity(arm, q);
}

/// Every limit at one place of the path, as rows on (a, b).
std::vector<PathRow> limitRows(const Eigen::VectorXd& m, const Eigen::VectorXd& c, const Eigen::VectorXd& g, const Eigen::VectorXd& dq,
                               const Eigen::VectorXd& ddq, const PathLimits& limits)
{
    const double inf = std::numeric_limits<double>::infinity();
    std::vector<PathRow> rows;
    for (Eigen::Index j = 0; j < m.size(); ++j) rows.push_back({m[j], c[j], limits.torqueLower[j] - g[j], limits.torqueUpper[j] - g[j]});
    if (limits.maxJointSpeed > 0)  // q'_j^2 b <= v^2
        for (Eigen::Index j = 0; j < m.size(); ++j) rows.push_back({0.0, dq[j] * dq[j], -inf, limits.maxJointSpeed * limits.maxJointSpeed});
    if (limits.maxJointAcceleration > 0)
        for (Eigen::Index j = 0; j < m.size(); ++j)
            rows.push_back({dq[j], ddq[j], -limits.maxJointAcceleration, limits.maxJointAcceleration});
    return rows;
}

/// The row at b_j + theta 2 ds a_j as a row on (a_j, b_j).
PathRow movedTo(PathRow row, double theta, double ds)
{
    row.aCoefficient += theta * 2.0 * ds * row.bCoefficient;
    return row;
}
}  // namespace

PathTimingGrid pathTimingGrid(const SerialArm& arm, const Eigen::VectorXd& s, const Eigen::MatrixXd& joints, const PathLimits& limits,
                              PathDiscretisation scheme)
{
    const int dof = arm.dof();
    if (limits.torqueLower.size() != dof || limits.torqueUpper.size() != dof)
        throw std::invalid_argument("torque_limit: one limit per joint expected");
    if (joints.rows() != dof) throw std::invalid_argument("the joint path has the wrong number of joints");
    if (s.size() < 3) throw std::invalid_argument("timing along the path needs at least three path points");
    PathTimingGrid grid;
    grid.limits = limits;
    grid.joints = JointPathSpline::through(s, joints);
    const Eigen::Index K = s.size();
    grid.m.resize(dof, K);
    grid.c.resize(dof, K);
    grid.g.resize(dof, K);
    grid.rows.resize(static_cast<std::size_t>(K));
    for (Eigen::Index i = 0; i < K; ++i) {
        const Eigen::VectorXd q = grid.joints.q.col(i), dq = grid.joints.firstDerivative.col(i), ddq = grid.joints.secondDerivative.col(i);
        Eigen::VectorXd m, c, g;
        pathCoefficients(arm, q, dq, ddq, m, c, g);
        grid.m.col(i) = m;
        grid.c.col(i) = c;
        grid.g.col(i) = g;
        grid.rows[static_cast<std::size_t>(i)] = limitRows(m, c, g, dq, ddq, limits);
    }
    grid.intervalRows.resize(static_cast<std::size_t>(K - 1));
    for (Eigen::Index j = 0; j + 1 < K; ++j) {
        std::vector<PathRow>& out = grid.intervalRows[static_cast<std::size_t>(j)];
        const double ds = grid.ds(static_cast<int>(j));
        auto addKnot = [&](Eigen::Index knot, double theta) {
            for (const PathRow& row : grid.rows[static_cast<std::size_t>(knot)]) out.push_back(movedTo(row, theta, ds));
        };
        if (scheme == PathDiscretisation::BothEnds) {
            addKnot(j, 0.0);
            addKnot(j + 1, 1.0);
            continue;
        }
        if (scheme == PathDiscretisation::Collocation) {
            addKnot(j, 0.0);
            if (j + 2 == K) addKnot(j + 1, 1.0);
            continue;
        }
        // Midpoint: the limits where the interval's mean speed is, with the spline's q', q'' there;
        // and at the two ends of the path, where the arm starts and stops (b = 0).
        const double mid = 0.5 * (grid.joints.s[j] + grid.joints.s[j + 1]);
        Eigen::VectorXd q, dq, ddq, m, c, g;
        grid.joints.evaluate(mid, q, &dq, &ddq);
        pathCoefficients(arm, q, dq, ddq, m, c, g);
        for (const PathRow& row : limitRows(m, c, g, dq, ddq, limits)) out.push_back(movedTo(row, 0.5, ds));
        if (j == 0) addKnot(0, 0.0);
        if (j + 2 == K) addKnot(j + 1, 1.0);
    }
    return grid;
}

}  // namespace variplan
