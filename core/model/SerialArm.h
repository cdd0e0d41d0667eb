#pragma once
// Planar serial arm with n >= 2 revolute joints (the parallel variational-IK paper, Fig. 7-8).
// Immutable description; kinematics are free functions in Kinematics.h.
// All values SI: lengths in m, angles in rad (relative joint angles, DH style), masses in kg.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace variplan {

class ValidationReport;

/// Limits on a robot's data, so that absurd sizes get a clear error instead of a solve that runs
/// for minutes (a 10^12 m link) or numbers without meaning (docs/reliability.md, "Bounded work").
inline constexpr double kMaxLinkLength = 100.0;  ///< m
inline constexpr double kMaxMass = 1e6;          ///< kg
inline constexpr double kMaxInertia = 1e9;       ///< kg m^2
inline constexpr double kMaxGravity = 1000.0;    ///< m/s^2
inline constexpr std::size_t kMaxLinks = 1000;   ///< a hyper-redundant arm's joints, not a memory exhaustion

struct ArmLink {
    double length = 0.5;        ///< m, joint axis to next joint axis
    double mass = 2.0;          ///< kg, uniform link
    double comDistance = 0.25;  ///< m, from the proximal joint to the link's centre of mass
    double inertia = 2.0 * 0.5 * 0.5 / 12.0;  ///< kg m^2 about the COM (uniform rod: m l^2 / 12)
    double jointMin = -2.0 * 3.14159265358979323846;  ///< rad, lower limit of this link's joint
    double jointMax = 2.0 * 3.14159265358979323846;   ///< rad, upper limit (seed: 360 deg revolution)
};

struct SerialArm {
    std::string name = "seed000-3R";
    std::vector<ArmLink> links;
    Eigen::VectorXd initialConfiguration;  ///< rad, one entry per joint
    double payloadMass = 0.0;              ///< kg, point mass at the end effector
    double gravity = 9.81;                 ///< m/s^2, acting along -y (the arm's plane is vertical)

    int dof() const { return static_cast<int>(links.size()); }
    double reach() const;       ///< outer radius of the workspace annulus (sum of lengths)
    double innerRadius() const; ///< inner radius: max(0, 2 max l - sum l); joint limits ignored

    /// Throws std::invalid_argument naming the offending field (e.g. "links[1].length").
    void validate() const;
    /// Every problem at once, keyed by field ("links[1].length", "payload_mass").
    void collectIssues(ValidationReport& report) const;

    /// The parallel variational-IK paper's arm: 3 x 0.5 m links, initial configuration (90, -30, -120) deg.
    static SerialArm seed000();
    /// n equal links of the given length, initial configuration all zero.
    static SerialArm uniform(int n, double linkLength, double linkMass = 2.0);
};

}  // namespace variplan
