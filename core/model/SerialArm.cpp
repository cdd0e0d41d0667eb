#include "model/SerialArm.h"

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
void requireFinite(double v, const std::string& field)
{
    if (!std::isfinite(v))
        throw std::invalid_argument(field + " must be a finite number");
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
    if (links.size() < 2)
        throw std::invalid_argument("links: a serial arm needs at least 2 links (got " +
                                    std::to_string(links.size()) + ")");
    for (std::size_t i = 0; i < links.size(); ++i) {
        const ArmLink& l = links[i];
        requireFinite(l.length, linkField(i, "length"));
        requireFinite(l.mass, linkField(i, "mass"));
        requireFinite(l.comDistance, linkField(i, "com"));
        requireFinite(l.inertia, linkField(i, "inertia"));
        requireFinite(l.jointMin, linkField(i, "joint_min"));
        requireFinite(l.jointMax, linkField(i, "joint_max"));
        if (l.length <= 0.0) throw std::invalid_argument(linkField(i, "length") + " must be > 0 m");
        if (l.mass <= 0.0) throw std::invalid_argument(linkField(i, "mass") + " must be > 0 kg");
        if (l.comDistance < 0.0 || l.comDistance > l.length)
            throw std::invalid_argument(linkField(i, "com") + " must lie on the link (0 .. length)");
        if (l.inertia < 0.0) throw std::invalid_argument(linkField(i, "inertia") + " must be >= 0");
        if (l.jointMin >= l.jointMax)
            throw std::invalid_argument(linkField(i, "joint_min") + " must be below joint_max");
    }
    if (initialConfiguration.size() != dof())
        throw std::invalid_argument("initial_configuration: needs " + std::to_string(dof()) +
                                    " angles (got " + std::to_string(initialConfiguration.size()) + ")");
    for (int i = 0; i < dof(); ++i) {
        const double q = initialConfiguration[i];
        requireFinite(q, "initial_configuration[" + std::to_string(i) + "]");
        if (q < links[i].jointMin || q > links[i].jointMax)
            throw std::invalid_argument("initial_configuration[" + std::to_string(i) +
                                        "] lies outside the joint limits");
    }
    requireFinite(payloadMass, "payload_mass");
    if (payloadMass < 0.0) throw std::invalid_argument("payload_mass must be >= 0 kg");
    requireFinite(gravity, "gravity");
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
