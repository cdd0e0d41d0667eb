#pragma once
// Khoukhi et al.'s (2005) general PKM (section 3, Fig. 5): the 6-DOF Gough-Stewart platform. Six prismatic legs
// join base points b_i (frame B, fixed) to platform points a_i (frame A, on the moving platform);
// the pose q = (p, orientation) of A in B fixes every leg length l_i = |p + R a_i - b_i| (eq. 4-6).
//
// Orientation. The paper writes R = Rz(phi) Ry(theta) Rz(psi) (ZYZ Euler angles, eq. 1). Those are
// singular at theta = 0, the level platform a hexapod spends its life near (phi and psi then turn
// about the same axis, and their rates blow up along any motion through it). The planner therefore
// works in roll-pitch-yaw, R = Rz(yaw) Ry(pitch) Rx(roll), regular except at pitch = +-90 deg, far
// outside any hexapod's reach; the paper's ZYZ angles are accepted and shown at the boundary
// (zyzFromRotation / rotationFromZyz; the CLI's `kinematics --zyz`).
//
// Default geometry: the semi-regular symmetric 6-6 hexapod (base and platform joints in pairs on
// two circles, the platform's pairs turned 60 deg against the base's), the layout Merlet's "Parallel
// Robots" (2006, ch. 3) uses as its reference design and most machine-tool and simulator hexapods
// follow, because it is the simplest geometry that avoids the architecture singularities of the
// regular (joints-coincident or planar-hexagon-similar) designs. The seed gives no hexapod numbers;
// ours are sized like its 2-DOF machine (20 kg platform, metre-scale legs) and are stated in docs/design.md ("The Gough-Stewart platform", Geometry).
// Struts (eq. 17-21): each leg is a cylinder of mass m1 pivoting at b_i with its centre of mass
// l1 from b_i, and a piston of mass m2 sliding in it with its centre of mass l2 from a_i, both
// point masses on the leg axis as the paper writes their kinetic and potential energies.
// Gravity acts along -z (the base lies in the xy-plane; the paper's frame has y vertical, eq. 20).

#include "model/PlanarPkm.h"

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

namespace variplan {

class ValidationReport;

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

struct GoughStewart {
    std::string name = "seed001-hexapod";
    std::array<Eigen::Vector3d, 6> basePoints;      ///< b_i in B, m
    std::array<Eigen::Vector3d, 6> platformPoints;  ///< a_i in A, m
    double platformMass = 20.0;                     ///< m_E, kg
    Eigen::Vector3d platformCentreOfMass{0.0, 0.0, 0.0};  ///< r_A (eq. 16) in A, m
    /// I_A about the centre of mass, in A, kg m^2 (a 0.5 m disc of 20 kg by default).
    Eigen::Matrix3d platformInertia = Eigen::Vector3d(1.25, 1.25, 2.5).asDiagonal();
    double cylinderMass = 3.0;      ///< m1, kg (the leg's fixed part)
    double cylinderOffset = 0.30;   ///< l1, m from b_i
    double pistonMass = 2.0;        ///< m2, kg (the leg's moving part)
    double pistonOffset = 0.30;     ///< l2, m from a_i
    double gravity = 9.81;          ///< m/s^2 along -z
    double legMin = 0.75, legMax = 1.45;  ///< m, stroke limits (eq. 60)
    BallscrewActuator actuator;           ///< ballscrew of each leg (eq. 34-35), reflected to its axis
    PrismaticFriction friction;           ///< viscous + Coulomb on each leg (eq. 42-44)
    Vector6d forceMin = Vector6d::Constant(-1500.0);  ///< N, leg force limits
    Vector6d forceMax = Vector6d::Constant(1500.0);
    /// Pose box the planner keeps the platform in: x, y, z (m), roll, pitch, yaw (rad).
    Vector6d poseMin = (Vector6d() << -0.35, -0.35, 0.75, -0.5, -0.5, -0.6).finished();
    Vector6d poseMax = (Vector6d() << 0.35, 0.35, 1.35, 0.5, 0.5, 0.6).finished();
    /// Where the platform rests level above the base centre (the forward kinematics' default guess).
    Vector6d homePose = (Vector6d() << 0.0, 0.0, 1.0, 0.0, 0.0, 0.0).finished();

    /// The default geometry: base radius 0.8 m, platform radius 0.45 m, joint pairs 20 deg apart on
    /// the base and 24 deg on the platform.
    static GoughStewart seed001();
    /// Semi-regular layout: pairs centred at 0, 120, 240 deg (base) and 60, 180, 300 deg (platform),
    /// each pair spread by +- halfAngle around its centre; legs join base pair k to the two
    /// platform pairs next to it, so no two legs share a joint.
    static GoughStewart semiRegular(double baseRadius, double baseHalfAngle, double platformRadius, double platformHalfAngle);

    void validate() const;  ///< throws std::invalid_argument with the first issue
    /// Every problem at once, keyed "base_points[2]", "leg_min", "force_min[3]", ...
    void collectIssues(ValidationReport& report) const;
};

// Orientation parameterisations (angles in rad).
/// R = Rz(yaw) Ry(pitch) Rx(roll): the planner's coordinates q(3..5) = (roll, pitch, yaw).
Eigen::Matrix3d rotationFromRollPitchYaw(const Eigen::Vector3d& rpy);
/// Roll, pitch, yaw of R, pitch in [-90, 90] deg.
Eigen::Vector3d rollPitchYawFromRotation(const Eigen::Matrix3d& r);
/// The paper's eq. 1: R = Rz(phi) Ry(theta) Rz(psi).
Eigen::Matrix3d rotationFromZyz(const Eigen::Vector3d& phiThetaPsi);
/// (phi, theta, psi) of R with theta in [0, 180] deg; at theta = 0 (the level platform) only
/// phi + psi is defined: psi = 0 is returned and `singular`, when given, is set.
Eigen::Vector3d zyzFromRotation(const Eigen::Matrix3d& r, bool* singular = nullptr);
/// omega = E(rpy) d(rpy)/dt, the platform's angular velocity in B from the angle rates.
Eigen::Matrix3d angularVelocityMap(const Eigen::Vector3d& rpy);

/// The legs at pose q = (x, y, z, roll, pitch, yaw).
struct LegGeometry {
    std::array<Eigen::Vector3d, 6> platformJoints;  ///< A_i = p + R a_i in B
    std::array<Eigen::Vector3d, 6> legVectors;      ///< L_i = A_i - b_i (eq. 5)
    Vector6d lengths;                               ///< l_i = |L_i| (eq. 6)
    std::array<Eigen::Vector3d, 6> axes;            ///< e_i = L_i / l_i
};
LegGeometry legGeometry(const GoughStewart& hexapod, const Vector6d& pose);
Vector6d legLengths(const GoughStewart& hexapod, const Vector6d& pose);

/// J^-1 = B^-1 A of eq. 10-12: leg rates = J^-1 * twist, twist = (p_dot, omega) with omega in B.
/// Row i is (e_i^T, ((R a_i) x e_i)^T).
Matrix6d inverseJacobian(const GoughStewart& hexapod, const Vector6d& pose);
/// d(J^-1)/dt along pose rate qd (rpy rates): l_ddot = J^-1 twist_dot + dJ^-1/dt twist (eq. 13).
Matrix6d inverseJacobianDerivative(const GoughStewart& hexapod, const Vector6d& pose, const Vector6d& poseRate);
/// d l / d q in the planner's coordinates: J^-1 diag(I, E(rpy)).
Matrix6d legLengthJacobian(const GoughStewart& hexapod, const Vector6d& pose);

struct ForwardKinematicsResult {
    bool converged = false;
    Vector6d pose = Vector6d::Zero();
    int iterations = 0;
    double residual = 0.0;  ///< m, max |l_i(pose) - l_i| at the end
    std::string message;    ///< why it failed, when it did
};
/// Newton's method on l(q) = lengths from `guess` (the home pose when empty), stopping at a residual
/// of `tolerance` m or after `maxIterations`; fails clearly at a singular Jacobian or divergence.
ForwardKinematicsResult forwardKinematics(const GoughStewart& hexapod, const Vector6d& lengths,
                                          const std::optional<Vector6d>& guess = std::nullopt, double tolerance = 1e-12,
                                          int maxIterations = 50);

/// Distance to the singularities: det J^-1 relative to the home pose's (1 at home, 0 at a
/// type-2 singularity, negative past it) and the 2-norm condition number of J^-1.
struct HexapodSingularity {
    double relativeDeterminant = 0.0;
    double conditionNumber = 0.0;
};
HexapodSingularity singularityMeasures(const GoughStewart& hexapod, const Vector6d& pose);

/// Why a pose is not reachable, or empty when it is: outside the pose box, a leg beyond its stroke,
/// or past a singularity (det J^-1 changed sign from home).
std::optional<std::string> workspaceViolation(const GoughStewart& hexapod, const Vector6d& pose);
/// Every reason at once (the pose box's coordinates, each leg beyond its stroke, the singularity):
/// `kinematics fk` of legs of 2 m said z was outside the box and not that every leg was past its stroke.
std::vector<std::string> workspaceViolations(const GoughStewart& hexapod, const Vector6d& pose);

}  // namespace variplan
