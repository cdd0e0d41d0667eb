#pragma once
// The planar five-bar: a 2-DOF parallel mechanism whose two actuated revolute joints sit on the
// base (the DexTAR layout, Bonev's textbook PKM for singularity-free planning). Leg i: the
// actuated joint A_i = (-d, 0) for i = 1, (+d, 0) for i = 2; a proximal link of length l1 turned by
// the actuator to the elbow B_i; a distal link of length l2 from B_i to the end effector P.
//   closure: |B_i - A_i| = l1, |P - B_i| = l2.
// Inverse kinematics: each leg has two elbow positions (its working mode, the sign sigma_i of the
// elbow from A_i->P, counter-clockwise +); forward kinematics: two end-effector positions (the
// assembly mode, the sign of e_1 x e_2 with e_i = P - B_i). Singularities: type 1 (serial) when
// a leg's links align (u_i x e_i = 0), type 2 (parallel) when the distal links align (e_1 x e_2 = 0).
// The links are uniform rods; the actuators' rotors add their inertia to the proximal links. SI.

#include "model/GenericLinearSolve.h"
#include "model/Kinematics.h"

#include <Eigen/Core>
#include <array>
#include <cmath>
#include <optional>
#include <string>

namespace variplan {

class ValidationReport;

struct FiveBar {
    std::string name = "textbook-five-bar";
    double baseHalfWidth = 0.1;     ///< d: the actuated joints at (-d, 0) and (+d, 0), m
    double proximalLength = 0.2;    ///< l1, m
    double distalLength = 0.25;     ///< l2, m
    double proximalMass = 0.6;      ///< m1 per proximal link (uniform rod), kg
    double distalMass = 0.3;        ///< m2 per distal link (uniform rod), kg
    double rotorInertia = 2e-4;     ///< J_r per actuator, about its axis, kg m^2
    double endEffectorMass = 0.5;   ///< m_p at P (tool and payload), kg
    double gravity = 0.0;           ///< along -y, m/s^2 (0: the mechanism lies in a horizontal plane, as DexTAR)
    /// Working mode: each leg's elbow sign (+1: counter-clockwise from A_i->P). {+1, -1}: both elbows out.
    std::array<int, 2> elbows{{+1, -1}};
    /// Assembly mode: the sign of e_1 x e_2 the motion keeps (it changes only through a type-2 singularity).
    int assembly = +1;
    Eigen::Vector2d torqueMin{-4.0, -4.0}, torqueMax{4.0, 4.0};  ///< N m
    double xMin = -0.15, xMax = 0.15, yMin = 0.15, yMax = 0.34;  ///< the box P stays in (clear of both singularities by 0.1), m

    /// Every problem at once, keyed "proximal_length", "working_mode", "workspace.x_min", ...
    void collectIssues(ValidationReport& report) const;
    /// The actuated joint of leg i (0 or 1).
    Point2 base(int leg) const { return {leg == 0 ? -baseHalfWidth : baseHalfWidth, 0.0}; }
};

/// "+-" for elbows {+1, -1}; parsed back by workingModeFromString (throws std::invalid_argument).
std::string workingModeString(const std::array<int, 2>& elbows);
std::array<int, 2> workingModeFromString(const std::string& mode);

/// One leg's geometry at end-effector position P, on any scalar (AD for the planner's derivatives):
/// u: the proximal link's direction, e = P - B, and the sine of the angle between the links in its
/// working mode (> 0 away from a type-1 singularity). d, rho2, k and m are the circle intersection's
/// intermediates (below), kept for the reverse sweeps of the planner's derivatives
/// (dynamics/FiveBarForceDerivatives).
template <class S>
struct FiveBarLeg {
    Eigen::Matrix<S, 2, 1> u, e;
    S linkSine;
    Eigen::Matrix<S, 2, 1> d;  ///< D = P - A
    S rho2, k, m;              ///< |D|^2 and the along and across factors
};

/// The leg's elbow by circle intersection (one square root, no angles: exact nested derivatives):
/// B = A + k D + sigma m D_perp, D = P - A, k = (l1^2 - l2^2 + |D|^2) / (2 |D|^2), m = sqrt(l1^2 / |D|^2 - k^2).
/// Out of reach (l1^2 / |D|^2 < k^2) the square root is of a negative number: NaN.
template <class S>
FiveBarLeg<S> fiveBarLeg(const FiveBar& bar, int leg, const Eigen::Matrix<S, 2, 1>& p)
{
    using std::sqrt;
    const Point2 a = bar.base(leg);
    const double l1 = bar.proximalLength, l2 = bar.distalLength;
    const Eigen::Matrix<S, 2, 1> d(p(0) - a.x(), p(1) - a.y());
    const S rho2 = d(0) * d(0) + d(1) * d(1);
    const S k = (S(l1 * l1 - l2 * l2) + rho2) / (S(2.0) * rho2);
    const S m = sqrt(S(l1 * l1) / rho2 - k * k);
    const double sigma = bar.elbows[static_cast<std::size_t>(leg)];
    const Eigen::Matrix<S, 2, 1> toElbow(k * d(0) - S(sigma) * m * d(1), k * d(1) + S(sigma) * m * d(0));
    FiveBarLeg<S> out;
    out.u = toElbow / S(l1);
    out.e = d - toElbow;
    out.linkSine = m * rho2 / S(l1 * l2);  // = -sigma (u x e) / l2
    out.d = d;
    out.rho2 = rho2;
    out.k = k;
    out.m = m;
    return out;
}

/// The 2-D cross product a x b.
template <class S>
S cross2(const Eigen::Matrix<S, 2, 1>& a, const Eigen::Matrix<S, 2, 1>& b)
{
    return a(0) * b(1) - a(1) * b(0);
}

/// Actuated joint angles (rad) at P in the working mode; empty when P is out of a leg's reach.
std::optional<Eigen::Vector2d> fiveBarInverseKinematics(const FiveBar& bar, const Point2& p);
/// The end effector for joint angles theta in the bar's assembly mode; empty when the distal links
/// cannot meet.
std::optional<Point2> fiveBarForwardKinematics(const FiveBar& bar, const Eigen::Vector2d& theta);
/// The elbows B_1, B_2 at P (for drawing); empty out of reach.
std::optional<std::array<Point2, 2>> fiveBarElbows(const FiveBar& bar, const Point2& p);

/// Singularity margins at P: each leg's link sine (type 1) and the assembly-signed sine between the
/// distal links, (e_1 x e_2) assembly / l2^2 (type 2); NaN out of reach.
struct FiveBarMargins {
    double type1[2];
    double type2;
};
FiveBarMargins fiveBarMargins(const FiveBar& bar, const Point2& p);

}  // namespace variplan
