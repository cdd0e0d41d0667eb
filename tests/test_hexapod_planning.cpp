// Seed 001's planner on the 6-DOF Gough-Stewart platform: the augmented Lagrangian (DDP inner loop)
// and Ipopt agree on seed001-hexapod, the plan meets its pose passage with per-coordinate tolerances,
// keeps every leg in its stroke and away from the singularity, and the scenario survives its JSON.
#include "dynamics/GoughStewartDynamics.h"
#include "io/GoughStewartScenario.h"
#include "io/PlanCsv.h"
#include "planning/AugmentedLagrangian.h"
#include "planning/Continuation.h"
#include "planning/IpoptSolver.h"
#include "common/ValidationReport.h"

#include "PlanningTestSupport.h"
#include "robots/GoughStewartCase.h"

#include <QJsonArray>
#include <QtTest>

using namespace variplan;

namespace {
GoughStewartPlanningCase smallCase(int intervals)
{
    GoughStewartPlanningCase c = goughStewartCase("seed001-hexapod");
    c.settings.intervals = intervals;
    return c;
}
}  // namespace

class TestHexapodPlanning : public QObject {
    Q_OBJECT
private slots:
    void augmentedLagrangianAgreesWithIpopt()
    {
        const GoughStewartPlanningCase c = smallCase(6);
        const TimeEnergyProblem problem(c.robot(), c.settings);
        const PlanResult ip = solveWithIpopt(problem);
        QVERIFY2(ip.status == PlanStatus::Optimal, ip.message.c_str());
        const PlanResult al = solveTimeEnergy(problem);
        QVERIFY2(al.status == PlanStatus::Optimal, al.message.c_str());
        QVERIFY(al.equalityViolation <= 1e-6 && al.inequalityViolation <= 1e-6);
        QVERIFY2(std::abs(al.objective - ip.objective) <= 0.01 * std::abs(ip.objective),
                 qPrintable(QString("AL %1, Ipopt %2").arg(al.objective, 0, 'g', 10).arg(ip.objective, 0, 'g', 10)));
        // The same local optimum, not only the same cost: travel times agree too.
        QVERIFY(std::abs(problem.travelTime(al.z) - problem.travelTime(ip.z)) < 1e-3 * problem.travelTime(ip.z));

        // What the plan promises, checked on its samples with the model's own functions.
        const auto samples = problem.samples(al.z);
        const GoughStewart& h = c.hexapod;
        for (const PlannedSample& s : samples) {
            const Vector6d pose(s.p);
            const Vector6d l = legLengths(h, pose);
            QVERIFY(l.minCoeff() >= h.legMin - 1e-6 && l.maxCoeff() <= h.legMax + 1e-6);
            QVERIFY(singularityMeasures(h, pose).relativeDeterminant >= c.singularityMargin - 1e-6);
            QVERIFY((s.tau.array() <= h.forceMax.array() + 1e-3).all() && (s.tau.array() >= h.forceMin.array() - 1e-3).all());
            // The planner's forces are the dynamics' forces at the sample.
            QVERIFY((s.tau - hexapodLegForces(h, pose, Vector6d(s.w), Vector6d(s.v))).norm() < 1e-9 * (1 + s.tau.norm()));
        }
        // Start and target are equality rows: met to the violation the solver promises (1e-6, checked
        // above). 1e-8 held by a draw of rounding: the tangent scalar's kernels give 5.5e-7 at the target.
        QVERIFY((samples.front().p - c.settings.start).norm() <= 1e-6 && (samples.back().p - c.settings.target).norm() <= 1e-6);
        const PassagePoint& via = c.settings.passages[0];
        const Eigen::VectorXd d = (samples[problem.passageSamples()[0]].p - via.position).cwiseQuotient(via.tolerances);
        QVERIFY2(d.squaredNorm() <= 1.0 + 1e-5, qPrintable(QString("passage at %1 tolerances").arg(d.norm())));
    }

    void frictionAtItsDefaultSmoothingPlans()
    {
        // Regression: with friction on at its default 1e-3 m/s smoothing the initial solution's leg
        // speeds (0.42 m/s, ld / smoothing = 417) made nested AD's tanh Hessian NaN (1 / cosh^2:
        // inf / inf) and Ipopt stop at iteration 0 with "return code 11". model/StableMath.h.
        // N = 4: Ipopt needs 49 iterations there (1649 at N = 6: the 1 mm/s smoothing makes friction a
        // near step, measured with variplan-cli plan on seed001-hexapod with friction on).
        GoughStewartPlanningCase c = smallCase(4);
        c.hexapod.friction.enabled = true;
        const TimeEnergyProblem problem(c.robot(), c.settings);
        Eigen::VectorXd h;
        problem.hessianValues(problem.initialPoint(), 1.0, Eigen::VectorXd::Ones(problem.constraintCount()), h);
        QVERIFY(h.allFinite());
        const PlanResult ip = solveWithIpopt(problem);
        QVERIFY2(ip.status == PlanStatus::Optimal, ip.message.c_str());
        QVERIFY(ip.equalityViolation <= 1e-6 && ip.inequalityViolation <= 1e-6);
    }

    void problemDerivativesMatchFiniteDifferences()
    {
        // Every cost and row of the hexapod's problem, with the singularity cost in the paper's
        // integrated form, the stroke and singularity rows and the per-coordinate passage row.
        GoughStewartPlanningCase c = smallCase(3);
        c.settings.weights.delta = 0.3;
        c.settings.passages[0].sample = 2;
        // Looser tolerances than the scenario's: with 1 mm the passage row's gradient (~1e5 at this z)
        // swamps its column's central differences in round-off (measured: the error falls as the step grows).
        c.settings.passages[0].tolerances = (Vector6d() << 1e-2, 1e-2, 1.5e-2, 2e-2, 2e-2, 3e-2).finished();
        c.hexapod.friction.enabled = true;
        c.hexapod.friction.smoothing = 0.05;
        const TimeEnergyProblem problem(c.robot(), c.settings);
        Eigen::VectorXd z = problem.initialPoint();
        z += 0.002 * Eigen::VectorXd::LinSpaced(z.size(), -1.0, 1.0);
        const QString failure = derivativeCheckFailure(problem, z);
        QVERIFY2(failure.isEmpty(), qPrintable(failure));
    }

    void perCoordinateTolerancesBindWhereTheyShould()
    {
        // A tight orientation tolerance must hold the angles closer than a loose position one holds
        // the position: solved with Ipopt (the rows are the same for both solvers).
        GoughStewartPlanningCase c = smallCase(6);
        c.settings.passages[0].tolerances = (Vector6d() << 0.05, 0.05, 0.05, 1e-4, 1e-4, 1e-4).finished();
        const TimeEnergyProblem problem(c.robot(), c.settings);
        const PlanResult ip = solveWithIpopt(problem);
        QVERIFY2(ip.status == PlanStatus::Optimal, ip.message.c_str());
        const Eigen::VectorXd d = problem.samples(ip.z)[problem.passageSamples()[0]].p - c.settings.passages[0].position;
        QVERIFY(d.tail<3>().norm() <= 1e-4 * (1 + 1e-6));
        QVERIFY(d.head<3>().norm() <= 0.05 * (1 + 1e-6));
        // A wrong-sized tolerance vector is named.
        c.settings.passages[0].tolerances = Eigen::Vector3d::Constant(1e-3);
        ValidationReport r;
        c.collectIssues(r);
        QVERIFY2(r.find("planning.passages[0].tolerances"), r.text().c_str());
    }

    void scenarioRoundTripsThroughJson()
    {
        GoughStewartPlanningCase c = goughStewartCase("seed001-hexapod");
        c.hexapod.actuator.enabled = true;
        c.hexapod.platformCentreOfMass = Eigen::Vector3d(0.01, 0.0, 0.05);
        c.settings.weights.U(2, 3) = c.settings.weights.U(3, 2) = 1e-8;
        const GoughStewartPlanningCase back = goughStewartCaseFromJson(goughStewartCaseToJson(c));
        QCOMPARE(goughStewartCaseToJson(back), goughStewartCaseToJson(c));
        QVERIFY((back.settings.passages[0].tolerances - c.settings.passages[0].tolerances).norm() == 0.0);
        for (int i = 0; i < 6; ++i) QVERIFY(back.hexapod.basePoints[i] == c.hexapod.basePoints[i]);
        // The paper's ZYZ angles are accepted for a pose and converted to roll-pitch-yaw.
        QJsonObject json = goughStewartCaseToJson(c);
        QJsonObject planning = json["planning"].toObject();
        planning["target"] = QJsonObject{{"position", QJsonArray{0.1, 0.1, 1.1}}, {"zyz", QJsonArray{0.4, 0.1, -0.2}}};
        planning["weights"] = QJsonObject{{"U", 2e-6}, {"Q", 1.0}, {"iota", 1.0}, {"delta", 0.0}};
        json["planning"] = planning;
        const GoughStewartPlanningCase zyz = goughStewartCaseFromJson(json);
        QVERIFY((rotationFromRollPitchYaw(zyz.settings.target.tail<3>()) - rotationFromZyz({0.4, 0.1, -0.2})).norm() < 1e-14);
        QCOMPARE(zyz.settings.weights.U(4, 4), 2e-6);
        // Errors name the field.
        QJsonObject robot = json["robot"].toObject();
        robot["leg_min"] = 2.0;
        robot["platform_points"] = QJsonArray{QJsonArray{1, 2}};
        json["robot"] = robot;
        try {
            (void)goughStewartCaseFromJson(json);
            QFAIL("accepted a bad robot");
        } catch (const std::exception& e) {
            QVERIFY2(std::string(e.what()).find("robot.platform_points") != std::string::npos, e.what());
        }
    }

    void planCsvCarriesPoseLegsAndForces()
    {
        const GoughStewartPlanningCase c = smallCase(4);
        const TimeEnergyProblem problem(c.robot(), c.settings);
        const PlanResult ip = solveWithIpopt(problem);
        const QList<QByteArray> lines = QByteArray::fromStdString(hexapodPlanCsvText(problem, c.hexapod, ip.z)).split('\n');
        QVERIFY(lines[0].startsWith("k,t,h,x,y,z,roll,pitch,yaw,vx,vy,vz,roll_d,pitch_d,yaw_d,wx,wy,wz,ax,ay,az,"));
        QVERIFY(lines[0].contains(",l1,l2,l3,l4,l5,l6,f1,f2,f3,f4,f5,f6,cost,power,work,phi,theta,psi,det_ratio"));
        QCOMPARE(lines.size(), 4 + 3);
        const int columns = static_cast<int>(lines[0].count(',')) + 1;
        for (int k = 1; k <= 5; ++k) QCOMPARE(static_cast<int>(lines[k].count(',')) + 1, columns);
        // Leg lengths of the first row are the start pose's.
        const QList<QByteArray> first = lines[1].split(',');
        const int l1 = static_cast<int>(lines[0].split(',').indexOf("l1"));
        QVERIFY(std::abs(first[l1].toDouble() - legLengths(c.hexapod, Vector6d(c.settings.start))[0]) < 1e-15);
    }
};

QTEST_GUILESS_MAIN(TestHexapodPlanning)
#include "test_hexapod_planning.moc"
