#include "planning/Reachability.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace variplan {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

/// p a + r b <= s.
struct HalfPlane {
    double p, r, s;
};

void addRow(const PathRow& row, std::vector<HalfPlane>& out)
{
    const double r = row.bCoefficient;
    if (row.upper < kInf) out.push_back({row.aCoefficient, r, row.upper});
    if (row.lower > -kInf) out.push_back({-row.aCoefficient, -r, -row.lower});
}

/// The b interval of {(a, b) : every half-plane} (a eliminated), within [0, cap]; lower > upper
/// when empty.
void projectOntoB(const std::vector<HalfPlane>& planes, double& lower, double& upper)
{
    lower = 0.0;
    upper = kUnboundedPathSpeed;
    auto bound = [&](double alpha, double beta) {  // alpha b <= beta
        if (alpha > 0) upper = std::min(upper, beta / alpha);
        else if (alpha < 0) lower = std::max(lower, beta / alpha);
        else if (beta < 0) lower = kInf;  // 0 <= beta violated: empty
    };
    for (const HalfPlane& h : planes)
        if (h.p == 0.0) bound(h.r, h.s);
    for (const HalfPlane& up : planes) {
        if (!(up.p > 0.0)) continue;
        for (const HalfPlane& down : planes) {
            if (!(down.p < 0.0)) continue;
            // (-p_down) * up + p_up * down: the a terms cancel.
            bound(-down.p * up.r + up.p * down.r, -down.p * up.s + up.p * down.s);
        }
    }
}

bool emptyInterval(double lower, double upper)
{
    return lower > upper + 1e-9 * std::max(1.0, std::abs(upper));
}
}  // namespace

double pathTravelTime(const PathTimingGrid& grid, const Eigen::VectorXd& b)
{
    double t = 0.0;
    for (int i = 0; i + 1 < grid.knots(); ++i) {
        const double speeds = std::sqrt(std::max(b[i], 0.0)) + std::sqrt(std::max(b[i + 1], 0.0));
        t += speeds > 0 ? 2.0 * grid.ds(i) / speeds : std::numeric_limits<double>::infinity();  // at rest at both ends: never
    }
    return t;
}

ReachabilityResult timeOptimalByReachability(const PathTimingGrid& grid)
{
    const int n = grid.knots();
    ReachabilityResult r;
    r.b = Eigen::VectorXd::Zero(n);
    r.controllableLower = Eigen::VectorXd::Zero(n);
    r.controllableUpper = Eigen::VectorXd::Zero(n);
    r.maximumVelocity.resize(n);

    // Interval i's half-planes on (a_i, b_i); each knot's own rows give the maximum velocity curve.
    std::vector<std::vector<HalfPlane>> planes(static_cast<std::size_t>(n - 1));
    for (int i = 0; i + 1 < n; ++i)
        for (const PathRow& row : grid.intervalRows[static_cast<std::size_t>(i)]) addRow(row, planes[static_cast<std::size_t>(i)]);
    for (int i = 0; i < n; ++i) {
        std::vector<HalfPlane> own;
        for (const PathRow& row : grid.rows[static_cast<std::size_t>(i)]) addRow(row, own);
        double lo = 0.0, hi = 0.0;
        projectOntoB(own, lo, hi);
        r.maximumVelocity[i] = emptyInterval(lo, hi) ? 0.0 : (hi >= kUnboundedPathSpeed ? kInf : hi);
    }

    auto fail = [&](int knot, const std::string& why) {
        r.feasible = false;
        r.failedKnot = knot;
        r.message = why;
        return r;
    };
    // The ends first: at rest there (b = 0), some a must keep the end knot's own limits, or no
    // timing can start (stop); said of the end itself rather than of the knot where the backward
    // pass would find its set empty.
    for (const int end : {0, n - 1}) {
        std::vector<HalfPlane> own;
        for (const PathRow& row : grid.rows[static_cast<std::size_t>(end)]) addRow(row, own);
        double lo = 0.0, hi = 0.0;
        projectOntoB(own, lo, hi);
        if (emptyInterval(lo, 0.0) || emptyInterval(lo, hi))
            return fail(end, end == 0 ? "no timing keeps every limit at path point 0: the arm cannot leave the start at rest "
                                        "(its static load, or what accelerating takes, is beyond a limit there)"
                                      : "no timing keeps every limit at path point " + std::to_string(end) +
                                            ": the arm cannot stop at the end of the path (its static load, or what "
                                            "braking takes, is beyond a limit there)");
    }
    // Backward: the controllable sets, from the target at rest.
    for (int i = n - 2; i >= 0; --i) {
        // The interval's own half-planes and, for the projection only, the next knot's set.
        std::vector<HalfPlane>& p = planes[static_cast<std::size_t>(i)];
        const double twoDs = 2.0 * grid.ds(i);
        p.push_back({twoDs, 1.0, r.controllableUpper[i + 1]});
        p.push_back({-twoDs, -1.0, -r.controllableLower[i + 1]});
        double lo = 0.0, hi = 0.0;
        projectOntoB(p, lo, hi);
        p.resize(p.size() - 2);
        if (emptyInterval(lo, hi)) {
            // The planning layer sits below io/ (and its format()): the message is put together here.
            std::ostringstream text;
            text.setf(std::ios::fixed);
            text.precision(4);
            text << "no timing keeps every limit at path point " << i << " (s = " << grid.joints.s[i]
                 << " m): from there the path cannot be followed to its end and stopped within the limits";
            return fail(i, text.str());
        }
        r.controllableLower[i] = lo;
        r.controllableUpper[i] = std::max(lo, hi);
    }
    if (emptyInterval(r.controllableLower[0], 0.0))
        return fail(0, "no timing keeps every limit at path point 0: the arm cannot leave the start at rest (is the static "
                       "load above a torque limit there?)");

    // Forward: the largest admissible a at every knot.
    r.b[0] = 0.0;
    for (int i = 0; i + 1 < n; ++i) {
        const double bi = r.b[i], twoDs = 2.0 * grid.ds(i);
        double aHi = (r.controllableUpper[i + 1] - bi) / twoDs;
        double scale = 0.0;
        for (const HalfPlane& h : planes[static_cast<std::size_t>(i)]) scale = std::max(scale, std::abs(h.p));
        for (const HalfPlane& h : planes[static_cast<std::size_t>(i)])
            if (h.p > 1e-12 * scale) aHi = std::min(aHi, (h.s - h.r * bi) / h.p);
        r.b[i + 1] = std::clamp(bi + twoDs * aHi, r.controllableLower[i + 1], r.controllableUpper[i + 1]);
    }
    r.b[n - 1] = 0.0;
    for (int i = 0; i < n; ++i)
        if (r.b[i] >= kUnboundedPathSpeed * (1 - 1e-12))
            return fail(i, "nothing bounds the path speed at path point " + std::to_string(i) + ": set a joint speed limit");
    r.feasible = true;
    return r;
}

}  // namespace variplan
