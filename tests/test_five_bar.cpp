// The planar five-bar's model checked by independent means: FK and IK round trips in each working
// and assembly mode; its inverse dynamics against Lagrange's equations by finite differences of
// the kinetic energy from the bodies' velocities (uniform rods: m/6 (|v_A|^2 + v_A.v_B + |v_B|^2))
// and the potential energy, against virtual work at rest, and against the energy balance of a
// forward simulation (RK4); the planner's exact derivatives against finite differences.

#include "common/ValidationReport.h"
#include "dynamics/FiveBarDynamicsT.h"
#include "dynamics/FiveBarForceDerivatives.h"
#include "io/FiveBarScenario.h"
#include "planning/FiveBarPlanningCase.h"
#include "planning/FiveBarPlanningRobot.h"
#include "planning/NestedAutoDiff.h"

#include <Eigen/LU>
#include <QtTest>
#include <cmath>
#include <random>

using namespace variplan;
using five_bar_detail::Vec2;

namespace {
/// The mechanism in a vertical plane, with every inertia non-zero: each term of the model matters.
FiveBar heavyBar(std::array<int, 2> elbows = {{+1, -1}})
{
    FiveBar b;
    b.gravity = 9.81;
    b.elbows = elbows;
    return b;
}

Eigen::Vector2d torques(const FiveBar& b, const Eigen::Vector2d& x, const Eigen::Vector2d& xd, const Eigen::Vector2d& xdd)
{
    return five_bar_detail::actuatorTorques<double>(b, x, xd, xdd);
}

/// J_theta (theta-dot = J_theta x-dot), column by column.
Eigen::Matrix2d jointJacobian(const FiveBar& b, const Eigen::Vector2d& x)
{
    Eigen::Matrix2d j;
    for (int c = 0; c < 2; ++c) j.col(c) = five_bar_detail::jointRates<double>(b, x, Eigen::Vector2d::Unit(c));
    return j;
}

double lagrangian(const FiveBar& b, const Eigen::Vector2d& x, const Eigen::Vector2d& xd)
{
    return five_bar_detail::kineticEnergy<double>(b, x, xd) - five_bar_detail::potentialEnergy<double>(b, x);
}

/// Points of the box, a 5 x 5 grid.
std::vector<Eigen::Vector2d> boxPoints(const FiveBar& b)
{
    std::vector<Eigen::Vector2d> out;
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j) out.emplace_back(b.xMin + (b.xMax - b.xMin) * i / 4.0, b.yMin + (b.yMax - b.yMin) * j / 4.0);
    return out;
}
}  // namespace

class TestFiveBar : public QObject {
    Q_OBJECT
private slots:
    void forwardAndInverseKinematicsRoundTripInEachMode()
    {
        // Every working mode and, for each point, the assembly mode it lies in: IK then FK gives the
        // point back, FK then IK the angles; the links keep their lengths.
        int checked = 0;
        for (const std::array<int, 2> elbows : {std::array<int, 2>{{1, -1}}, {{-1, 1}}, {{1, 1}}, {{-1, -1}}}) {
            FiveBar b = heavyBar(elbows);
            for (const Eigen::Vector2d& x : boxPoints(b)) {
                const Point2 p(x[0], x[1]);
                const auto theta = fiveBarInverseKinematics(b, p);
                QVERIFY(theta);
                const auto elbowsAt = fiveBarElbows(b, p);
                for (int i = 0; i < 2; ++i) {
                    QVERIFY(std::abs(((*elbowsAt)[static_cast<std::size_t>(i)] - b.base(i)).norm() - b.proximalLength) < 1e-14);
                    QVERIFY(std::abs(((*elbowsAt)[static_cast<std::size_t>(i)] - p).norm() - b.distalLength) < 1e-14);
                }
                const FiveBarLeg<double> l1 = fiveBarLeg<double>(b, 0, x), l2 = fiveBarLeg<double>(b, 1, x);
                const double e12 = cross2<double>(l1.e, l2.e);
                if (std::abs(e12) < 1e-6) continue;  // on the type-2 singularity: no assembly mode
                b.assembly = e12 > 0 ? 1 : -1;
                const auto back = fiveBarForwardKinematics(b, *theta);
                QVERIFY(back);
                QVERIFY2((*back - p).norm() < 1e-13, qPrintable(QString("%1, %2: %3").arg(x[0]).arg(x[1]).arg((*back - p).norm())));
                // The other assembly mode is another point with the same joint angles.
                FiveBar other = b;
                other.assembly = -b.assembly;
                QVERIFY((*fiveBarForwardKinematics(other, *theta) - p).norm() > 1e-6);
                const auto again = fiveBarInverseKinematics(b, *back);
                QVERIFY(((*again) - *theta).cwiseAbs().maxCoeff() < 1e-12);
                // Each leg's link sine is positive in its own working mode.
                QVERIFY(l1.linkSine > 0 && l2.linkSine > 0);
                ++checked;
            }
        }
        QVERIFY(checked >= 90);
        // Out of reach: no angles.
        QVERIFY(!fiveBarInverseKinematics(heavyBar(), Point2(0.0, 0.6)));
        QVERIFY(!fiveBarForwardKinematics(heavyBar(), Eigen::Vector2d(M_PI, 0.0)));  // elbows 0.6 m apart > 2 l2
    }

    void jointRatesAreTheDerivativeOfTheInverseKinematics()
    {
        const FiveBar b = heavyBar();
        const Eigen::Vector2d x(0.03, 0.22), xd(0.4, -0.3);
        const double dt = 1e-6;
        const Eigen::Vector2d fd = (*fiveBarInverseKinematics(b, Point2(x + dt * xd)) - *fiveBarInverseKinematics(b, Point2(x - dt * xd))) / (2 * dt);
        QVERIFY((five_bar_detail::jointRates<double>(b, x, xd) - fd).norm() < 1e-8);
    }

    void torquesSatisfyLagrangesEquationsByFiniteDifferences()
    {
        // J_theta^T tau = d/dt dL/dxd - dL/dx (the actuators' virtual work in the EE coordinates),
        // L from the bodies' kinetic energy and the potential energy alone.
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        const FiveBar b = heavyBar();
        for (int trial = 0; trial < 20; ++trial) {
            const Eigen::Vector2d x(0.1 * u(rng), 0.24 + 0.08 * u(rng)), xd(0.8 * u(rng), 0.8 * u(rng)), xdd(5 * u(rng), 5 * u(rng));
            const double e = 1e-6, dt = 1e-5;
            auto momentum = [&](const Eigen::Vector2d& q, const Eigen::Vector2d& v) {
                Eigen::Vector2d p;
                for (int j = 0; j < 2; ++j)
                    p[j] = (lagrangian(b, q, v + e * Eigen::Vector2d::Unit(j)) - lagrangian(b, q, v - e * Eigen::Vector2d::Unit(j))) / (2 * e);
                return p;
            };
            const Eigen::Vector2d pdot = (momentum(x + dt * xd + 0.5 * dt * dt * xdd, xd + dt * xdd) -
                                          momentum(x - dt * xd + 0.5 * dt * dt * xdd, xd - dt * xdd)) / (2 * dt);
            Eigen::Vector2d dLdx;
            for (int j = 0; j < 2; ++j)
                dLdx[j] = (lagrangian(b, x + e * Eigen::Vector2d::Unit(j), xd) - lagrangian(b, x - e * Eigen::Vector2d::Unit(j), xd)) / (2 * e);
            const Eigen::Vector2d lagrange = pdot - dLdx;
            const Eigen::Vector2d ours = jointJacobian(b, x).transpose() * torques(b, x, xd, xdd);
            QVERIFY2((ours - lagrange).norm() < 1e-4 * std::max(1.0, lagrange.norm()),
                     qPrintable(QString("trial %1: %2 vs %3").arg(trial).arg((ours - lagrange).norm()).arg(lagrange.norm())));
        }
    }

    void theMassMatrixGivesTheBodiesKineticEnergy()
    {
        // tau is affine in xdd: M_x = J_theta^T d tau / d xdd, and 1/2 xd^T M_x xd is the kinetic
        // energy summed over the bodies.
        const FiveBar b = heavyBar();
        const Eigen::Vector2d x(-0.05, 0.2), xd(0.3, 0.5);
        Eigen::Matrix2d m;
        for (int j = 0; j < 2; ++j)
            m.col(j) = jointJacobian(b, x).transpose() * (torques(b, x, Eigen::Vector2d::Zero(), Eigen::Vector2d::Unit(j)) -
                                                           torques(b, x, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()));
        QVERIFY((m - m.transpose()).norm() < 1e-12 * m.norm());
        const double t = five_bar_detail::kineticEnergy<double>(b, x, xd);
        QVERIFY(std::abs(0.5 * xd.dot(m * xd) - t) < 1e-13 * t);
    }

    void atRestTheTorquesDoTheVirtualWorkOfGravity()
    {
        // tau_i = dV/dtheta_i at rest, V as a function of the joint angles through the FK.
        const FiveBar b = heavyBar();
        const Eigen::Vector2d x(0.04, 0.25);
        const Eigen::Vector2d theta = *fiveBarInverseKinematics(b, Point2(x));
        const double e = 1e-6;
        Eigen::Vector2d dV;
        for (int i = 0; i < 2; ++i) {
            auto v = [&](double s) {
                const Point2 p = *fiveBarForwardKinematics(b, theta + s * Eigen::Vector2d::Unit(i));
                return five_bar_detail::potentialEnergy<double>(b, Eigen::Vector2d(p.x(), p.y()));
            };
            dV[i] = (v(e) - v(-e)) / (2 * e);
        }
        const Eigen::Vector2d tau = torques(b, x, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
        QVERIFY2((tau - dV).norm() < 1e-7, qPrintable(QString("%1 %2 vs %3 %4").arg(tau[0]).arg(tau[1]).arg(dV[0]).arg(dV[1])));
        QVERIFY(tau.norm() > 0.1);  // gravity does load the actuators
    }

    void aSimulationBalancesWorkAndEnergy()
    {
        // Forward dynamics under given torques (RK4 on x, xd and the work done): the work the
        // actuators did equals the change of kinetic plus potential energy.
        const FiveBar b = heavyBar();
        auto applied = [](double t) { return Eigen::Vector2d(0.8 * std::sin(9 * t), 0.9 - 0.6 * std::cos(7 * t)); };
        auto rates = [&](double t, const Eigen::Matrix<double, 5, 1>& s) {
            const Eigen::Vector2d x = s.head<2>(), xd = s.segment<2>(2);
            const Eigen::Vector2d bias = torques(b, x, xd, Eigen::Vector2d::Zero());
            Eigen::Matrix2d a;
            for (int j = 0; j < 2; ++j) a.col(j) = torques(b, x, xd, Eigen::Vector2d::Unit(j)) - bias;
            const Eigen::Vector2d tau = applied(t);
            const Eigen::Vector2d xdd = a.lu().solve(tau - bias);
            Eigen::Matrix<double, 5, 1> r;
            r << xd, xdd, tau.dot(five_bar_detail::jointRates<double>(b, x, xd));
            return r;
        };
        Eigen::Matrix<double, 5, 1> s;
        s << 0.0, 0.24, 0.0, 0.0, 0.0;
        auto energy = [&](const Eigen::Matrix<double, 5, 1>& z) {
            return five_bar_detail::kineticEnergy<double>(b, z.head<2>(), z.segment<2>(2)) + five_bar_detail::potentialEnergy<double>(b, z.head<2>());
        };
        const double e0 = energy(s), dt = 2e-4;
        double t = 0.0;
        for (int k = 0; k < 1000; ++k, t += dt) {
            const auto k1 = rates(t, s), k2 = rates(t + dt / 2, s + dt / 2 * k1), k3 = rates(t + dt / 2, s + dt / 2 * k2),
                       k4 = rates(t + dt, s + dt * k3);
            s += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
        }
        QVERIFY2((s.head<2>() - Eigen::Vector2d(0.0, 0.24)).norm() > 1e-3, "the mechanism moved");
        QVERIFY(s[0] > b.xMin - 0.1 && s[0] < b.xMax + 0.1);
        const double change = energy(s) - e0, work = s[4];
        QVERIFY2(std::abs(work - change) < 1e-8 * std::max(1.0, std::abs(work)),
                 qPrintable(QString("work %1 J, energy change %2 J").arg(work, 0, 'g', 12).arg(change, 0, 'g', 12)));
    }

    void thePlannersDerivativesAreExact()
    {
        const FiveBarPlanningRobot robot(heavyBar(), 0.1, 0.1);
        const Eigen::Vector2d x(0.02, 0.21), xd(0.3, -0.2), xdd(2.0, 1.0), c(0.7, -1.3);
        Eigen::VectorXd tau;
        Eigen::MatrixXd jac, hess;
        const Eigen::VectorXd cv = c;
        robot.forceDerivatives(x, xd, xdd, &cv, tau, jac, &hess);
        Eigen::Matrix<double, 6, 1> y;
        y << x, xd, xdd;
        auto at = [&](const Eigen::Matrix<double, 6, 1>& z) { return robot.forces(z.head<2>(), z.segment<2>(2), z.tail<2>()); };
        const double e = 1e-6;
        for (int j = 0; j < 6; ++j) {
            const Eigen::Matrix<double, 6, 1> step = e * Eigen::Matrix<double, 6, 1>::Unit(j);
            const Eigen::VectorXd fd = (at(y + step) - at(y - step)) / (2 * e);
            QVERIFY((jac.col(j) - fd).norm() < 1e-6 * std::max(1.0, fd.norm()));
            // The weighted Hessian's column: the derivative of c^T J.
            Eigen::VectorXd t1, t2;
            Eigen::MatrixXd j1, j2;
            robot.forceDerivatives((y + step).head<2>(), (y + step).segment<2>(2), (y + step).tail<2>(), nullptr, t1, j1, nullptr);
            robot.forceDerivatives((y - step).head<2>(), (y - step).segment<2>(2), (y - step).tail<2>(), nullptr, t2, j2, nullptr);
            const Eigen::VectorXd hfd = (j1 - j2).transpose() * c / (2 * e);
            QVERIFY2((hess.col(j) - hfd).norm() < 1e-5 * std::max(1.0, hfd.norm()), qPrintable(QString("column %1").arg(j)));
        }
        // The margins' Jacobian and the position Hessian of lambda^T m.
        Eigen::VectorXd m, m1, m2;
        Eigen::MatrixXd dm, unused;
        robot.margins(x, m, dm);
        QCOMPARE(m.size(), 3);
        for (int j = 0; j < 2; ++j) {
            robot.margins(x + e * Eigen::Vector2d::Unit(j), m1, unused);
            robot.margins(x - e * Eigen::Vector2d::Unit(j), m2, unused);
            QVERIFY((dm.col(j) - (m1 - m2) / (2 * e)).norm() < 1e-7);
        }
        const Eigen::Vector3d lambda(0.3, -0.2, 0.5);
        const Eigen::MatrixXd h = robot.positionHessian(x, 0.01, lambda);
        auto gradient = [&](const Eigen::Vector2d& q) {
            Eigen::VectorXd v, g;
            Eigen::MatrixXd d;
            robot.margins(q, v, d);
            robot.singularityCost(q, &g);
            return Eigen::Vector2d(0.01 * g + d.transpose() * lambda);
        };
        for (int j = 0; j < 2; ++j) {
            const Eigen::Vector2d fd = (gradient(x + e * Eigen::Vector2d::Unit(j)) - gradient(x - e * Eigen::Vector2d::Unit(j))) / (2 * e);
            QVERIFY((h.col(j) - fd).norm() < 1e-5 * std::max(1.0, fd.norm()));
        }
    }

    void theClosedFormDerivativesMatchNestedAutoDiff()
    {
        // The reverse sweeps (dynamics/FiveBarForceDerivatives) against Eigen's AD of the generic model:
        // forward AD over all six variables for tau and J, the plain nested Hessian over all six (not
        // the affine shortcut) for c^T tau; both elbow modes, gravity on and off, random states.
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> px(-0.12, 0.12), py(0.17, 0.32), rate(-1.0, 1.0), acc(-5.0, 5.0), weight(-2.0, 2.0);
        using Ad6 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 6, 1>>;
        int checked = 0;
        for (const FiveBar& bar : {heavyBar(), heavyBar({{-1, +1}}), FiveBar()}) {
            for (int trial = 0; trial < 12; ++trial) {
                const Eigen::Vector2d x(px(rng), py(rng)), xd(rate(rng), rate(rng)), xdd(acc(rng), acc(rng)), c(weight(rng), weight(rng));
                if (!std::isfinite(torques(bar, x, xd, xdd)(0))) continue;  // out of a leg's reach
                FiveBarForceDerivatives d;
                fiveBarForceDerivatives(bar, x, xd, xdd, &c, d);
                QVERIFY(d.tau == torques(bar, x, xd, xdd));  // the same operations: the same bits (QCOMPARE is fuzzy)
                Eigen::Matrix<Ad6, 2, 1> xa, xda, xdda;
                for (int i = 0; i < 2; ++i) {
                    xa(i) = Ad6(x(i), 6, i);
                    xda(i) = Ad6(xd(i), 6, 2 + i);
                    xdda(i) = Ad6(xdd(i), 6, 4 + i);
                }
                const Eigen::Matrix<Ad6, 2, 1> t = five_bar_detail::actuatorTorques<Ad6>(bar, xa, xda, xdda);
                Eigen::Matrix<double, 2, 6> jacobian;
                for (int i = 0; i < 2; ++i) jacobian.row(i) = t(i).derivatives().transpose();
                Eigen::Matrix<double, 6, 1> y;
                y << x, xd, xdd;
                const Eigen::Matrix<double, 6, 6> hessian = nestedHessian<6>(y, [&](const auto& z) {
                    using S = typename std::decay_t<decltype(z)>::Scalar;
                    const Eigen::Matrix<S, 2, 1> p = z.template head<2>(), v = z.template segment<2>(2), a = z.template tail<2>();
                    const auto tau = five_bar_detail::actuatorTorques<S>(bar, p, v, a);
                    return S(c(0) * tau(0) + c(1) * tau(1));
                });
                const double jScale = std::max(1.0, jacobian.cwiseAbs().maxCoeff()), hScale = std::max(1.0, hessian.cwiseAbs().maxCoeff());
                QVERIFY2((d.jacobian - jacobian).cwiseAbs().maxCoeff() <= 1e-10 * jScale,
                         qPrintable(QString("Jacobian off by %1").arg((d.jacobian - jacobian).cwiseAbs().maxCoeff())));
                QVERIFY2((d.weightedHessian - hessian).cwiseAbs().maxCoeff() <= 1e-10 * hScale,
                         qPrintable(QString("Hessian off by %1 (of %2)").arg((d.weightedHessian - hessian).cwiseAbs().maxCoeff()).arg(hScale)));
                ++checked;
            }
        }
        QVERIFY(checked >= 24);
    }

    void theBuiltInIsSoundAndAPointInTheOtherAssemblyModeIsRefusedByName()
    {
        FiveBarPlanningCase c = fiveBarCase("five-bar-pick");
        ValidationReport ok;
        c.collectIssues(ok);
        QVERIFY2(ok.ok(), ok.text().c_str());
        // Below the elbows' line the distal links cross over: the other assembly mode.
        c.settings.target = Eigen::Vector2d(0.0, 0.02);
        c.bar.yMin = 0.0;
        ValidationReport r;
        c.collectIssues(r);
        QVERIFY(r.find("planning.target"));
        QVERIFY2(r.text().find("assembly mode") != std::string::npos || r.text().find("singularity") != std::string::npos, r.text().c_str());
        // Its file round-trips; a bad working mode is named.
        const FiveBarPlanningCase back = fiveBarCaseFromJson(fiveBarCaseToJson(fiveBarCase("five-bar-pick")));
        QCOMPARE(QJsonDocument(fiveBarCaseToJson(back)).toJson(), QJsonDocument(fiveBarCaseToJson(fiveBarCase("five-bar-pick"))).toJson());
        QJsonObject json = fiveBarCaseToJson(back);
        QJsonObject robotJson = json["robot"].toObject();
        robotJson["working_mode"] = "+x";
        json["robot"] = robotJson;
        try {
            (void)fiveBarCaseFromJson(json);
            QFAIL("a bad working mode was accepted");
        } catch (const std::exception& e) {
            QVERIFY2(std::string(e.what()).find("robot.working_mode") != std::string::npos, e.what());
        }
    }
};

QTEST_GUILESS_MAIN(TestFiveBar)
#include "test_five_bar.moc"
