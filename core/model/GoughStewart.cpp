#include "model/GoughStewart.h"

#include "model/GoughStewartKinematicsT.h"
#include "model/SerialArm.h"
#include "common/ValidationReport.h"

#include <Eigen/LU>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <limits>
#include <cmath>
#include <numbers>

namespace variplan {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

std::string indexed(const char* field, int i) { return std::string(field) + "[" + std::to_string(i) + "]"; }
}  // namespace

GoughStewart GoughStewart::seed001() { return semiRegular(0.8, 10.0 * kDeg, 0.45, 12.0 * kDeg); }

GoughStewart GoughStewart::semiRegular(double baseRadius, double baseHalfAngle, double platformRadius, double platformHalfAngle)
{
    GoughStewart h;
    auto onCircle = [](double radius, double angle) { return Eigen::Vector3d(radius * std::cos(angle), radius * std::sin(angle), 0.0); };
    for (int k = 0; k < 3; ++k) {
        const double base = 120.0 * kDeg * k, next = 120.0 * kDeg * (k + 1), plat = 60.0 * kDeg + base;
        // Leg 2k leaves base pair k towards platform pair k; leg 2k+1 leaves base pair k+1's first
        // point towards the same platform pair: each platform pair sits between two base pairs.
        h.basePoints[2 * k] = onCircle(baseRadius, base + baseHalfAngle);
        h.platformPoints[2 * k] = onCircle(platformRadius, plat - platformHalfAngle);
        h.basePoints[2 * k + 1] = onCircle(baseRadius, next - baseHalfAngle);
        h.platformPoints[2 * k + 1] = onCircle(platformRadius, plat + platformHalfAngle);
    }
    return h;
}

void GoughStewart::validate() const
{
    ValidationReport report;
    collectIssues(report);
    report.throwIfAny();
}

void GoughStewart::collectIssues(ValidationReport& report) const
{
    auto finitePoint = [&](const Eigen::Vector3d& v, const char* field, int i) {
        if (!v.allFinite()) report.add(indexed(field, i), indexed(field, i) + " must be finite");
        else if (v.norm() > kMaxLinkLength) report.add(indexed(field, i), indexed(field, i) + " must lie within 100 m of the origin");
    };
    for (int i = 0; i < 6; ++i) {
        finitePoint(basePoints[i], "base_points", i);
        finitePoint(platformPoints[i], "platform_points", i);
    }
    auto mass = [&](double v, const char* field) {
        if (!(v > 0.0) || !std::isfinite(v)) report.add(field, std::string(field) + " must be > 0");
        else if (v > kMaxMass) report.add(field, std::string(field) + " must be <= 1e6 kg");
    };
    auto nonNegativeMass = [&](double v, const char* field) {
        if (!(v >= 0.0) || !std::isfinite(v)) report.add(field, std::string(field) + " must be >= 0");
        else if (v > kMaxMass) report.add(field, std::string(field) + " must be <= 1e6 kg");
    };
    auto length = [&](double v, const char* field) {
        if (!(v >= 0.0) || !std::isfinite(v)) report.add(field, std::string(field) + " must be >= 0");
        else if (v > kMaxLinkLength) report.add(field, std::string(field) + " must be <= 100 m");
    };
    mass(platformMass, "platform_mass");
    nonNegativeMass(cylinderMass, "cylinder_mass");
    nonNegativeMass(pistonMass, "piston_mass");
    length(cylinderOffset, "cylinder_offset");
    length(pistonOffset, "piston_offset");
    if (!platformCentreOfMass.allFinite() || platformCentreOfMass.norm() > kMaxLinkLength)
        report.add("platform_centre_of_mass", "platform_centre_of_mass must be finite and within 100 m");
    const Eigen::Matrix3d& I = platformInertia;
    if (!I.allFinite() || (I - I.transpose()).norm() > 1e-12 * (1.0 + I.norm()))
        report.add("platform_inertia", "platform_inertia must be a finite symmetric matrix");
    else {
        const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
        // A rigid body's principal moments are positive and each at most the sum of the others.
        if (!(ev.minCoeff() > 0.0) || ev(2) > ev(0) + ev(1) + 1e-9 * ev(2))
            report.add("platform_inertia", "platform_inertia must be positive definite with each principal moment <= the sum of the other two");
    }
    if (!std::isfinite(gravity)) report.add("gravity", "gravity must be finite");
    else if (std::abs(gravity) > kMaxGravity) report.add("gravity", "gravity must be within ±1000 m/s^2");
    if (!(legMin > 0.0) || !std::isfinite(legMin)) report.add("leg_min", "leg_min must be > 0");
    if (!(legMin < legMax) || !std::isfinite(legMax) || legMax > kMaxLinkLength)
        report.add("leg_max", "leg_max must be above leg_min and <= 100 m");
    else if (cylinderOffset > legMin || pistonOffset > legMin)
        report.add("cylinder_offset", "cylinder_offset and piston_offset must not exceed leg_min (the parts' centres lie on the leg)");
    // Checked whether or not they are enabled (BallscrewActuator::collectIssues).
    actuator.collectIssues(report);
    friction.collectIssues(report);
    for (int i = 0; i < 6; ++i) {
        if (!(forceMin[i] < forceMax[i]) || !std::isfinite(forceMin[i]) || !std::isfinite(forceMax[i]))
            report.add(indexed("force_min", i), indexed("force_min", i) + " must be finite and below force_max");
        if (!(poseMin[i] < poseMax[i]) || !std::isfinite(poseMin[i]) || !std::isfinite(poseMax[i]))
            report.add(indexed("pose_min", i), indexed("pose_min", i) + " must be finite and below pose_max");
        else if (i >= 3 && (poseMin[i] < -1.5 || poseMax[i] > 1.5))
            report.add(indexed("pose_min", i), indexed("pose_min", i) + ": the angle range must lie within ±1.5 rad (roll-pitch-yaw is singular at ±90 deg of pitch)");
    }
    if (!report.ok()) return;
    // The home pose must be assembled, within its box and strokes, and away from a singularity:
    // it is what the singularity measures are relative to.
    if (((homePose - poseMin).array() < 0).any() || ((poseMax - homePose).array() < 0).any())
        report.add("home_pose", "home_pose must lie inside the pose box");
    const Vector6d l = legLengths(*this, homePose);
    if ((l.array() < legMin).any() || (l.array() > legMax).any())
        report.add("home_pose", "home_pose: a leg is outside [leg_min, leg_max] there");
    const Matrix6d jinv = inverseJacobian(*this, homePose);
    const Eigen::JacobiSVD<Matrix6d> svd(jinv);
    if (!(svd.singularValues()(5) > 1e-6 * svd.singularValues()(0)))
        report.add("base_points", "base_points and platform_points make the legs singular at home_pose (J^-1 has rank < 6)");
}

Eigen::Matrix3d rotationFromRollPitchYaw(const Eigen::Vector3d& rpy)
{
    return gough_stewart_detail::orientation<double>(rpy, Eigen::Vector3d::Zero()).R;
}

Eigen::Vector3d rollPitchYawFromRotation(const Eigen::Matrix3d& r)
{
    const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
    const double roll = std::atan2(r(2, 1), r(2, 2));
    const double yaw = std::atan2(r(1, 0), r(0, 0));
    return {roll, pitch, yaw};
}

Eigen::Matrix3d rotationFromZyz(const Eigen::Vector3d& a)
{
    using Eigen::AngleAxisd;
    return (AngleAxisd(a(0), Eigen::Vector3d::UnitZ()) * AngleAxisd(a(1), Eigen::Vector3d::UnitY()) *
            AngleAxisd(a(2), Eigen::Vector3d::UnitZ()))
        .toRotationMatrix();
}

Eigen::Vector3d zyzFromRotation(const Eigen::Matrix3d& r, bool* singular)
{
    // R = Rz(phi) Ry(theta) Rz(psi): R(2,2) = cos theta, R(0,2) = c_phi s_theta, R(1,2) = s_phi s_theta,
    // R(2,0) = -s_theta c_psi, R(2,1) = s_theta s_psi.
    const double st = std::hypot(r(0, 2), r(1, 2));
    const double theta = std::atan2(st, r(2, 2));
    const bool atSingularity = st < 1e-12;
    if (singular) *singular = atSingularity;
    if (atSingularity) {
        // theta = 0: R = Rz(phi + psi); theta = pi: R = Rz(phi - psi) Ry(pi). psi = 0 by convention.
        const double phi = std::atan2(r(1, 0), r(0, 0));
        return {r(2, 2) > 0 ? phi : std::atan2(-r(0, 1), r(1, 1)) , theta, 0.0};
    }
    return {std::atan2(r(1, 2), r(0, 2)), theta, std::atan2(r(2, 1), -r(2, 0))};
}

Eigen::Matrix3d angularVelocityMap(const Eigen::Vector3d& rpy)
{
    return gough_stewart_detail::orientation<double>(rpy, Eigen::Vector3d::Zero()).E;
}

LegGeometry legGeometry(const GoughStewart& h, const Vector6d& pose)
{
    LegGeometry g;
    const Eigen::Matrix3d R = rotationFromRollPitchYaw(pose.tail<3>());
    for (int i = 0; i < 6; ++i) {
        g.platformJoints[i] = pose.head<3>() + R * h.platformPoints[i];
        g.legVectors[i] = g.platformJoints[i] - h.basePoints[i];
        g.lengths[i] = g.legVectors[i].norm();
        g.axes[i] = g.legVectors[i] / g.lengths[i];
    }
    return g;
}

Vector6d legLengths(const GoughStewart& h, const Vector6d& pose) { return legGeometry(h, pose).lengths; }

Matrix6d inverseJacobian(const GoughStewart& h, const Vector6d& pose)
{
    const Eigen::Matrix3d R = rotationFromRollPitchYaw(pose.tail<3>());
    const LegGeometry g = legGeometry(h, pose);
    Matrix6d j;
    for (int i = 0; i < 6; ++i) {
        j.block<1, 3>(i, 0) = g.axes[i].transpose();
        j.block<1, 3>(i, 3) = (R * h.platformPoints[i]).cross(g.axes[i]).transpose();
    }
    return j;
}

Matrix6d inverseJacobianDerivative(const GoughStewart& h, const Vector6d& pose, const Vector6d& rate)
{
    using namespace gough_stewart_detail;
    const PlatformMotion<double> m = platformMotion<double>(pose, rate, Vector6d::Zero());
    Matrix6d jd;
    for (int i = 0; i < 6; ++i) {
        const LegMotion<double> g = legMotion<double>(h, i, m);
        // Row (e^T, (r x e)^T): d/dt = (e_dot^T, ((omega x r) x e + r x e_dot)^T).
        jd.block<1, 3>(i, 0) = g.ed.transpose();
        jd.block<1, 3>(i, 3) = (m.omega.cross(g.r).cross(g.e) + g.r.cross(g.ed)).transpose();
    }
    return jd;
}

Matrix6d legLengthJacobian(const GoughStewart& h, const Vector6d& pose)
{
    Matrix6d map = Matrix6d::Identity();
    map.bottomRightCorner<3, 3>() = angularVelocityMap(pose.tail<3>());
    return inverseJacobian(h, pose) * map;
}

ForwardKinematicsResult forwardKinematics(const GoughStewart& h, const Vector6d& lengths, const std::optional<Vector6d>& guess,
                                          double tolerance, int maxIterations)
{
    ForwardKinematicsResult r;
    r.pose = guess.value_or(h.homePose);
    if (!lengths.allFinite() || (lengths.array() <= 0.0).any()) {
        r.message = "leg lengths must be finite and > 0";
        return r;
    }
    const double scale = h.legMax + h.basePoints[0].norm() + h.platformPoints[0].norm();
    for (r.iterations = 0;; ++r.iterations) {
        const Vector6d residual = legLengths(h, r.pose) - lengths;
        r.residual = residual.cwiseAbs().maxCoeff();
        if (r.residual <= tolerance) {
            r.converged = true;
            return r;
        }
        if (r.iterations >= maxIterations) {
            r.message = "Newton did not converge in " + std::to_string(maxIterations) + " iterations (residual " +
                        std::to_string(r.residual) + " m): the lengths may not close, try another guess";
            return r;
        }
        const Eigen::PartialPivLU<Matrix6d> lu(legLengthJacobian(h, r.pose));
        const double det = lu.determinant();
        if (!std::isfinite(det) || std::abs(det) < 1e-14) {
            r.message = "the leg Jacobian is singular at iteration " + std::to_string(r.iterations) + " (a singular pose)";
            return r;
        }
        Vector6d step = lu.solve(residual);
        // Keep each step within a tenth of the machine's size: a far guess then walks in, not off.
        const double big = std::max(step.head<3>().norm() / (0.1 * scale), step.tail<3>().norm() / 0.3);
        if (big > 1.0) step /= big;
        r.pose -= step;
        if (!r.pose.allFinite() || r.pose.head<3>().norm() > 10.0 * scale || std::abs(r.pose[4]) > 1.55) {
            r.message = "Newton diverged at iteration " + std::to_string(r.iterations + 1) +
                        " (the pose left the machine's reach or pitch reached ±90 deg)";
            return r;
        }
    }
}

HexapodSingularity singularityMeasures(const GoughStewart& h, const Vector6d& pose)
{
    const Matrix6d j = inverseJacobian(h, pose);
    const double home = inverseJacobian(h, h.homePose).determinant();
    const Eigen::JacobiSVD<Matrix6d> svd(j);
    const auto& s = svd.singularValues();
    return {j.determinant() / home, s(5) > 0 ? s(0) / s(5) : std::numeric_limits<double>::infinity()};
}

std::vector<std::string> workspaceViolations(const GoughStewart& h, const Vector6d& pose)
{
    static const char* names[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
    std::vector<std::string> out;
    for (int i = 0; i < 6; ++i)
        if (!(pose[i] >= h.poseMin[i] && pose[i] <= h.poseMax[i]))
            out.push_back(std::string(names[i]) + " is outside the pose box [" + std::to_string(h.poseMin[i]) + ", " +
                          std::to_string(h.poseMax[i]) + "]");
    const Vector6d l = legLengths(h, pose);
    std::string legs, lengths;  // one reason for all the legs past their strokes
    int past = 0;
    for (int i = 0; i < 6; ++i)
        if (!(l[i] >= h.legMin && l[i] <= h.legMax)) {
            if (past++ > 0) {
                legs += ", ";
                lengths += ", ";
            }
            legs += std::to_string(i + 1);
            lengths += std::to_string(l[i]);
        }
    if (past > 0)
        out.push_back((past == 1 ? "leg " : "legs ") + legs + " would be " + lengths + " m, outside " + (past == 1 ? "its" : "their") +
                      " stroke [" + std::to_string(h.legMin) + ", " + std::to_string(h.legMax) + "] m");
    if (!(singularityMeasures(h, pose).relativeDeterminant > 0.0)) out.push_back("the pose is at or past a singularity (det J^-1 changed sign)");
    return out;
}

std::optional<std::string> workspaceViolation(const GoughStewart& h, const Vector6d& pose)
{
    const std::vector<std::string> all = workspaceViolations(h, pose);
    return all.empty() ? std::nullopt : std::optional<std::string>(all.front());
}

}  // namespace variplan
