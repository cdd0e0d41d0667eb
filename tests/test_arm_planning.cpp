// Seed 001's planner on seed 000's serial arm, in joint space along its IK path (the same
// TimeEnergyProblem as the PKM's): derivatives against finite differences, the AD'd RNEA against
// the double one, AL against Ipopt, the discrete dynamics and torques of the solution, the path
// deviation measure, and bad input.
#include "dynamics/SerialArmDynamics.h"
#include "ik/NewtonSolver.h"
#include "model/Kinematics.h"
#include "parallel/PathIkSolver.h"
#include "path/PathShapes.h"
#include "planning/ArmPlanningCase.h"
#include "planning/AugmentedLagrangian.h"
#include "planning/IpoptSolver.h"

#include "PlanningTestSupport.h"

#include <QtTest>

using namespace variplan;

namespace {
PathIkResult circleIk(const SerialArm& arm, std::size_t points = 200)
{
    PathIkSolver solver;
    PathIkOptions o;
    o.warmStart = WarmStart::PreviousPoint;
    return solver.solve(arm, seedCircle(points), NewtonSolver(), o);
}
}  // namespace

class TestArmPlanning : public QObject {
    Q_OBJECT
private slots:
    void robotForcesAreTheArmsInverseDynamics()
    {
        const SerialArm arm = payloadArm();
        const SerialArmPlanningRobot robot(arm, Eigen::Vector3d::Constant(80.0));
        const Eigen::Vector3d q(0.3, -0.7, 1.1), qd(0.4, -0.2, 0.9), qdd(-1.0, 2.0, 0.5);
        const Eigen::VectorXd expected = inverseDynamics(arm, q, qd, qdd);
        QVERIFY((robot.forces(q, qd, qdd) - expected).norm() < 1e-12);
        // The AD Jacobian against central differences, and the weighted Hessian against
        // differences of the Jacobian.
        Eigen::VectorXd tau;
        Eigen::MatrixXd jac, hess;
        const Eigen::VectorXd c = Eigen::Vector3d(0.7, -1.3, 2.0);
        robot.forceDerivatives(q, qd, qdd, &c, tau, jac, &hess);
        QVERIFY((tau - expected).norm() < 1e-12);
        Eigen::VectorXd y(9);
        y << q, qd, qdd;
        for (int j = 0; j < 9; ++j) {
            const double step = 1e-6;
            Eigen::VectorXd a = y, b = y;
            a[j] += step;
            b[j] -= step;
            const Eigen::VectorXd fd = (inverseDynamics(arm, a.head(3), a.segment(3, 3), a.tail(3)) -
                                        inverseDynamics(arm, b.head(3), b.segment(3, 3), b.tail(3))) / (2 * step);
            QVERIFY2((fd - jac.col(j)).norm() < 1e-6 * (1 + fd.norm()), qPrintable(QString("column %1").arg(j)));
            Eigen::VectorXd ta, tb;
            Eigen::MatrixXd ja, jb;
            robot.forceDerivatives(a.head(3), a.segment(3, 3), a.tail(3), nullptr, ta, ja, nullptr);
            robot.forceDerivatives(b.head(3), b.segment(3, 3), b.tail(3), nullptr, tb, jb, nullptr);
            const Eigen::VectorXd hcol = ((ja - jb) / (2 * step)).transpose() * c;
            QVERIFY2((hcol - hess.col(j)).norm() < 1e-5 * (1 + hcol.norm()), qPrintable(QString("hessian column %1").arg(j)));
        }
    }

    void problemDerivativesMatchFiniteDifferences()
    {
        const SerialArm arm = payloadArm();
        const PathIkResult ik = circleIk(arm, 100);
        ArmPlanningOptions o;
        o.intervals = 6;
        o.passages = 2;
        o.passageTolerance = 0.05;
        const ArmPlanningCase c = armPlanningAlongIkPath(arm, ik, o);
        const TimeEnergyProblem problem(c.robot, c.settings);
        QCOMPARE(problem.dof(), 3);
        Eigen::VectorXd z = problem.initialPoint();
        z += 0.01 * Eigen::VectorXd::LinSpaced(z.size(), -1.0, 1.0);
        const QString failure = derivativeCheckFailure(problem, z);
        QVERIFY2(failure.isEmpty(), qPrintable(failure));
    }

    void alAndIpoptAgreeAlongTheCircle()
    {
        const SerialArm arm = payloadArm();
        const Path path = seedCircle(100);
        const PathIkResult ik = circleIk(arm, 100);
        ArmPlanningOptions o;
        o.intervals = 10;
        o.passages = 2;
        const ArmPlanningCase c = armPlanningAlongIkPath(arm, ik, o);
        const TimeEnergyProblem problem(c.robot, c.settings);
        const PlanResult ref = solveWithIpopt(problem);
        QVERIFY2(ref.status == PlanStatus::Optimal, ref.message.c_str());
        const PlanResult al = solveWithAugmentedLagrangian(problem);
        QVERIFY2(al.status == PlanStatus::Optimal || al.status == PlanStatus::Acceptable, al.message.c_str());
        QVERIFY(al.equalityViolation <= 1e-6 && al.inequalityViolation <= 1e-6);
        const double gap = (al.objective - ref.objective) / ref.objective;
        QVERIFY2(std::abs(gap) < 0.01, qPrintable(QString("AL %1 vs Ipopt %2").arg(al.objective).arg(ref.objective)));
        // The samples obey the discrete dynamics and their torques the arm's RNEA.
        const auto samples = problem.samples(al.z);
        QCOMPARE(samples.size(), std::size_t(11));
        QVERIFY((samples.front().p - ik.joints.col(0)).norm() < 1e-9);
        QVERIFY((samples.back().p - ik.joints.col(99)).norm() < 1e-6);
        for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
            const PlannedSample& s = samples[k];
            const PlannedSample& n = samples[k + 1];
            QVERIFY((n.p - (s.p + s.h * s.w + 0.5 * s.h * s.h * s.v)).norm() < 1e-9);
            QVERIFY((n.w - (s.w + s.h * s.v)).norm() < 1e-9);
            QVERIFY((s.tau - inverseDynamics(arm, s.p, s.w, s.v)).norm() < 1e-9);
            QVERIFY(s.tau.cwiseAbs().maxCoeff() <= o.torqueLimit + 1e-6);
        }
        // Passage configurations are met, so the end effector is on the circle there.
        for (std::size_t j = 0; j < c.passagePathIndices.size(); ++j) {
            const int k = problem.passageSamples()[j];
            QVERIFY((samples[static_cast<std::size_t>(k)].p - c.settings.passages[j].position).norm() <= 1e-3 + 1e-7);
            const Point2 x = forwardKinematics(arm, samples[static_cast<std::size_t>(k)].p);
            QVERIFY((x - path.points[c.passagePathIndices[j]]).norm() < 2e-3);  // 1e-3 rad on <= 1.5 m of lever
        }
        // Between passages the joint motion is free: the deviation is measured, finite and positive.
        const double dev = pathDeviation(arm, path, samples);
        QVERIFY(dev > 0.0 && dev < 0.5);
        QVERIFY(pathDeviation(arm, path, {samples.front()}) < 1e-6);  // the start is on the path
    }

    void badInputIsRejectedByName()
    {
        const SerialArm arm = payloadArm();
        const PathIkResult ik = circleIk(arm, 50);
        ArmPlanningOptions o;
        o.passages = 60;
        try {
            armPlanningAlongIkPath(arm, ik, o);
            QFAIL("too many passages accepted");
        } catch (const std::invalid_argument& e) {
            QVERIFY2(QString(e.what()).contains("passages"), e.what());
        }
        o = {};
        o.torqueLimit = -1.0;
        try {
            armPlanningAlongIkPath(arm, ik, o);
            QFAIL("negative torque limit accepted");
        } catch (const std::invalid_argument& e) {
            QVERIFY2(QString(e.what()).contains("torque_limits"), e.what());
        }
        PathIkResult unsolved = ik;
        unsolved.points[10].status = IkStatus::NotSolved;
        try {
            armPlanningAlongIkPath(arm, unsolved, {});
            QFAIL("unsolved IK accepted");
        } catch (const std::invalid_argument& e) {
            QVERIFY2(QString(e.what()).contains("solved"), e.what());
        }
        // delta has no meaning for the arm.
        ArmPlanningCase c = armPlanningAlongIkPath(arm, ik, {});
        c.settings.weights.delta = 1.0;
        try {
            TimeEnergyProblem(c.robot, c.settings);
            QFAIL("delta accepted for the arm");
        } catch (const std::invalid_argument& e) {
            QVERIFY2(QString(e.what()).contains("weights.delta"), e.what());
        }
    }

    void torqueLimitsBelowTheGravityLoadAreInfeasible()
    {
        const SerialArm arm = payloadArm();
        const PathIkResult ik = circleIk(arm, 50);
        ArmPlanningOptions o;
        o.intervals = 8;
        o.passages = 1;
        // At rest at the start the joints must hold exactly the gravity torques G(q0): a limit
        // below the largest of them cannot be met.
        const Eigen::VectorXd holding = serialGravity(arm, ik.joints.col(0));
        o.torqueLimit = 0.5 * holding.cwiseAbs().maxCoeff();
        QVERIFY(o.torqueLimit > 1.0);
        const ArmPlanningCase c = armPlanningAlongIkPath(arm, ik, o);
        const TimeEnergyProblem problem(c.robot, c.settings);
        const PlanResult al = solveWithAugmentedLagrangian(problem);
        QVERIFY2(al.status == PlanStatus::Infeasible,
                 qPrintable(QString::fromStdString(toString(al.status) + ": " + al.message) +
                            QString(" viol %1 %2 outer %3 s %4").arg(al.equalityViolation).arg(al.inequalityViolation).arg(al.iterations).arg(al.seconds)));
        QVERIFY(al.z.allFinite());
        IpoptOptions io;
        io.maxIterations = 300;
        const PlanResult ip = solveWithIpopt(problem, io);
        QVERIFY(ip.status != PlanStatus::Optimal && ip.status != PlanStatus::Acceptable);
    }
};

QTEST_GUILESS_MAIN(TestArmPlanning)
#include "test_arm_planning.moc"
