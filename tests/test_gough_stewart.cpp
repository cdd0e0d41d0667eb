// The 6-DOF Gough-Stewart platform (seed 001 section 3): kinematics against independent computations
// (finite differences, round trips, the paper's ZYZ angles) and the dynamics against the Lagrangian
// by finite differences of the energies, virtual work at rest, energy balance of a simulated motion,
// and closed forms where symmetry gives one.
#include "dynamics/GoughStewartDynamics.h"
#include "dynamics/GoughStewartDynamicsT.h"
#include "dynamics/GoughStewartForceDerivatives.h"
#include "model/GenericLinearSolve.h"
#include "planning/NestedAutoDiff.h"
#include "model/GoughStewart.h"
#include "planning/GoughStewartPlanningRobot.h"

#include "common/ValidationReport.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <QtTest>
#include <random>

using namespace variplan;

namespace {
/// Poses spread over the default box, level and tilted.
std::vector<Vector6d> samplePoses()
{
    std::vector<Vector6d> poses;
    poses.push_back(GoughStewart::seed001().homePose);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < 8; ++i)
        poses.push_back((Vector6d() << 0.15 * u(rng), 0.15 * u(rng), 1.0 + 0.15 * u(rng), 0.25 * u(rng), 0.25 * u(rng), 0.3 * u(rng)).finished());
    return poses;
}

Vector6d randomRate(std::mt19937& rng, double scale)
{
    std::uniform_real_distribution<double> u(-scale, scale);
    Vector6d v;
    for (int i = 0; i < 6; ++i) v[i] = u(rng);
    return v;
}

GoughStewart withoutStrutMasses()
{
    GoughStewart h = GoughStewart::seed001();
    h.cylinderMass = h.pistonMass = 0.0;
    return h;
}

/// Central difference of f along direction d (a 6-vector of coordinates).
template <class F>
Vector6d centralDifference(F&& f, const Vector6d& q, const Vector6d& d, double eps)
{
    // Evaluated here: an Eigen expression returned by `auto` would refer to the temporaries f made.
    return (f(q + eps * d) - f(q - eps * d)) / (2.0 * eps);
}
}  // namespace

class TestGoughStewart : public QObject {
    Q_OBJECT
private slots:
    void defaultGeometryIsValidAndSymmetric()
    {
        const GoughStewart h = GoughStewart::seed001();
        h.validate();
        const Vector6d l = legLengths(h, h.homePose);
        // D3 symmetry: at the level centred pose every leg has the same length, inside the stroke.
        QVERIFY((l.array() - l[0]).abs().maxCoeff() < 1e-14);
        QVERIFY(l[0] > h.legMin && l[0] < h.legMax);
        QCOMPARE(singularityMeasures(h, h.homePose).relativeDeterminant, 1.0);
        QVERIFY(!workspaceViolation(h, h.homePose).has_value());
        // No two legs share a joint.
        for (int i = 0; i < 6; ++i)
            for (int j = i + 1; j < 6; ++j) {
                QVERIFY((h.basePoints[i] - h.basePoints[j]).norm() > 0.1);
                QVERIFY((h.platformPoints[i] - h.platformPoints[j]).norm() > 0.1);
            }
    }

    void invalidGeometriesAreNamed()
    {
        GoughStewart h = GoughStewart::seed001();
        h.platformMass = -1;
        h.legMax = 0.5;
        h.basePoints[2] = Eigen::Vector3d(std::nan(""), 0, 0);
        h.platformInertia(0, 0) = 100.0;  // violates the triangle inequality of principal moments
        ValidationReport r;
        h.collectIssues(r);
        QVERIFY(r.find("platform_mass"));
        QVERIFY(r.find("leg_max"));
        QVERIFY(r.find("base_points[2]"));
        QVERIFY(r.find("platform_inertia"));
        // All platform points on one spot: J^-1 loses rank at home.
        GoughStewart s = GoughStewart::seed001();
        for (auto& a : s.platformPoints) a.setZero();
        ValidationReport rs;
        s.collectIssues(rs);
        QVERIFY2(rs.find("base_points") && std::string(rs.find("base_points")->message).find("singular") != std::string::npos,
                 rs.text().c_str());
    }

    void legLengthsAreDistancesBetweenJoints()
    {
        const GoughStewart h = GoughStewart::seed001();
        for (const Vector6d& q : samplePoses()) {
            // Built independently with Eigen's angle-axis rotations (R = Rz(yaw) Ry(pitch) Rx(roll)).
            const Eigen::Matrix3d R = (Eigen::AngleAxisd(q[5], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(q[4], Eigen::Vector3d::UnitY()) *
                                       Eigen::AngleAxisd(q[3], Eigen::Vector3d::UnitX())).toRotationMatrix();
            QVERIFY((R - rotationFromRollPitchYaw(q.tail<3>())).norm() < 1e-14);
            const Vector6d l = legLengths(h, q);
            for (int i = 0; i < 6; ++i) QVERIFY(std::abs(l[i] - (q.head<3>() + R * h.platformPoints[i] - h.basePoints[i]).norm()) < 1e-14);
        }
    }

    void orientationParameterisationsRoundTrip()
    {
        for (const Vector6d& q : samplePoses()) {
            const Eigen::Matrix3d R = rotationFromRollPitchYaw(q.tail<3>());
            QVERIFY((rollPitchYawFromRotation(R) - q.tail<3>()).norm() < 1e-13);
            bool singular = true;
            const Eigen::Vector3d zyz = zyzFromRotation(R, &singular);
            QVERIFY((rotationFromZyz(zyz) - R).norm() < 1e-13);
            QCOMPARE(singular, q.tail<3>().norm() == 0.0);  // only the level pose is at theta = 0
        }
        // The level platform is the ZYZ singularity: only phi + psi is defined there.
        bool singular = false;
        const Eigen::Vector3d zyz = zyzFromRotation(rotationFromRollPitchYaw(Eigen::Vector3d(0, 0, 0.4)), &singular);
        QVERIFY(singular);
        QVERIFY(std::abs(zyz[0] + zyz[2] - 0.4) < 1e-14 && zyz[1] == 0.0);
        // The paper's eq. 1 written out (first row): c_phi c_theta c_psi - s_phi s_psi, ...
        const double phi = 0.3, theta = 0.2, psi = -0.5;
        const Eigen::Matrix3d R = rotationFromZyz({phi, theta, psi});
        using std::cos, std::sin;
        QVERIFY(std::abs(R(0, 0) - (cos(phi) * cos(theta) * cos(psi) - sin(phi) * sin(psi))) < 1e-15);
        QVERIFY(std::abs(R(2, 2) - cos(theta)) < 1e-15);
        QVERIFY(std::abs(R(0, 2) - cos(phi) * sin(theta)) < 1e-15);
    }

    void inverseJacobianMatchesFiniteDifferences()
    {
        const GoughStewart h = GoughStewart::seed001();
        std::mt19937 rng(3);
        for (const Vector6d& q : samplePoses()) {
            const Vector6d qd = randomRate(rng, 0.5);
            const Vector6d fd = centralDifference([&](const Vector6d& x) { return legLengths(h, x); }, q, qd, 1e-6);
            const Matrix6d dl = legLengthJacobian(h, q);
            QVERIFY((dl * qd - fd).norm() < 1e-8);
            // J^-1 acts on the twist (p_dot, omega), omega = E(rpy) rpy_dot.
            Vector6d twist;
            twist << qd.head<3>(), angularVelocityMap(q.tail<3>()) * qd.tail<3>();
            QVERIFY((inverseJacobian(h, q) * twist - fd).norm() < 1e-8);
            // omega from the rotation itself: skew(omega) = R_dot R^T.
            const Eigen::Matrix3d R = rotationFromRollPitchYaw(q.tail<3>());
            const double eps = 1e-6;
            const Eigen::Matrix3d Rd = (rotationFromRollPitchYaw(q.tail<3>() + eps * qd.tail<3>()) -
                                        rotationFromRollPitchYaw(q.tail<3>() - eps * qd.tail<3>())) / (2 * eps);
            const Eigen::Matrix3d W = Rd * R.transpose();
            QVERIFY((Eigen::Vector3d(W(2, 1), W(0, 2), W(1, 0)) - twist.tail<3>()).norm() < 1e-8);
            // eq. 13: d(J^-1)/dt by differences along the motion.
            const Matrix6d jd = (inverseJacobian(h, q + eps * qd) - inverseJacobian(h, q - eps * qd)) / (2 * eps);
            QVERIFY((inverseJacobianDerivative(h, q, qd) - jd).norm() < 1e-7);
        }
    }

    void forwardKinematicsRecoversThePose()
    {
        const GoughStewart h = GoughStewart::seed001();
        for (const Vector6d& q : samplePoses()) {
            const ForwardKinematicsResult r = forwardKinematics(h, legLengths(h, q));
            QVERIFY2(r.converged, r.message.c_str());
            QVERIFY((r.pose - q).norm() < 1e-10);
            QVERIFY(r.iterations > 0 || q == h.homePose);
            QVERIFY(r.iterations < 10);  // Newton from the home pose: quadratic once close
            QVERIFY(r.residual <= 1e-12);
        }
        // Lengths that cannot close: legs far shorter than the joints' distances on any pose.
        const ForwardKinematicsResult bad = forwardKinematics(h, Vector6d::Constant(0.05));
        QVERIFY(!bad.converged);
        QVERIFY(!bad.message.empty());
        const ForwardKinematicsResult nan = forwardKinematics(h, Vector6d::Constant(std::nan("")));
        QVERIFY(!nan.converged);
        QVERIFY(nan.message.find("finite") != std::string::npos);
    }

    void singularityMeasuresAndWorkspace()
    {
        const GoughStewart h = GoughStewart::seed001();
        // Turning the platform about z by ~90 deg brings the legs to the classic type-2
        // singularity of the semi-regular hexapod: det J^-1 falls and changes sign on the way.
        double previous = 1.0;
        bool crossed = false;
        for (double yaw = 0.0; yaw < 1.8; yaw += 0.02) {
            Vector6d q = h.homePose;
            q[5] = yaw;
            const HexapodSingularity s = singularityMeasures(h, q);
            if (s.relativeDeterminant <= 0.0 && previous > 0.0) crossed = true;
            previous = s.relativeDeterminant;
        }
        QVERIFY(crossed);
        Vector6d q = h.homePose;
        q[0] = 1.0;
        QVERIFY(workspaceViolation(h, q)->find("x is outside") != std::string::npos);
        q = h.homePose;
        q[2] = 0.76;  // inside the box, but the legs get shorter than their stroke
        GoughStewart shortStroke = h;
        shortStroke.legMin = 0.95;
        QVERIFY(workspaceViolation(shortStroke, q)->find("stroke") != std::string::npos);
        QVERIFY(singularityMeasures(h, h.homePose).conditionNumber > 1.0);
    }

    void massMatrixAndKineticEnergyFromBodyVelocities()
    {
        const GoughStewart h = GoughStewart::seed001();
        std::mt19937 rng(11);
        for (const Vector6d& q : samplePoses()) {
            const Vector6d qd = randomRate(rng, 0.6);
            const Matrix6d M = hexapodMassMatrix(h, q);
            QVERIFY((M - M.transpose()).norm() < 1e-12 * M.norm());
            QVERIFY(Eigen::SelfAdjointEigenSolver<Matrix6d>(M).eigenvalues().minCoeff() > 0);
            const double t = hexapodKineticEnergy(h, q, qd);
            QVERIFY(std::abs(t - 0.5 * qd.dot(M * qd)) < 1e-12 * (1 + t));
            // Every body's velocity by differences of its position along the motion, and the
            // platform's angular velocity from R_dot R^T: the energy owes nothing to the Jacobians.
            const double eps = 1e-6;
            const HexapodBodies a = hexapodBodies(h, q + eps * qd), b = hexapodBodies(h, q - eps * qd), c = hexapodBodies(h, q);
            const Eigen::Matrix3d W = (a.rotation - b.rotation) / (2 * eps) * c.rotation.transpose();
            const Eigen::Vector3d omega(W(2, 1), W(0, 2), W(1, 0));
            const Eigen::Matrix3d I = c.rotation * h.platformInertia * c.rotation.transpose();
            double tf = 0.5 * h.platformMass * ((a.platformCentre - b.platformCentre) / (2 * eps)).squaredNorm() + 0.5 * omega.dot(I * omega);
            for (int i = 0; i < 6; ++i) {
                tf += 0.5 * h.cylinderMass * ((a.cylinderCentres[i] - b.cylinderCentres[i]) / (2 * eps)).squaredNorm();
                tf += 0.5 * h.pistonMass * ((a.pistonCentres[i] - b.pistonCentres[i]) / (2 * eps)).squaredNorm();
            }
            QVERIFY2(std::abs(t - tf) < 1e-7 * (1 + t), qPrintable(QString("%1 vs %2").arg(t).arg(tf)));
        }
    }

    void forcesFollowLagrangesEquations_data()
    {
        QTest::addColumn<bool>("offsetCentreOfMass");
        QTest::newRow("centred platform") << false;
        QTest::newRow("offset centre of mass") << true;
    }

    void forcesFollowLagrangesEquations()
    {
        // (dl/dq)^T tau = d/dt dT/dqd - dT/dq + dV/dq, the right side by finite differences of the
        // energies alone along q(t) = q + qd t + qdd t^2 / 2.
        QFETCH(bool, offsetCentreOfMass);
        GoughStewart h = GoughStewart::seed001();
        if (offsetCentreOfMass) h.platformCentreOfMass = Eigen::Vector3d(0.05, -0.03, 0.1);
        std::mt19937 rng(5);
        for (const Vector6d& q : samplePoses()) {
            const Vector6d qd = randomRate(rng, 0.8), qdd = randomRate(rng, 3.0);
            const double e = 1e-5;
            auto dTdqd = [&](const Vector6d& x, const Vector6d& xd) {
                Vector6d g;
                for (int j = 0; j < 6; ++j) {
                    const Vector6d d = Vector6d::Unit(j) * e;
                    g[j] = (hexapodKineticEnergy(h, x, xd + d) - hexapodKineticEnergy(h, x, xd - d)) / (2 * e);
                }
                return g;
            };
            const double dt = 1e-5;
            const Vector6d ddt = (dTdqd(q + qd * dt + 0.5 * qdd * dt * dt, qd + qdd * dt) -
                                  dTdqd(q - qd * dt + 0.5 * qdd * dt * dt, qd - qdd * dt)) / (2 * dt);
            Vector6d dTdq, dVdq;
            for (int j = 0; j < 6; ++j) {
                const Vector6d d = Vector6d::Unit(j) * e;
                dTdq[j] = (hexapodKineticEnergy(h, q + d, qd) - hexapodKineticEnergy(h, q - d, qd)) / (2 * e);
                dVdq[j] = (hexapodPotentialEnergy(h, q + d) - hexapodPotentialEnergy(h, q - d)) / (2 * e);
            }
            const Vector6d lagrange = ddt - dTdq + dVdq;
            const Vector6d fromForces = legLengthJacobian(h, q).transpose() * hexapodLegForces(h, q, qd, qdd);
            QVERIFY2((lagrange - fromForces).norm() < 1e-5 * (1 + lagrange.norm()),
                     qPrintable(QString("|diff| %1 of %2").arg((lagrange - fromForces).norm()).arg(lagrange.norm())));
        }
    }

    void staticForcesByVirtualWork()
    {
        // At rest, F . delta l = delta V for every virtual displacement.
        const GoughStewart h = GoughStewart::seed001();
        std::mt19937 rng(9);
        for (const Vector6d& q : samplePoses()) {
            const Vector6d tau = hexapodLegForces(h, q, Vector6d::Zero(), Vector6d::Zero());
            for (int k = 0; k < 3; ++k) {
                const Vector6d d = randomRate(rng, 1.0);
                const double eps = 1e-6;
                const double dV = (hexapodPotentialEnergy(h, q + eps * d) - hexapodPotentialEnergy(h, q - eps * d)) / (2 * eps);
                const double dl = tau.dot((legLengths(h, q + eps * d) - legLengths(h, q - eps * d)) / (2 * eps));
                QVERIFY(std::abs(dV - dl) < 1e-6 * (1 + std::abs(dV)));
            }
        }
    }

    void symmetricVerticalMotionHasAClosedForm()
    {
        // Massless struts, level centred platform, pure vertical acceleration: by the D3 symmetry all
        // six legs carry the same force, and the vertical balance gives F = m (g + z_dd) / (6 e_z).
        const GoughStewart h = withoutStrutMasses();
        const Vector6d q = h.homePose;
        const LegGeometry g = legGeometry(h, q);
        for (double zdd : {0.0, 2.0, -4.0}) {
            Vector6d qdd = Vector6d::Zero();
            qdd[2] = zdd;
            const Vector6d tau = hexapodLegForces(h, q, Vector6d::Zero(), qdd);
            const double expected = h.platformMass * (h.gravity + zdd) / (6.0 * g.axes[0].z());
            QVERIFY((tau.array() - expected).abs().maxCoeff() < 1e-10 * std::abs(expected) + 1e-12);
        }
        // An external wrench that carries the platform's weight leaves the legs with nothing to do.
        const Vector6d lift = (Vector6d() << 0, 0, h.platformMass * h.gravity, 0, 0, 0).finished();
        QVERIFY(hexapodLegForces(h, q, Vector6d::Zero(), Vector6d::Zero(), &lift).norm() < 1e-10);
        // A moment about z at the level pose: the legs' tangential components answer, equally by symmetry.
        const Vector6d twist = (Vector6d() << 0, 0, 0, 0, 0, 10.0).finished();
        const Vector6d tz = hexapodLegForces(h, q, Vector6d::Zero(), Vector6d::Zero(), &twist) -
                            hexapodLegForces(h, q, Vector6d::Zero(), Vector6d::Zero());
        QVERIFY((tz.cwiseAbs().array() - std::abs(tz[0])).abs().maxCoeff() < 1e-10);
        QVERIFY(std::abs(tz[0]) > 1.0);
    }

    void inverseAndForwardDynamicsAgree()
    {
        GoughStewart h = GoughStewart::seed001();
        h.actuator.enabled = h.friction.enabled = true;
        std::mt19937 rng(13);
        for (const Vector6d& q : samplePoses()) {
            const Vector6d qd = randomRate(rng, 0.5), qdd = randomRate(rng, 2.0);
            const Vector6d tau = hexapodLegForces(h, q, qd, qdd);
            QVERIFY((hexapodAcceleration(h, q, qd, tau) - qdd).norm() < 1e-9 * (1 + qdd.norm()));
        }
    }

    void energyBalanceInForwardSimulation_data()
    {
        QTest::addColumn<bool>("losses");
        QTest::newRow("conservative") << false;
        QTest::newRow("actuators and friction") << true;
    }

    void energyBalanceInForwardSimulation()
    {
        // Leg forces that vary in time drive the platform; RK4 integrates the forward dynamics and the
        // actuators' work, and work = delta(T + V) + dissipated energy along the simulated motion.
        QFETCH(bool, losses);
        GoughStewart h = GoughStewart::seed001();
        h.actuator.enabled = h.friction.enabled = losses;
        h.friction.smoothing = 0.05;  // a smooth Coulomb law, so RK4's error stays small
        const Vector6d hold = hexapodLegForces(h, h.homePose, Vector6d::Zero(), Vector6d::Zero());
        auto forces = [&](double t) {
            Vector6d f = hold;
            for (int i = 0; i < 6; ++i) f[i] += 30.0 * std::sin(3.0 * t + i);
            return f;
        };
        // State s = (q, qd, work, dissipated).
        using State = Eigen::Matrix<double, 14, 1>;
        auto rate = [&](double t, const State& s) {
            const Vector6d q = s.head<6>(), qd = s.segment<6>(6);
            const Vector6d ld = hexapodLegRates(h, q, qd);
            State r;
            r.head<6>() = qd;
            r.segment<6>(6) = hexapodAcceleration(h, q, qd, forces(t));
            r[12] = forces(t).dot(ld);
            r[13] = hexapodDissipatedPower(h, ld);
            return r;
        };
        State s = State::Zero();
        s.head<6>() = h.homePose;
        const double e0 = hexapodKineticEnergy(h, s.head<6>(), s.segment<6>(6)) + hexapodPotentialEnergy(h, s.head<6>());
        const double dt = 1e-3;
        for (int k = 0; k < 800; ++k) {
            const double t = k * dt;
            const State k1 = rate(t, s), k2 = rate(t + dt / 2, s + dt / 2 * k1), k3 = rate(t + dt / 2, s + dt / 2 * k2),
                        k4 = rate(t + dt, s + dt * k3);
            s += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        }
        const double e1 = hexapodKineticEnergy(h, s.head<6>(), s.segment<6>(6)) + hexapodPotentialEnergy(h, s.head<6>());
        QVERIFY((s.head<6>() - h.homePose).norm() > 1e-3);  // it did move
        QVERIFY2(std::abs(s[12] - (e1 - e0) - s[13]) < 1e-6 * (std::abs(s[12]) + std::abs(e1 - e0) + 1e-3),
                 qPrintable(QString("work %1, dE %2, lost %3").arg(s[12]).arg(e1 - e0).arg(s[13])));
        if (losses) QVERIFY(s[13] > 0.0);
    }

    void closedFormDerivativesMatchNestedAutoDiff_data()
    {
        QTest::addColumn<bool>("actuator");
        QTest::addColumn<bool>("friction");
        QTest::addColumn<bool>("struts");
        QTest::newRow("rigid") << false << false << true;
        QTest::newRow("actuator and friction") << true << true << true;
        QTest::newRow("platform alone") << false << true << false;
    }

    // The planner's closed-form sweeps (tau, its Jacobian, the weighted Hessian) against Eigen's AD of
    // the generic model: forward AD over all 18 variables for the Jacobian, the plain nested Hessian
    // over all 18 (not the affine shortcut) for c^T tau, at random states over the pose box, leg
    // speeds through the friction's smoothing band included.
    void closedFormDerivativesMatchNestedAutoDiff()
    {
        QFETCH(bool, actuator);
        QFETCH(bool, friction);
        QFETCH(bool, struts);
        GoughStewart h = struts ? GoughStewart::seed001() : withoutStrutMasses();
        h.actuator.enabled = actuator;
        h.friction.enabled = friction;
        h.friction.smoothing = 0.05;
        h.platformCentreOfMass = Eigen::Vector3d(0.01, -0.02, 0.03);  // off the origin: the rc terms count
        std::mt19937 rng(11);
        using Ad18 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 18, 1>>;
        const std::vector<Vector6d> poses = samplePoses();
        for (int trial = 0; trial < 18; ++trial) {
            const Vector6d q = poses[static_cast<std::size_t>(trial) % poses.size()], qd = randomRate(rng, 0.4), qdd = randomRate(rng, 3.0),
                           c = randomRate(rng, 1.0);
            GoughStewartForceDerivatives closed;
            goughStewartForceDerivatives(h, q, qd, qdd, &c, closed);
            gough_stewart_detail::Vec6<Ad18> qa, qda, qdda;
            for (int i = 0; i < 6; ++i) {
                qa(i) = Ad18(q[i], 18, i);
                qda(i) = Ad18(qd[i], 18, 6 + i);
                qdda(i) = Ad18(qdd[i], 18, 12 + i);
            }
            const gough_stewart_detail::Vec6<Ad18> tau = gough_stewart_detail::legForces<Ad18>(h, qa, qda, qdda);
            for (int i = 0; i < 6; ++i) {
                QVERIFY2(std::abs(closed.tau[i] - tau(i).value()) <= 1e-11 * (1 + std::abs(tau(i).value())), qPrintable(QString("trial %1 tau %2").arg(trial).arg(i)));
                const double scale = 1 + tau(i).derivatives().cwiseAbs().maxCoeff();
                const double err = (closed.jacobian.row(i).transpose() - tau(i).derivatives()).cwiseAbs().maxCoeff();
                QVERIFY2(err <= 1e-10 * scale, qPrintable(QString("trial %1 row %2: Jacobian off by %3 of %4").arg(trial).arg(i).arg(err).arg(scale)));
            }
            Eigen::Matrix<double, 18, 1> y;
            y << q, qd, qdd;
            const Eigen::Matrix<double, 18, 18> hess = nestedHessian<18>(y, [&](const auto& v) {
                using S = typename std::decay_t<decltype(v)>::Scalar;
                const gough_stewart_detail::Vec6<S> f = gough_stewart_detail::legForces<S>(
                    h, gough_stewart_detail::Vec6<S>(v.template head<6>()), gough_stewart_detail::Vec6<S>(v.template segment<6>(6)),
                    gough_stewart_detail::Vec6<S>(v.template tail<6>()));
                S sum(0.0);
                for (int i = 0; i < 6; ++i) sum += c[i] * f(i);
                return sum;
            });
            const double err = (closed.weightedHessian - hess).cwiseAbs().maxCoeff();
            QVERIFY2(err <= 1e-10 * (1 + hess.cwiseAbs().maxCoeff()),
                     qPrintable(QString("trial %1: Hessian off by %2 of %3").arg(trial).arg(err).arg(hess.cwiseAbs().maxCoeff())));
            QVERIFY(closed.weightedHessian.isApprox(closed.weightedHessian.transpose(), 0.0));
            // The gradient alone is the Jacobian's c-weighted row sum.
            const Eigen::Matrix<double, 18, 1> grad = goughStewartWeightedForceGradient(h, q, qd, qdd, c);
            QVERIFY((grad - closed.jacobian.transpose() * c).cwiseAbs().maxCoeff() <= 1e-11 * (1 + grad.cwiseAbs().maxCoeff()));
        }
    }

    void planningRobotDerivativesMatchFiniteDifferences()
    {
        GoughStewart h = GoughStewart::seed001();
        h.actuator.enabled = h.friction.enabled = true;
        h.friction.smoothing = 0.05;
        const GoughStewartPlanningRobot robot(h, 0.2);
        std::mt19937 rng(21);
        const Vector6d q = samplePoses()[3], qd = randomRate(rng, 0.4), qdd = randomRate(rng, 2.0), c = randomRate(rng, 1.0);
        Eigen::VectorXd tau;
        Eigen::MatrixXd jac, hess;
        const Eigen::VectorXd cw = c;
        robot.forceDerivatives(q, qd, qdd, &cw, tau, jac, &hess);
        QVERIFY((tau - hexapodLegForces(h, q, qd, qdd)).norm() < 1e-10);
        Eigen::Matrix<double, 18, 1> y;
        y << q, qd, qdd;
        auto split = [&](const Eigen::Matrix<double, 18, 1>& x, Eigen::VectorXd& t, Eigen::MatrixXd& j) {
            robot.forceDerivatives(x.segment<6>(0), x.segment<6>(6), x.segment<6>(12), nullptr, t, j, nullptr);
        };
        const double eps = 1e-6;
        for (int k = 0; k < 18; ++k) {
            Eigen::Matrix<double, 18, 1> a = y, b = y;
            a[k] += eps;
            b[k] -= eps;
            Eigen::VectorXd ta, tb;
            Eigen::MatrixXd ja, jb;
            split(a, ta, ja);
            split(b, tb, jb);
            QVERIFY((jac.col(k) - (ta - tb) / (2 * eps)).norm() < 1e-5 * (1 + jac.col(k).norm()));
            const Eigen::VectorXd hk = (ja.transpose() * c - jb.transpose() * c) / (2 * eps);
            QVERIFY2((hess.col(k) - hk).norm() < 1e-4 * (1 + hk.norm()), qPrintable(QString("column %1").arg(k)));
        }
        QVERIFY((hess - hess.transpose()).norm() < 1e-9 * (1 + hess.norm()));
        // Margins and the singularity cost.
        Eigen::VectorXd m;
        Eigen::MatrixXd mj;
        robot.margins(q, m, mj);
        QCOMPARE(m.size(), 13);
        Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(13, 0.1, 1.3);
        const Eigen::MatrixXd ph = robot.positionHessian(q, 0.7, lambda);
        // The closed-form gradient's AD against the nested AD of the value itself (the oracle):
        // 0.7 varpi + lambda^T m with m = (l_i, -l_i, rel).
        const double homeDet = inverseJacobian(h, h.homePose).determinant();
        for (const Vector6d& pose : samplePoses()) {
            const Eigen::Matrix<double, 6, 6> oracle = nestedHessian<6>(pose, [&](const auto& x) {
                using S = typename std::decay_t<decltype(x)>::Scalar;
                const gough_stewart_detail::Vec6<S> l = gough_stewart_detail::legLengths<S>(h, x);
                S value(0.0);
                for (int i = 0; i < 6; ++i) value += lambda[2 * i] * l(i) - lambda[2 * i + 1] * l(i);
                const S rel = GenericLu<S, 6>(gough_stewart_detail::inverseJacobian<S>(h, x)).determinant() / homeDet;
                return S(value + 0.7 / (rel * rel) + lambda[12] * rel);
            });
            const double err = (robot.positionHessian(pose, 0.7, lambda) - oracle).cwiseAbs().maxCoeff();
            QVERIFY2(err <= 1e-10 * (1 + oracle.cwiseAbs().maxCoeff()), qPrintable(QString("position Hessian off by %1").arg(err)));
            const Eigen::MatrixXd strokesOnly = GoughStewartPlanningRobot(h, 0.0).positionHessian(pose, 0.0, lambda.head(12));
            QVERIFY(strokesOnly.allFinite() && strokesOnly.norm() > 0);
        }
        Eigen::VectorXd grad;
        robot.singularityCost(q, &grad);
        for (int k = 0; k < 6; ++k) {
            const Vector6d d = Vector6d::Unit(k) * eps;
            Eigen::VectorXd ma, mb;
            Eigen::MatrixXd ja, jb;
            robot.margins(q + d, ma, ja);
            robot.margins(q - d, mb, jb);
            QVERIFY((mj.col(k) - (ma - mb) / (2 * eps)).norm() < 1e-6);
            Eigen::VectorXd ga, gb;
            robot.singularityCost(q + d, &ga);
            robot.singularityCost(q - d, &gb);
            QVERIFY(std::abs(grad[k] - (robot.singularityCost(q + d, nullptr) - robot.singularityCost(q - d, nullptr)) / (2 * eps)) < 1e-5);
            const Eigen::VectorXd hk = 0.7 * (ga - gb) / (2 * eps) + (ja - jb).transpose() * lambda / (2 * eps);
            QVERIFY((ph.col(k) - hk).norm() < 1e-4 * (1 + hk.norm()));
        }
    }
};

QTEST_GUILESS_MAIN(TestGoughStewart)
#include "test_gough_stewart.moc"
