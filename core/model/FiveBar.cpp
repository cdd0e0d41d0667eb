#include "model/FiveBar.h"

#include "common/ValidationReport.h"

#include <limits>
#include <stdexcept>

namespace variplan {

void FiveBar::collectIssues(ValidationReport& r) const
{
    auto positive = [&r](const char* key, double v) {
        if (!(v > 0.0) || !std::isfinite(v)) r.add(key, std::string(key) + ": must be positive and finite");
    };
    auto nonNegative = [&r](const char* key, double v) {
        if (!(v >= 0.0) || !std::isfinite(v)) r.add(key, std::string(key) + ": must be zero or positive");
    };
    positive("base_half_width", baseHalfWidth);
    positive("proximal_length", proximalLength);
    positive("distal_length", distalLength);
    nonNegative("proximal_mass", proximalMass);
    nonNegative("distal_mass", distalMass);
    nonNegative("rotor_inertia", rotorInertia);
    nonNegative("end_effector_mass", endEffectorMass);
    if (!std::isfinite(gravity)) r.add("gravity", "gravity: must be finite");
    for (int i = 0; i < 2; ++i) {
        const std::string at = "[" + std::to_string(i) + "]";
        if (!(torqueMin[i] < torqueMax[i]) || !std::isfinite(torqueMin[i]) || !std::isfinite(torqueMax[i]))
            r.add("torque_max" + at, "torque_max" + at + ": must exceed torque_min" + at + " (both finite)");
    }
    if (!(xMin < xMax)) r.add("workspace.x_max", "workspace.x_max: must exceed x_min");
    if (!(yMin < yMax)) r.add("workspace.y_max", "workspace.y_max: must exceed y_min");
}

std::string workingModeString(const std::array<int, 2>& e)
{
    return std::string(1, e[0] > 0 ? '+' : '-') + (e[1] > 0 ? '+' : '-');
}

std::array<int, 2> workingModeFromString(const std::string& m)
{
    if (m.size() != 2 || (m[0] != '+' && m[0] != '-') || (m[1] != '+' && m[1] != '-'))
        throw std::invalid_argument("expected \"+-\" (both elbows out), \"-+\", \"++\" or \"--\", got \"" + m + "\"");
    return {{m[0] == '+' ? 1 : -1, m[1] == '+' ? 1 : -1}};
}

std::optional<std::array<Point2, 2>> fiveBarElbows(const FiveBar& bar, const Point2& p)
{
    std::array<Point2, 2> out;
    for (int i = 0; i < 2; ++i) {
        const FiveBarLeg<double> leg = fiveBarLeg<double>(bar, i, Eigen::Vector2d(p.x(), p.y()));
        if (!std::isfinite(leg.linkSine)) return std::nullopt;
        out[static_cast<std::size_t>(i)] = bar.base(i) + bar.proximalLength * Point2(leg.u(0), leg.u(1));
    }
    return out;
}

std::optional<Eigen::Vector2d> fiveBarInverseKinematics(const FiveBar& bar, const Point2& p)
{
    Eigen::Vector2d theta;
    for (int i = 0; i < 2; ++i) {
        const FiveBarLeg<double> leg = fiveBarLeg<double>(bar, i, Eigen::Vector2d(p.x(), p.y()));
        if (!std::isfinite(leg.linkSine)) return std::nullopt;
        theta[i] = std::atan2(leg.u(1), leg.u(0));
    }
    return theta;
}

std::optional<Point2> fiveBarForwardKinematics(const FiveBar& bar, const Eigen::Vector2d& theta)
{
    // P on both circles of radius l2 about the elbows, on the side the assembly mode names.
    const double l1 = bar.proximalLength, l2 = bar.distalLength;
    const Point2 b1 = bar.base(0) + l1 * Point2(std::cos(theta[0]), std::sin(theta[0]));
    const Point2 b2 = bar.base(1) + l1 * Point2(std::cos(theta[1]), std::sin(theta[1]));
    const Point2 c = b2 - b1;
    const double half = 0.5 * c.norm();
    if (!(half > 0.0) || half > l2) return std::nullopt;
    const double h = std::sqrt(l2 * l2 - half * half);
    const Point2 n = Point2(-c.y(), c.x()) / c.norm();
    // e_1 x e_2 = (M + s h n - B1) x (M + s h n - B2) = s h |c|: its sign is s.
    return Point2(0.5 * (b1 + b2) + static_cast<double>(bar.assembly) * h * n);
}

FiveBarMargins fiveBarMargins(const FiveBar& bar, const Point2& p)
{
    const Eigen::Vector2d x(p.x(), p.y());
    const FiveBarLeg<double> l1 = fiveBarLeg<double>(bar, 0, x), l2 = fiveBarLeg<double>(bar, 1, x);
    const double d2 = bar.distalLength * bar.distalLength;
    return {{l1.linkSine, l2.linkSine}, bar.assembly * cross2<double>(l1.e, l2.e) / d2};
}

}  // namespace variplan
