#include "model/SerialArm.h"

#include "common/ValidationReport.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace variplan {

namespace {
std::string linkField(std::size_t i, const char* field)
{
    return "links[" + std::to_string(i) + "]." + field;
}
}  // namespace

double SerialArm::reach() const
{
    double sum = 0.0;
    for (const auto& l : links) sum += l.length;
    return sum;
}

double SerialArm::innerRadius() const
{
    double longest = 0.0;
    for (const auto& l : links) longest = std::max(longest, l.length);
    return std::max(0.0, 2.0 * longest - reach());
}

void SerialArm::validate() const
{
    ValidationReport report;
    collectIssues(report);
    report.throwIfAny();
}

void SerialArm::collectIssues(ValidationReport& report) const
{
    // Each field is checked on its own so that an editor sees every problem at once.
    auto finite = [&](double v, const std::string& field) {
        if (std::isfinite(v)) return true;
        report.add(field, field + " must be a finite number");
        return false;
    };
    if (links.size() < 2)
        report.add("links", "links: a serial arm needs at least 2 links (got " + std::to_string(links.size()) + ")");
    if (links.size() > kMaxLinks)
        report.add("links", "links: at most " + std::to_string(kMaxLinks) + " links (got " + std::to_string(links.size()) + ")");
    for (std::size_t i = 0; i < links.size(); ++i) {
        const ArmLink& l = links[i];
        if (finite(l.length, linkField(i, "length")) && !(l.length > 0.0 && l.length <= kMaxLinkLength))
            report.add(linkField(i, "length"), linkField(i, "length") + (l.length <= 0.0 ? " must be > 0 m" : " must be <= 100 m"));
        if (finite(l.mass, linkField(i, "mass")) && !(l.mass > 0.0 && l.mass <= kMaxMass))
            report.add(linkField(i, "mass"), linkField(i, "mass") + (l.mass <= 0.0 ? " must be > 0 kg" : " must be <= 1e6 kg"));
        if (finite(l.comDistance, linkField(i, "com")) && (l.comDistance < 0.0 || l.comDistance > l.length))
            report.add(linkField(i, "com"), linkField(i, "com") + " must lie on the link (0 .. length)");
        if (finite(l.inertia, linkField(i, "inertia")) && !(l.inertia >= 0.0 && l.inertia <= kMaxInertia))
            report.add(linkField(i, "inertia"), linkField(i, "inertia") + " must be in 0 .. 1e9 kg m^2");
        const bool limitsFinite = finite(l.jointMin, linkField(i, "joint_min")) & finite(l.jointMax, linkField(i, "joint_max"));
        if (limitsFinite && l.jointMin >= l.jointMax)
            report.add(linkField(i, "joint_min"), linkField(i, "joint_min") + " must be below joint_max");
    }
    if (initialConfiguration.size() != dof()) {
        report.add("initial_configuration", "initial_configuration: needs " + std::to_string(dof()) + " angles (got " +
                                                std::to_string(initialConfiguration.size()) + ")");
    } else {
        for (int i = 0; i < dof(); ++i) {
            const double q = initialConfiguration[i];
            const std::string field = "initial_configuration[" + std::to_string(i) + "]";
            const auto& l = links[static_cast<std::size_t>(i)];
            if (finite(q, field) && (q < l.jointMin || q > l.jointMax))
                report.add(field, field + " lies outside the joint limits");
        }
    }
    if (finite(payloadMass, "payload_mass") && !(payloadMass >= 0.0 && payloadMass <= kMaxMass))
        report.add("payload_mass", "payload_mass must be in 0 .. 1e6 kg");
    if (finite(gravity, "gravity") && std::abs(gravity) > kMaxGravity) report.add("gravity", "gravity must be within ±1000 m/s^2");
}

SerialArm SerialArm::uniform(int n, double linkLength, double linkMass)
{
    SerialArm arm;
    arm.name = std::to_string(n) + "R";
    for (int i = 0; i < n; ++i) {
        ArmLink l;
        l.length = linkLength;
        l.mass = linkMass;
        l.comDistance = linkLength / 2.0;
        l.inertia = linkMass * linkLength * linkLength / 12.0;
        arm.links.push_back(l);
    }
    arm.initialConfiguration = Eigen::VectorXd::Zero(n);
    return arm;
}

SerialArm SerialArm::seed000()
{
    SerialArm arm = uniform(3, 0.5);
    arm.name = "seed000-3R";
    constexpr double deg = std::numbers::pi / 180.0;
    arm.initialConfiguration = Eigen::Vector3d(90.0 * deg, -30.0 * deg, -120.0 * deg);
    return arm;
}

}  // namespace variplan
