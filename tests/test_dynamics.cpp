// Dynamics of both robots checked by independent methods: mass matrices symmetric positive
// definite; Coriolis terms against the Lagrange equations evaluated by finite differences;
// gravity against the potential energy's gradient; energy balance in forward simulations
// (work of the actuators = change of kinetic + potential energy, minus what friction took);
// static forces by virtual work; a closed-form two-link check; the planner's closed-form force
// derivatives (PKM and arm) against Eigen's AD of the generic models.
#include "dynamics/PlanarPkmDynamics.h"
#include "dynamics/PlanarPkmDynamicsT.h"
#include "dynamics/PlanarPkmForceDerivatives.h"
#include "dynamics/SerialArmDynamics.h"
#include "dynamics/SerialArmDynamicsT.h"
#include "dynamics/SerialArmForceDerivatives.h"
#include "dynamics/TimedJointTrajectory.h"
#include "model/Kinematics.h"
#include "planning/NestedAutoDiff.h"

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <QtTest>
#include <functional>
#include <random>

using namespace variplan;

namespace {
/// Classical RK4 on a state vector.
template <class F>
Eigen::VectorXd rk4(const F& f, double t, const Eigen::VectorXd& s, double h)
{
    const Eigen::VectorXd k1 = f(t, s), k2 = f(t + h / 2, s + h / 2 * k1), k3 = f(t + h / 2, s + h / 2 * k2),
                          k4 = f(t + h, s + h * k3);
    return s + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

SerialArm testArm()
{
    SerialArm arm = SerialArm::seed000();
    arm.links[1].mass = 3.0;
    arm.links[1].comDistance = 0.2;
    arm.links[1].inertia = 0.07;
    arm.payloadMass = 1.5;
    return arm;
}

PlanarPkm pkmWith(bool actuator, bool friction)
{
    PlanarPkm pkm = PlanarPkm::seed001();
    pkm.actuator.enabled = actuator;
    pkm.friction.enabled = friction;
    return pkm;
}
}  // namespace

class TestDynamics : public QObject {
    Q_OBJECT
private slots:
    void pkmMassMatrixIsSymmetricPositiveDefinite()
    {
        for (bool act : {false, true}) {
            const PlanarPkm pkm = pkmWith(act, false);
            for (const Point2& p : {Point2(0.0, -1.2), Point2(-0.8, -0.72), Point2(0.8, -1.72)}) {
                const Eigen::Matrix2d m = planarPkmMassMatrix(pkm, p);
                QVERIFY((m - m.transpose()).norm() < 1e-12);
                QVERIFY(Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(m).eigenvalues().minCoeff() > 1.0);
            }
            // Moving straight up, every body moves with ydot: M22 = the whole moving mass.
            const double ms = pkm.sliderMass + (act ? pkm.actuator.reflectedMass() : 0.0);
            const Eigen::Matrix2d m = planarPkmMassMatrix(pkm, {0.1, -1.1});
            const Eigen::Vector2d up(0.0, 1.0);
            QVERIFY(std::abs(up.dot(m * up) - (pkm.endEffectorMass + 2 * ms + 2 * pkm.legMass)) < 1e-9);
        }
    }

    void pkmKineticEnergyMatchesRodFormula()
    {
        // Independent: T from the bodies' velocities obtained by differentiating positions.
        const PlanarPkm pkm = PlanarPkm::seed001();
        const Point2 x(0.2, -1.3);
        const Eigen::Vector2d xd(0.4, -0.3);
        const double h = 1e-6;
        const Eigen::Vector2d ydot = (*sliderPositions(pkm, x + h * xd) - *sliderPositions(pkm, x - h * xd)) / (2 * h);
        double t = 0.5 * pkm.endEffectorMass * xd.squaredNorm();
        for (int i = 0; i < 2; ++i) {
            const Eigen::Vector2d va = xd, vb(0.0, ydot[i]);
            t += 0.5 * pkm.sliderMass * ydot[i] * ydot[i] + pkm.legMass / 6.0 * (va.squaredNorm() + va.dot(vb) + vb.squaredNorm());
        }
        QVERIFY(std::abs(t - planarPkmKineticEnergy(pkm, x, xd)) < 1e-8);
    }

    void pkmCoriolisAndGravityFollowLagrange()
    {
        for (bool act : {false, true}) {
            const PlanarPkm pkm = pkmWith(act, false);
            const Point2 x(-0.3, -1.4);
            const Eigen::Vector2d xd(0.5, 0.2);
            const double h = 1e-6;
            // N = Mdot xd - dT/dx, both by central differences of M and T.
            Eigen::Matrix2d mdot = Eigen::Matrix2d::Zero();
            Eigen::Vector2d dT;
            for (int k = 0; k < 2; ++k) {
                const Point2 d = Point2::Unit(k) * h;
                mdot += (planarPkmMassMatrix(pkm, x + d) - planarPkmMassMatrix(pkm, x - d)) / (2 * h) * xd[k];
                dT[k] = (planarPkmKineticEnergy(pkm, x + d, xd) - planarPkmKineticEnergy(pkm, x - d, xd)) / (2 * h);
            }
            const Eigen::Vector2d n = mdot * xd - dT;
            QVERIFY2((n - planarPkmCoriolis(pkm, x, xd)).norm() < 1e-5 * (1 + n.norm()), qPrintable(QString::number((n - planarPkmCoriolis(pkm, x, xd)).norm())));
            Eigen::Vector2d g;
            for (int k = 0; k < 2; ++k) {
                const Point2 d = Point2::Unit(k) * h;
                g[k] = (planarPkmPotentialEnergy(pkm, x + d) - planarPkmPotentialEnergy(pkm, x - d)) / (2 * h);
            }
            QVERIFY((g - planarPkmGravity(pkm, x)).norm() < 1e-5);
            QVERIFY((planarPkmMassMatrixDerivative(pkm, x) - (planarPkmMassMatrix(pkm, x + Point2(h, 0)) - planarPkmMassMatrix(pkm, x - Point2(h, 0))) / (2 * h)).norm() < 1e-5);
        }
    }

    void pkmStaticForcesByVirtualWork()
    {
        // At rest the actuators hold the weight: tau . dl = dV for any small displacement.
        const PlanarPkm pkm = PlanarPkm::seed001();
        for (const Point2& x : {Point2(0.0, -1.2), Point2(0.6, -1.6), Point2(-0.7, -0.8)}) {
            const Eigen::Vector2d tau = planarPkmActuatorForces(pkm, x, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
            for (const Point2& d : {Point2(1e-6, 0.0), Point2(0.0, 1e-6), Point2(7e-7, -4e-7)}) {
                const double work = tau.dot(*sliderPositions(pkm, x + d) - *sliderPositions(pkm, x - d));
                const double dv = planarPkmPotentialEnergy(pkm, x + d) - planarPkmPotentialEnergy(pkm, x - d);
                QVERIFY2(std::abs(work - dv) < 1e-6 * std::abs(dv) + 1e-12, qPrintable(QString("%1 vs %2").arg(work).arg(dv)));
            }
            // Inside the force limits (the digest: about half the moving weight per slider).
            QVERIFY((tau.array().abs() < 450.0).all());
        }
    }

    void pkmEnergyBalanceInForwardSimulation_data()
    {
        QTest::addColumn<bool>("actuator");
        QTest::addColumn<bool>("friction");
        QTest::newRow("rigid") << false << false;
        QTest::newRow("actuators") << true << false;
        QTest::newRow("actuators+friction") << true << true;
    }
    void pkmEnergyBalanceInForwardSimulation()
    {
        QFETCH(bool, actuator);
        QFETCH(bool, friction);
        const PlanarPkm pkm = pkmWith(actuator, friction);
        const Point2 x0(-0.2, -1.2);
        const Eigen::Vector2d hold = planarPkmActuatorForces(pkm, x0, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
        auto tau = [&](double t) { return Eigen::Vector2d(hold + Eigen::Vector2d(12 * std::sin(3 * t), -8 * std::cos(2 * t) + 8)); };
        // State: x, xd, work done by the actuators, energy dissipated.
        auto f = [&](double t, const Eigen::VectorXd& s) {
            const Point2 x = s.head<2>();
            const Eigen::Vector2d xd = s.segment<2>(2);
            const Eigen::Vector2d ldot = planarPkmInverseJacobian(pkm, x) * xd;
            Eigen::VectorXd ds(6);
            ds.head<2>() = xd;
            ds.segment<2>(2) = planarPkmAcceleration(pkm, x, xd, tau(t));
            ds[4] = tau(t).dot(ldot);
            ds[5] = planarPkmDissipativeForces(pkm, ldot).dot(ldot);
            return ds;
        };
        Eigen::VectorXd s = Eigen::VectorXd::Zero(6);
        s.head<2>() = x0;
        const double e0 = planarPkmPotentialEnergy(pkm, x0);
        const double h = 1e-3;
        for (int k = 0; k < 1000; ++k) s = rk4(f, k * h, s, h);
        const Point2 x = s.head<2>();
        const double e1 = planarPkmKineticEnergy(pkm, x, s.segment<2>(2)) + planarPkmPotentialEnergy(pkm, x);
        QVERIFY2((x - x0).norm() > 1e-3, "the test must move the machine");
        QVERIFY(pkm.workspace.contains(x));
        const double balance = s[4] - s[5] - (e1 - e0);
        QVERIFY2(std::abs(balance) < 1e-6 * std::abs(s[4]) + 1e-8, qPrintable(QString("work %1 dissipated %2 dE %3").arg(s[4]).arg(s[5]).arg(e1 - e0)));
        if (friction) QVERIFY(s[5] > 0.0);
    }

    void pkmInverseAndForwardDynamicsAgree()
    {
        const PlanarPkm pkm = pkmWith(true, true);
        const Point2 x(0.4, -1.5);
        const Eigen::Vector2d xd(-0.2, 0.15), xdd(1.0, -0.5);
        const Eigen::Vector2d tau = planarPkmActuatorForces(pkm, x, xd, xdd);
        QVERIFY((planarPkmAcceleration(pkm, x, xd, tau) - xdd).norm() < 1e-9);
    }

    void pkmClosedFormDerivativesMatchNestedAutoDiff_data()
    {
        QTest::addColumn<bool>("actuator");
        QTest::addColumn<bool>("friction");
        QTest::newRow("rigid") << false << false;
        QTest::newRow("actuator and friction") << true << true;
    }

    // The planner's closed-form force derivatives against Eigen's AD of the generic model (the plain
    // nested Hessian over all six variables, not the planner's affine shortcut), at random states over
    // the workspace, slider speeds through the friction's smoothing band included.
    void pkmClosedFormDerivativesMatchNestedAutoDiff()
    {
        QFETCH(bool, actuator);
        QFETCH(bool, friction);
        PlanarPkm pkm = pkmWith(actuator, friction);
        pkm.friction.smoothing = 0.05;  // a band the random speeds land in, so tanh's curvature is tested
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
        for (int trial = 0; trial < 50; ++trial) {
            const Eigen::Vector2d x(0.75 * u(rng), -1.2 + 0.4 * u(rng)), xd(0.3 * u(rng), 0.3 * u(rng)), xdd(4 * u(rng), 4 * u(rng));
            const Eigen::Vector2d c(u(rng), u(rng));
            PlanarPkmForceDerivatives closed;
            planarPkmForceDerivatives(pkm, x, xd, xdd, &c, closed);

            planar_pkm_detail::Vec2<Ad> xa, xda, xdda;
            for (int i = 0; i < 2; ++i) xa(i) = Ad(x[i], 6, i), xda(i) = Ad(xd[i], 6, 2 + i), xdda(i) = Ad(xdd[i], 6, 4 + i);
            const planar_pkm_detail::Vec2<Ad> tau = planar_pkm_detail::actuatorForces<Ad>(pkm, xa, xda, xdda);
            Eigen::Matrix<double, 6, 1> y;
            y << x, xd, xdd;
            const Eigen::Matrix<double, 6, 6> hess = nestedHessian<6>(y, [&](const auto& v) {
                using S = typename std::decay_t<decltype(v)>::Scalar;
                const planar_pkm_detail::Vec2<S> f = planar_pkm_detail::actuatorForces<S>(pkm, planar_pkm_detail::Vec2<S>(v.template head<2>()),
                                                                            planar_pkm_detail::Vec2<S>(v.template segment<2>(2)),
                                                                            planar_pkm_detail::Vec2<S>(v.template tail<2>()));
                return S(c[0] * f(0) + c[1] * f(1));
            });
            for (int i = 0; i < 2; ++i) {
                QVERIFY(std::abs(closed.tau[i] - tau(i).value()) <= 1e-11 * (1 + std::abs(tau(i).value())));
                const double scale = 1 + tau(i).derivatives().cwiseAbs().maxCoeff();
                QVERIFY2((closed.jacobian.row(i).transpose() - tau(i).derivatives()).cwiseAbs().maxCoeff() <= 1e-11 * scale,
                         qPrintable(QString("trial %1 row %2").arg(trial).arg(i)));
            }
            const double err = (closed.weightedHessian - hess).cwiseAbs().maxCoeff();
            QVERIFY2(err <= 1e-10 * (1 + hess.cwiseAbs().maxCoeff()), qPrintable(QString("trial %1: Hessian off by %2").arg(trial).arg(err)));
            QVERIFY(closed.weightedHessian.isApprox(closed.weightedHessian.transpose(), 0.0));
        }
    }

    void serialClosedFormDerivativesMatchNestedAutoDiff_data()
    {
        QTest::addColumn<int>("joints");
        QTest::newRow("2 joints") << 2;
        QTest::newRow("3 joints (seed)") << 3;
        QTest::newRow("6 joints") << 6;
    }

    // The planner's closed-form torque derivatives (absolute angles, Lagrange) against Eigen's AD of
    // the recursive Newton-Euler model: unequal links, COM offsets, inertias and a payload.
    void serialClosedFormDerivativesMatchNestedAutoDiff()
    {
        QFETCH(int, joints);
        std::mt19937 rng(static_cast<unsigned>(11 + joints));
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        SerialArm arm = SerialArm::uniform(joints, 0.4);
        for (ArmLink& l : arm.links) {
            l.length = 0.3 + 0.2 * (u(rng) + 1);
            l.mass = 1.0 + (u(rng) + 1);
            l.comDistance = l.length * (0.5 + 0.3 * u(rng));
            l.inertia = 0.05 + 0.02 * u(rng);
        }
        arm.payloadMass = 1.7;
        const SerialArmForceDerivatives closed(arm);
        constexpr int kMax = 18;
        using Ad = Eigen::AutoDiffScalar<Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMax, 1>>;
        const int n = joints, m = 3 * joints;
        for (int trial = 0; trial < 20; ++trial) {
            Eigen::VectorXd q(n), qd(n), qdd(n), c(n);
            for (int i = 0; i < n; ++i) q[i] = 3 * u(rng), qd[i] = 2 * u(rng), qdd[i] = 5 * u(rng), c[i] = u(rng);
            Eigen::VectorXd tau;
            Eigen::MatrixXd jac, hess;
            closed.derivatives(q, qd, qdd, &c, tau, jac, &hess);
            const Eigen::VectorXd reference = serial_detail::inverseDynamics<double>(arm, q, qd, qdd, true);
            QVERIFY2((tau - reference).cwiseAbs().maxCoeff() <= 1e-11 * (1 + reference.cwiseAbs().maxCoeff()), qPrintable(QString::number(trial)));
            Eigen::VectorXd onlyTau;
            closed.forces(q, qd, qdd, onlyTau);
            QCOMPARE(onlyTau, tau);

            serial_detail::VecX<Ad> qa(n), wa(n), va(n);
            for (int i = 0; i < n; ++i) qa[i] = Ad(q[i], m, i), wa[i] = Ad(qd[i], m, n + i), va[i] = Ad(qdd[i], m, 2 * n + i);
            const serial_detail::VecX<Ad> t = serial_detail::inverseDynamics<Ad>(arm, qa, wa, va, true);
            Eigen::MatrixXd adJac(n, m);
            for (int i = 0; i < n; ++i) adJac.row(i) = t[i].derivatives().transpose();
            QVERIFY2((jac - adJac).cwiseAbs().maxCoeff() <= 1e-11 * (1 + adJac.cwiseAbs().maxCoeff()), qPrintable(QString::number(trial)));

            // Hessian of c^T tau by AD of the AD Jacobian's weighted rows, column by column.
            Eigen::MatrixXd adHess(m, m);
            for (int col = 0; col < m; ++col) {
                using Ad2 = Eigen::AutoDiffScalar<Eigen::Matrix<Ad, Eigen::Dynamic, 1, 0, kMax, 1>>;
                serial_detail::VecX<Ad2> q2(n), w2(n), v2(n);
                auto seed = [&](int index, double value) {
                    Ad2 x;
                    x.value() = Ad(value, 1, 0);
                    x.value().derivatives()[0] = index == col ? 1.0 : 0.0;
                    x.derivatives() = Eigen::Matrix<Ad, Eigen::Dynamic, 1, 0, kMax, 1>::Zero(m);
                    for (int k = 0; k < m; ++k) x.derivatives()[k] = Ad(k == index ? 1.0 : 0.0, 1, 0), x.derivatives()[k].derivatives()[0] = 0.0;
                    return x;
                };
                for (int i = 0; i < n; ++i) q2[i] = seed(i, q[i]), w2[i] = seed(n + i, qd[i]), v2[i] = seed(2 * n + i, qdd[i]);
                const serial_detail::VecX<Ad2> t2 = serial_detail::inverseDynamics<Ad2>(arm, q2, w2, v2, true);
                for (int k = 0; k < m; ++k) {
                    double sum = 0.0;
                    for (int i = 0; i < n; ++i) sum += c[i] * t2[i].derivatives()[k].derivatives()[0];
                    adHess(k, col) = sum;
                }
            }
            const double err = (hess - adHess).cwiseAbs().maxCoeff();
            QVERIFY2(err <= 1e-10 * (1 + adHess.cwiseAbs().maxCoeff()), qPrintable(QString("trial %1: Hessian off by %2").arg(trial).arg(err)));
        }
    }

    void serialMassMatrixAndKineticEnergy()
    {
        const SerialArm arm = testArm();
        std::mt19937 rng(2);
        std::uniform_real_distribution<double> a(-3.0, 3.0);
        for (int trial = 0; trial < 20; ++trial) {
            const Eigen::Vector3d q(a(rng), a(rng), a(rng)), qd(a(rng), a(rng), a(rng));
            const Eigen::MatrixXd m = serialMassMatrix(arm, q);
            QVERIFY((m - m.transpose()).norm() < 1e-12);
            QVERIFY(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m).eigenvalues().minCoeff() > 0.0);
            // Independent kinetic energy: COM velocities by differentiating positions along qd.
            const double h = 1e-6;
            auto comPositions = [&](const Eigen::VectorXd& qq) {
                std::vector<Eigen::Vector2d> c;
                const auto joints = jointPositions(arm, qq);
                for (int i = 0; i < arm.dof(); ++i)
                    c.push_back(joints[i] + (joints[i + 1] - joints[i]) * (arm.links[i].comDistance / arm.links[i].length));
                c.push_back(joints.back());
                return c;
            };
            const auto cp = comPositions(q + h * qd), cm = comPositions(q - h * qd);
            double t = 0.0, w = 0.0;
            for (int i = 0; i < arm.dof(); ++i) {
                w += qd[i];
                t += 0.5 * arm.links[i].mass * ((cp[i] - cm[i]) / (2 * h)).squaredNorm() + 0.5 * arm.links[i].inertia * w * w;
            }
            t += 0.5 * arm.payloadMass * ((cp.back() - cm.back()) / (2 * h)).squaredNorm();
            QVERIFY2(std::abs(t - serialKineticEnergy(arm, q, qd)) < 1e-6 * (1 + t), qPrintable(QString("%1 vs %2").arg(t).arg(serialKineticEnergy(arm, q, qd))));
        }
    }

    void serialCoriolisAndGravityFollowLagrange()
    {
        const SerialArm arm = testArm();
        const Eigen::Vector3d q(0.3, -1.1, 0.7), qd(0.8, -0.4, 1.3);
        const double h = 1e-6;
        Eigen::MatrixXd mdot = Eigen::MatrixXd::Zero(3, 3);
        Eigen::Vector3d dT, dV;
        for (int k = 0; k < 3; ++k) {
            const Eigen::Vector3d d = Eigen::Vector3d::Unit(k) * h;
            mdot += (serialMassMatrix(arm, q + d) - serialMassMatrix(arm, q - d)) / (2 * h) * qd[k];
            dT[k] = (serialKineticEnergy(arm, q + d, qd) - serialKineticEnergy(arm, q - d, qd)) / (2 * h);
            dV[k] = (serialPotentialEnergy(arm, q + d) - serialPotentialEnergy(arm, q - d)) / (2 * h);
        }
        QVERIFY((mdot * qd - dT - serialCoriolis(arm, q, qd)).norm() < 1e-5);
        QVERIFY((dV - serialGravity(arm, q)).norm() < 1e-5);
    }

    void serialStaticTorquesClosedForm()
    {
        SerialArm two = SerialArm::uniform(2, 0.5, 2.0);
        two.links[1].length = 0.4;
        two.links[1].comDistance = 0.1;
        two.payloadMass = 0.5;
        const Eigen::Vector2d q(0.4, 0.9);
        const double g = two.gravity, c1 = std::cos(q[0]), c12 = std::cos(q[0] + q[1]);
        const double tau2 = g * (2.0 * 0.1 + 0.5 * 0.4) * c12;
        const double tau1 = g * (2.0 * 0.25 + 2.0 * 0.5 + 0.5 * 0.5) * c1 + tau2;
        const Eigen::VectorXd tau = inverseDynamics(two, q, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
        QVERIFY(std::abs(tau[0] - tau1) < 1e-12 && std::abs(tau[1] - tau2) < 1e-12);
    }

    void timedTrajectoryDynamics()
    {
        const SerialArm arm = testArm();
        // Standing still: torques are the gravity load, no power, no energy.
        const Eigen::MatrixXd still = arm.initialConfiguration.replicate(1, 5);
        const TimedDynamics s = timedJointDynamics(arm, still, 0.1);
        for (Eigen::Index i = 0; i < 5; ++i) QVERIFY((s.torque.col(i) - serialGravity(arm, arm.initialConfiguration)).norm() < 1e-9);
        QCOMPARE(s.energy[4], 0.0);
        // A uniform rotation of joint 1 at 1 rad/s: central differences recover the rate exactly.
        Eigen::MatrixXd spin(3, 11);
        for (int i = 0; i < 11; ++i) spin.col(i) = arm.initialConfiguration + Eigen::Vector3d(0.01 * i, 0, 0);
        const TimedDynamics d = timedJointDynamics(arm, spin, 0.01);
        QVERIFY(std::abs(d.velocity(0, 5) - 1.0) < 1e-9);
        QVERIFY(std::abs(d.acceleration(0, 5)) < 1e-6);
        QVERIFY(d.energy[10] > 0.0);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, timedJointDynamics(arm, spin, 0.0));
    }

    void serialEnergyBalanceInForwardSimulation()
    {
        const SerialArm arm = testArm();
        auto tau = [&](double t) { return Eigen::Vector3d(20 * std::sin(2 * t), 10 * std::cos(3 * t), 2.0); };
        auto f = [&](double t, const Eigen::VectorXd& s) {
            const Eigen::VectorXd q = s.head(3), qd = s.segment(3, 3);
            Eigen::VectorXd ds(7);
            ds.head(3) = qd;
            ds.segment(3, 3) = forwardDynamics(arm, q, qd, tau(t));
            ds[6] = tau(t).dot(qd);
            return ds;
        };
        Eigen::VectorXd s = Eigen::VectorXd::Zero(7);
        s.head(3) = arm.initialConfiguration;
        const double e0 = serialPotentialEnergy(arm, arm.initialConfiguration);
        const double h = 5e-4;
        for (int k = 0; k < 2000; ++k) s = rk4(f, k * h, s, h);
        const Eigen::VectorXd q = s.head(3), qd = s.segment(3, 3);
        const double e1 = serialKineticEnergy(arm, q, qd) + serialPotentialEnergy(arm, q);
        QVERIFY(qd.norm() > 0.1);
        QVERIFY2(std::abs(s[6] - (e1 - e0)) < 1e-6 * (1 + std::abs(s[6])), qPrintable(QString("work %1 dE %2").arg(s[6]).arg(e1 - e0)));
    }
};

QTEST_GUILESS_MAIN(TestDynamics)
#include "test_dynamics.moc"
