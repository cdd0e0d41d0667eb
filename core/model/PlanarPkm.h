#pragma once
// Khoukhi et al.'s (2005) 2-DOF planar parallel kinematic machine (section 5, Fig. 9): a translating end
// effector (EE) carried by two identical parallelogram legs of length L; leg i joins the platform
// joint A_i to a slider B_i that an actuator drives along a vertical rail.
//   leg 1: platform joint at x + r, rail at x = +R;  leg 2: platform joint at x - r, rail at x = -R.
//   closure: (x + r - R)^2 + (y - y1)^2 = L^2, (x - r + R)^2 + (y - y2)^2 = L^2, sliders above the EE.
// Values are SI; the defaults are the digest's best reading of the paper (marked (?) there).

#include "model/Kinematics.h"

#include <Eigen/Core>
#include <optional>
#include <string>

namespace variplan {

class ValidationReport;

/// Ballscrew actuator of one slider (Khoukhi et al. 2005, eq. 34-35): rotational inertia and damping of screw
/// and motor, reflected to the slider's linear motion through the pitch and the gear ratio.
struct BallscrewActuator {
    bool enabled = false;
    double pitch = 0.01;           ///< m per screw revolution
    double gearRatio = 1.0;        ///< motor revolutions per screw revolution
    double screwInertia = 1e-4;    ///< kg m^2
    double motorInertia = 1e-4;    ///< kg m^2
    double screwDamping = 1e-4;    ///< N m s / rad
    double motorDamping = 1e-4;    ///< N m s / rad
    /// Inertia reflected to the slider: (2 pi / p)^2 (J_s + n^2 J_m), kg.
    double reflectedMass() const;
    /// Damping reflected to the slider: (2 pi / p)^2 (b_s + n^2 b_m), N s / m.
    double reflectedDamping() const;
    /// Keyed "actuator.pitch", ...; checked whether or not the actuator is enabled, so a file never
    /// holds a value that becomes an error when the option is switched on.
    void collectIssues(ValidationReport& report) const;
};

/// Viscous + Coulomb friction on each slider (eq. 42-44): F = F_v v + F_c sgn(v); sgn is
/// smoothed as tanh(v / smoothing) so the planner's gradients exist.
struct PrismaticFriction {
    bool enabled = false;
    double viscous = 10.0;     ///< N s / m
    double coulomb = 5.0;      ///< N
    double smoothing = 1e-3;   ///< m/s
    /// Keyed "friction.viscous", ...; checked whether or not friction is enabled.
    void collectIssues(ValidationReport& report) const;
};

/// Axis-aligned box the EE must stay in (Table 1).
struct WorkspaceBox {
    double xMin = -0.8, xMax = 0.8;     ///< m
    double yMin = -1.72, yMax = -0.72;  ///< m
    bool contains(const Point2& p) const
    {
        return p.x() >= xMin && p.x() <= xMax && p.y() >= yMin && p.y() <= yMax;
    }
};

struct PlanarPkm {
    std::string name = "seed001-pkm";
    double baseHalfWidth = 1.2030;      ///< R, m: rails at x = +-R
    double platformHalfWidth = 0.750;   ///< r, m: platform joints at x +- r
    double legLength = 1.9725;          ///< L, m
    double endEffectorMass = 20.0;      ///< m_p, kg (sensitivity study: 30)
    double legMass = 5.07;              ///< m_l, kg per leg (both parallelogram bars, uniform rods)
    double sliderMass = 1.0;            ///< m_s, kg per slider
    double gravity = 9.81;              ///< m/s^2 along -y
    BallscrewActuator actuator;
    PrismaticFriction friction;
    WorkspaceBox workspace;
    Eigen::Vector2d forceMin{-550.0, -700.0};  ///< N, actuator force limits (Table 1)
    Eigen::Vector2d forceMax{550.0, 700.0};

    /// Throws std::invalid_argument naming the field.
    void validate() const;
    /// Every problem at once, keyed by field ("L", "actuator.pitch", "force_min[1]").
    void collectIssues(ValidationReport& report) const;
    static PlanarPkm seed001() { return {}; }
};

/// Horizontal offsets dx_i = x_Ai - x_Bi of the two legs: (x + r - R, x - r + R).
Eigen::Vector2d legOffsets(const PlanarPkm& pkm, const Point2& p);

/// Inverse kinematics: slider heights (y1, y2) = y + sqrt(L^2 - dx_i^2); empty when a leg cannot
/// reach its rail (|dx_i| >= L).
std::optional<Eigen::Vector2d> sliderPositions(const PlanarPkm& pkm, const Point2& p);

/// Forward kinematics: EE position from slider heights (the solution below both sliders, the
/// assembly mode of the seed); empty when the legs cannot close.
std::optional<Point2> planarPkmForwardKinematics(const PlanarPkm& pkm, const Eigen::Vector2d& sliders);

/// Inverse Jacobian: slider velocities = Jinv(x) * EE velocity; rows (-dx_i / s_i, 1),
/// s_i = sqrt(L^2 - dx_i^2). Its inverse is the forward Jacobian.
Eigen::Matrix2d planarPkmInverseJacobian(const PlanarPkm& pkm, const Point2& p);

/// Distance to the singularities, each in [0, 1] (0 = singular):
///  type 1 (a leg horizontal, Jinv unbounded): min_i s_i / L, the sine of the leg's elevation;
///  type 2 (legs parallel, det Jinv = 0): |dx1 s2 - dx2 s1| / L^2, the sine of the angle between legs;
///  type 3 is a design condition (L + r = R makes the legs able to align with the base): reported
///  by `hasArchitectureSingularity`.
struct SingularityMargins {
    double type1 = 0.0;
    double type2 = 0.0;
    /// The paper's type-2 condition as it states it (eq. 112, "x + r = R for the first leg when x is
    /// positive, x = r - R for the second when x is negative"): ||x| + r - R| / L, 0 with the nearer
    /// leg vertical. A vertical leg is not singular for this machine (its row of Jinv is (0, 1));
    /// docs/design.md ("The planar PKM") explains the contradiction. Offered beside the geometric `type2`.
    double paperType2 = 0.0;
};
/// Which type-2 condition the planner's row keeps away from.
enum class Type2Condition {
    LegsParallel,  ///< the geometric one: det Jinv = 0, the legs parallel (default)
    LegVertical,   ///< the paper's wording: x + r = R, a leg vertical (eq. 112)
};
std::string toString(Type2Condition c);  ///< "legs-parallel" / "leg-vertical"
Type2Condition type2ConditionFromString(const std::string& name);  ///< throws std::invalid_argument
SingularityMargins singularityMargins(const PlanarPkm& pkm, const Point2& p);
bool hasArchitectureSingularity(const PlanarPkm& pkm, double tolerance = 1e-9);

/// Yoshikawa manipulability of the forward Jacobian, 1 / |det Jinv|.
double planarPkmManipulability(const PlanarPkm& pkm, const Point2& p);

}  // namespace variplan
