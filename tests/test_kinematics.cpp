// Forward kinematics, Jacobian, manipulability, reachability and the secondary criteria's
// gradients, each checked against an independent computation (finite differences, geometry).
#include "ik/SecondaryCriterion.h"
#include "model/Kinematics.h"

#include <QtTest>
#include <numbers>
#include <random>

using namespace variplan;

namespace {
SerialArm randomArm(std::mt19937& rng, int n)
{
    std::uniform_real_distribution<double> len(0.1, 1.0);
    SerialArm arm = SerialArm::uniform(n, 0.5);
    for (auto& l : arm.links) {
        l.length = len(rng);
        l.comDistance = l.length * 0.4;
        l.mass = 1.0 + l.length;
    }
    arm.payloadMass = 0.7;
    return arm;
}
Eigen::VectorXd randomQ(std::mt19937& rng, int n)
{
    std::uniform_real_distribution<double> a(-std::numbers::pi, std::numbers::pi);
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) q[i] = a(rng);
    return q;
}
}  // namespace

class TestKinematics : public QObject {
    Q_OBJECT
private slots:
    void seedInitialConfigurationReachesFirstPoint()
    {
        const SerialArm arm = SerialArm::seed000();
        const Point2 p = forwardKinematics(arm, arm.initialConfiguration);
        QVERIFY(std::abs(p.x() - 0.5) < 1e-15);
        QVERIFY(std::abs(p.y() - 0.5) < 1e-15);
        QCOMPARE(arm.reach(), 1.5);
        QCOMPARE(arm.innerRadius(), 0.0);
    }

    void jointPositionsEndAtForwardKinematics()
    {
        std::mt19937 rng(7);
        for (int trial = 0; trial < 50; ++trial) {
            const SerialArm arm = randomArm(rng, 2 + trial % 6);
            const Eigen::VectorXd q = randomQ(rng, arm.dof());
            const auto pts = jointPositions(arm, q);
            QCOMPARE(static_cast<int>(pts.size()), arm.dof() + 1);
            QVERIFY((pts.back() - forwardKinematics(arm, q)).norm() < 1e-14);
            for (int i = 0; i < arm.dof(); ++i)  // consecutive joints are one link length apart
                QVERIFY(std::abs((pts[i + 1] - pts[i]).norm() - arm.links[i].length) < 1e-14);
        }
    }

    void jacobianMatchesFiniteDifferences()
    {
        std::mt19937 rng(11);
        const double h = 1e-7;
        for (int trial = 0; trial < 100; ++trial) {
            const SerialArm arm = randomArm(rng, 2 + trial % 7);
            const Eigen::VectorXd q = randomQ(rng, arm.dof());
            Jacobian2 j;
            const Point2 x = forwardKinematics(arm, q, j);
            QVERIFY((x - forwardKinematics(arm, q)).norm() < 1e-14);
            for (int c = 0; c < arm.dof(); ++c) {
                Eigen::VectorXd qp = q, qm = q;
                qp[c] += h;
                qm[c] -= h;
                const Point2 fd = (forwardKinematics(arm, qp) - forwardKinematics(arm, qm)) / (2 * h);
                QVERIFY2((fd - j.col(c)).norm() < 1e-7, qPrintable(QString("column %1").arg(c)));
            }
        }
    }

    void manipulabilityIsZeroWhenStretchedAndPositiveElsewhere()
    {
        const SerialArm arm = SerialArm::seed000();
        QVERIFY(manipulability(arm, Eigen::Vector3d::Zero()) < 1e-12);
        QVERIFY(manipulability(arm, arm.initialConfiguration) > 0.1);
        // 2-link arm: w = l1 l2 |sin q2| (closed form).
        SerialArm two = SerialArm::uniform(2, 0.5);
        two.links[0].length = 0.7;
        const Eigen::Vector2d q(0.3, 1.1);
        QVERIFY(std::abs(manipulability(two, q) - 0.7 * 0.5 * std::sin(1.1)) < 1e-14);
    }

    void reachabilityIsTheAnnulus()
    {
        SerialArm two = SerialArm::uniform(2, 0.5);
        two.links[1].length = 0.3;  // annulus 0.2 .. 0.8
        QVERIFY(isReachable(two, {0.5, 0.0}));
        QVERIFY(isReachable(two, {0.8, 0.0}));
        QVERIFY(!isReachable(two, {0.81, 0.0}));
        QVERIFY(!isReachable(two, {0.0, 0.0}));
        QVERIFY(!isReachable(two, {0.1, 0.1}));
        const Point2 c = closestReachablePoint(two, {0.0, 0.0}, {0.0, 1.0});
        QVERIFY((c - Point2(0.0, 0.2)).norm() < 1e-15);
        QVERIFY((closestReachablePoint(two, {2.0, 0.0}, {}) - Point2(0.8, 0.0)).norm() < 1e-15);
    }

    void criterionGradientsMatchFiniteDifferences_data()
    {
        QTest::addColumn<int>("criterion");
        QTest::newRow("joint-centre") << int(SecondaryCriterion::JointCentre);
        QTest::newRow("manipulability") << int(SecondaryCriterion::Manipulability);
        QTest::newRow("potential-energy") << int(SecondaryCriterion::PotentialEnergy);
    }
    void criterionGradientsMatchFiniteDifferences()
    {
        QFETCH(int, criterion);
        const auto c = static_cast<SecondaryCriterion>(criterion);
        std::mt19937 rng(5);
        const double h = 1e-6;
        for (int trial = 0; trial < 40; ++trial) {
            const SerialArm arm = randomArm(rng, 2 + trial % 5);
            const Eigen::VectorXd q = randomQ(rng, arm.dof());
            if (c == SecondaryCriterion::Manipulability && manipulability(arm, q) < 1e-3) continue;
            Eigen::VectorXd g;
            criterionGradient(c, arm, q, g);
            for (int i = 0; i < arm.dof(); ++i) {
                Eigen::VectorXd qp = q, qm = q;
                qp[i] += h;
                qm[i] -= h;
                const double fd = (criterionValue(c, arm, qp) - criterionValue(c, arm, qm)) / (2 * h);
                QVERIFY2(std::abs(fd - g[i]) < 1e-5 * (1.0 + std::abs(fd)),
                         qPrintable(QString("joint %1: fd %2 analytic %3").arg(i).arg(fd).arg(g[i])));
            }
        }
    }

    void validationNamesTheField()
    {
        SerialArm arm = SerialArm::seed000();
        arm.links[1].length = -1.0;
        try {
            arm.validate();
            QFAIL("no exception");
        } catch (const std::invalid_argument& e) {
            QVERIFY(QString(e.what()).contains("links[1].length"));
        }
        SerialArm one = SerialArm::uniform(1, 0.5);
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, one.validate());
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, forwardKinematics(SerialArm::seed000(), Eigen::Vector2d::Zero()));
    }
};

QTEST_GUILESS_MAIN(TestKinematics)
#include "test_kinematics.moc"
