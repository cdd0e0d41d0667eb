#include "dynamics/GoughStewartDynamics.h"

#include "dynamics/GoughStewartDynamicsT.h"

#include <Eigen/LU>
#include <cmath>

namespace variplan {

using namespace gough_stewart_detail;

Matrix6d hexapodMassMatrix(const GoughStewart& h, const Vector6d& q)
{
    const PlatformMotion<double> m = platformMotion<double>(q, Vector6d::Zero(), Vector6d::Zero());
    Matrix6d M = Matrix6d::Zero();
    Mat36<double> j;
    Eigen::Vector3d unused;
    platformPointMotion<double>(m, m.o.R * h.platformCentreOfMass, j, unused);
    M += h.platformMass * j.transpose() * j;
    const Eigen::Matrix3d inertia = m.o.R * h.platformInertia * m.o.R.transpose();
    M.bottomRightCorner<3, 3>() += m.o.E.transpose() * inertia * m.o.E;
    for (int i = 0; i < 6; ++i) {
        const LegMotion<double> leg = legMotion<double>(h, i, m);
        const Mat36<double> jc = h.cylinderOffset * leg.je;
        const Mat36<double> jd = leg.e * leg.jl + (leg.l - h.pistonOffset) * leg.je;
        M += h.cylinderMass * jc.transpose() * jc + h.pistonMass * jd.transpose() * jd;
    }
    if (h.actuator.enabled) {
        // The reflected screw and motor inertia moves with each leg's length rate.
        const Matrix6d jl = legLengthJacobian(h, q);
        M += h.actuator.reflectedMass() * jl.transpose() * jl;
    }
    return M;
}

double hexapodKineticEnergy(const GoughStewart& h, const Vector6d& q, const Vector6d& qd)
{
    // Velocities body by body (not through M): the platform's centre of mass and angular velocity,
    // each cylinder's centre turning about its base joint, each piston's centre turning and sliding.
    const Eigen::Matrix3d R = rotationFromRollPitchYaw(q.tail<3>());
    const Eigen::Vector3d omega = angularVelocityMap(q.tail<3>()) * qd.tail<3>();
    const Eigen::Vector3d rc = R * h.platformCentreOfMass;
    const Eigen::Vector3d vg = qd.head<3>() + omega.cross(rc);
    const Eigen::Matrix3d inertia = R * h.platformInertia * R.transpose();
    double t = 0.5 * h.platformMass * vg.squaredNorm() + 0.5 * omega.dot(inertia * omega);
    for (int i = 0; i < 6; ++i) {
        const Eigen::Vector3d r = R * h.platformPoints[i];
        const Eigen::Vector3d leg = q.head<3>() + r - h.basePoints[i];
        const double l = leg.norm();
        const Eigen::Vector3d e = leg / l;
        const Eigen::Vector3d v = qd.head<3>() + omega.cross(r);  // platform joint's velocity
        const double ld = e.dot(v);
        const Eigen::Vector3d ed = (v - ld * e) / l;
        t += 0.5 * h.cylinderMass * (h.cylinderOffset * ed).squaredNorm();
        t += 0.5 * h.pistonMass * (ld * e + (l - h.pistonOffset) * ed).squaredNorm();
        if (h.actuator.enabled) t += 0.5 * h.actuator.reflectedMass() * ld * ld;
    }
    return t;
}

HexapodBodies hexapodBodies(const GoughStewart& h, const Vector6d& q)
{
    HexapodBodies b;
    b.rotation = rotationFromRollPitchYaw(q.tail<3>());
    b.platformCentre = q.head<3>() + b.rotation * h.platformCentreOfMass;
    const LegGeometry g = legGeometry(h, q);
    for (int i = 0; i < 6; ++i) {
        b.cylinderCentres[i] = h.basePoints[i] + h.cylinderOffset * g.axes[i];
        b.pistonCentres[i] = h.basePoints[i] + (g.lengths[i] - h.pistonOffset) * g.axes[i];
    }
    return b;
}

double hexapodPotentialEnergy(const GoughStewart& h, const Vector6d& q)
{
    const HexapodBodies b = hexapodBodies(h, q);
    double v = h.platformMass * b.platformCentre.z();
    for (int i = 0; i < 6; ++i) v += h.cylinderMass * b.cylinderCentres[i].z() + h.pistonMass * b.pistonCentres[i].z();
    return h.gravity * v;
}

Vector6d hexapodLegForces(const GoughStewart& h, const Vector6d& q, const Vector6d& qd, const Vector6d& qdd, const Vector6d* wrench)
{
    return legForces<double>(h, q, qd, qdd, wrench);
}

Vector6d hexapodAcceleration(const GoughStewart& h, const Vector6d& q, const Vector6d& qd, const Vector6d& tau, const Vector6d* wrench)
{
    // tau(qdd) = A qdd + b exactly (accelerations enter linearly), so A's columns are differences.
    const Vector6d b = legForces<double>(h, q, qd, Vector6d::Zero(), wrench);
    Matrix6d A;
    for (int j = 0; j < 6; ++j) A.col(j) = legForces<double>(h, q, qd, Vector6d::Unit(j), wrench) - b;
    return A.partialPivLu().solve(tau - b);
}

Vector6d hexapodLegRates(const GoughStewart& h, const Vector6d& q, const Vector6d& qd) { return legLengthJacobian(h, q) * qd; }

double hexapodDissipatedPower(const GoughStewart& h, const Vector6d& ld)
{
    double p = 0.0;
    for (int i = 0; i < 6; ++i) {
        if (h.actuator.enabled) p += h.actuator.reflectedDamping() * ld[i] * ld[i];
        if (h.friction.enabled) p += (h.friction.viscous * ld[i] + h.friction.coulomb * stableTanh(ld[i] / h.friction.smoothing)) * ld[i];
    }
    return p;
}

}  // namespace variplan
