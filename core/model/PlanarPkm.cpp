#include "model/PlanarPkm.h"

#include "model/SerialArm.h"
#include "common/ValidationReport.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace variplan {

double BallscrewActuator::reflectedMass() const
{
    const double k = 2.0 * std::numbers::pi / pitch;
    return k * k * (screwInertia + gearRatio * gearRatio * motorInertia);
}

double BallscrewActuator::reflectedDamping() const
{
    const double k = 2.0 * std::numbers::pi / pitch;
    return k * k * (screwDamping + gearRatio * gearRatio * motorDamping);
}

namespace {
void positiveField(ValidationReport& report, double v, const std::string& field)
{
    if (!(v > 0.0) || !std::isfinite(v)) report.add(field, field + " must be > 0");
}
void nonNegativeField(ValidationReport& report, double v, const std::string& field)
{
    if (!(v >= 0.0) || !std::isfinite(v)) report.add(field, field + " must be >= 0");
}
}  // namespace

void BallscrewActuator::collectIssues(ValidationReport& report) const
{
    positiveField(report, pitch, "actuator.pitch");
    positiveField(report, gearRatio, "actuator.gear_ratio");
    nonNegativeField(report, screwInertia, "actuator.screw_inertia");
    nonNegativeField(report, motorInertia, "actuator.motor_inertia");
    nonNegativeField(report, screwDamping, "actuator.screw_damping");
    nonNegativeField(report, motorDamping, "actuator.motor_damping");
}

void PrismaticFriction::collectIssues(ValidationReport& report) const
{
    nonNegativeField(report, viscous, "friction.viscous");
    nonNegativeField(report, coulomb, "friction.coulomb");
    positiveField(report, smoothing, "friction.smoothing");
}

void PlanarPkm::validate() const
{
    ValidationReport report;
    collectIssues(report);
    report.throwIfAny();
}

void PlanarPkm::collectIssues(ValidationReport& report) const
{
    // Upper limits too (SerialArm.h): absurd sizes get a clear error, not a solve without meaning.
    auto length = [&](double v, const char* field) {
        if (!(v > 0.0) || !std::isfinite(v)) report.add(field, std::string(field) + " must be > 0");
        else if (v > kMaxLinkLength) report.add(field, std::string(field) + " must be <= 100 m");
    };
    auto mass = [&](double v, const char* field) {
        if (!(v > 0.0) || !std::isfinite(v)) report.add(field, std::string(field) + " must be > 0");
        else if (v > kMaxMass) report.add(field, std::string(field) + " must be <= 1e6 kg");
    };
    length(baseHalfWidth, "R");
    length(platformHalfWidth, "r");
    // The legs are parallel where dx_1 = dx_2, i.e. everywhere when R = r: a machine singular at
    // every position (its forces are infinite; found by the planning-scenario fuzzer).
    if (std::abs(baseHalfWidth - platformHalfWidth) <= 1e-9 * std::max(baseHalfWidth, platformHalfWidth))
        report.add("R", "R must differ from r: with R = r the legs are parallel at every position (a type-2 singularity everywhere)");
    length(legLength, "L");
    mass(endEffectorMass, "end_effector_mass");
    mass(legMass, "leg_mass");
    mass(sliderMass, "slider_mass");
    if (!std::isfinite(gravity)) report.add("gravity", "gravity must be finite");
    else if (std::abs(gravity) > kMaxGravity) report.add("gravity", "gravity must be within ±1000 m/s^2");
    actuator.collectIssues(report);
    friction.collectIssues(report);
    if (!(workspace.xMin < workspace.xMax)) report.add("workspace.x_min", "workspace: x_min must be below x_max");
    else if (report.ok()) {
        // Leg i reaches its rail while |dx_i| < L; |dx_i| is largest at the box's sides. Beyond, the
        // machine has no configuration (and its model no value): the planner may go anywhere in the box.
        const Eigen::Vector2d left = legOffsets(*this, {workspace.xMin, 0.0}), right = legOffsets(*this, {workspace.xMax, 0.0});
        if (std::max({std::abs(left[0]), std::abs(left[1]), std::abs(right[0]), std::abs(right[1])}) >= legLength) {
            char l[32];
            std::snprintf(l, sizeof l, "%.6g", legLength);
            const std::string why = "the legs (L = " + std::string(l) + " m) cannot reach their rails across x_min .. x_max";
            // Under both fields either of which mends it (a user who shortened L saw only
            // "Workspace x min" marked, and read it as the workspace's fault).
            report.add("L", "L: " + why + " (a longer leg or a narrower workspace)");
            report.add(std::abs(left[0]) >= legLength || std::abs(left[1]) >= legLength ? "workspace.x_min" : "workspace.x_max",
                       "workspace: " + why);
        }
    }
    if (!(workspace.yMin < workspace.yMax)) report.add("workspace.y_min", "workspace: y_min must be below y_max");
    for (int i = 0; i < 2; ++i)
        if (!(forceMin[i] < forceMax[i]))
            report.add("force_min[" + std::to_string(i) + "]", "force_min[" + std::to_string(i) + "] must be below force_max");
}

Eigen::Vector2d legOffsets(const PlanarPkm& pkm, const Point2& p)
{
    const double d = pkm.platformHalfWidth - pkm.baseHalfWidth;
    return {p.x() + d, p.x() - d};
}

std::optional<Eigen::Vector2d> sliderPositions(const PlanarPkm& pkm, const Point2& p)
{
    const Eigen::Vector2d dx = legOffsets(pkm, p);
    const double l2 = pkm.legLength * pkm.legLength;
    Eigen::Vector2d y;
    for (int i = 0; i < 2; ++i) {
        const double s2 = l2 - dx[i] * dx[i];
        if (!(s2 > 0.0)) return std::nullopt;
        y[i] = p.y() + std::sqrt(s2);
    }
    return y;
}

std::optional<Point2> planarPkmForwardKinematics(const PlanarPkm& pkm, const Eigen::Vector2d& sliders)
{
    // Both platform joints lie on a circle of radius L around their slider; shifting the circles
    // by the platform offsets gives two circles through the EE: centres C_i = (+-(R - r), y_i).
    const double c = pkm.baseHalfWidth - pkm.platformHalfWidth;
    const Point2 c1(c, sliders[0]), c2(-c, sliders[1]);
    const Point2 d = c2 - c1;
    const double dist = d.norm();
    const double L = pkm.legLength;
    if (dist == 0.0 || dist > 2.0 * L) return std::nullopt;
    const Point2 mid = c1 + 0.5 * d;
    const double h = std::sqrt(std::max(0.0, L * L - 0.25 * dist * dist));
    const Point2 n(-d.y() / dist, d.x() / dist);
    const Point2 a = mid + h * n, b = mid - h * n;
    return a.y() < b.y() ? a : b;  // the EE hangs below the sliders
}

Eigen::Matrix2d planarPkmInverseJacobian(const PlanarPkm& pkm, const Point2& p)
{
    const Eigen::Vector2d dx = legOffsets(pkm, p);
    const double l2 = pkm.legLength * pkm.legLength;
    Eigen::Matrix2d j;
    for (int i = 0; i < 2; ++i) {
        const double s = std::sqrt(std::max(0.0, l2 - dx[i] * dx[i]));
        j(i, 0) = -dx[i] / s;
        j(i, 1) = 1.0;
    }
    return j;
}

SingularityMargins singularityMargins(const PlanarPkm& pkm, const Point2& p)
{
    const Eigen::Vector2d dx = legOffsets(pkm, p);
    const double L = pkm.legLength;
    Eigen::Vector2d s;
    for (int i = 0; i < 2; ++i) s[i] = std::sqrt(std::max(0.0, L * L - dx[i] * dx[i]));
    return {std::min(s[0], s[1]) / L, std::abs(dx[0] * s[1] - dx[1] * s[0]) / (L * L),
            std::abs(std::abs(p.x()) + pkm.platformHalfWidth - pkm.baseHalfWidth) / L};
}

std::string toString(Type2Condition c) { return c == Type2Condition::LegsParallel ? "legs-parallel" : "leg-vertical"; }

Type2Condition type2ConditionFromString(const std::string& name)
{
    if (name == "legs-parallel") return Type2Condition::LegsParallel;
    if (name == "leg-vertical") return Type2Condition::LegVertical;
    throw std::invalid_argument("unknown type-2 condition '" + name + "' (legs-parallel, or leg-vertical as the paper states it)");
}

bool hasArchitectureSingularity(const PlanarPkm& pkm, double tolerance)
{
    return std::abs(pkm.legLength + pkm.platformHalfWidth - pkm.baseHalfWidth) <= tolerance;
}

double planarPkmManipulability(const PlanarPkm& pkm, const Point2& p)
{
    const double det = std::abs(planarPkmInverseJacobian(pkm, p).determinant());
    return det > 0.0 ? 1.0 / det : 0.0;
}

}  // namespace variplan
