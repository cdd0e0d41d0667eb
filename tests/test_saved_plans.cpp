// Plans kept in their project (project/SavedPlans.h): stored and read back, a plan rebuilt from
// its saved result without solving equals the plan that was solved, byte for byte in its CSV, for
// every robot; bad saved sections are refused naming the field; the fingerprint tells inputs apart.

#include "io/PlanResultJson.h"
#include "project/SavedPlans.h"
#include "robots/FiveBarCase.h"
#include "robots/GoughStewartCase.h"
#include "robots/PlanarPkmCase.h"
#include "robots/SerialArmCase.h"
#include "run/ProjectRuns.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QtTest>

using namespace variplan;

namespace {

Project small(const char* name, int intervals)
{
    Project p = loadProject(name);
    p.active().setIntervals(intervals);
    return p;
}

/// The project saved and opened again (the document's text, as a file holds it).
Project reopened(const Project& p) { return projectFromJson(QJsonDocument::fromJson(QByteArray::fromStdString(projectJsonText(p))).object()); }

QString errorOf(const std::function<void()>& f)
{
    try {
        f();
    } catch (const std::exception& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

}  // namespace

class TestSavedPlans : public QObject {
    Q_OBJECT
private slots:
    void aRestoredPlanEqualsTheSolvedOneForEveryRobot_data()
    {
        QTest::addColumn<QString>("name");
        QTest::addColumn<int>("solver");
        QTest::addColumn<int>("intervals");
        QTest::newRow("pkm-line, interior point") << "pkm-line" << int(PlannerKind::InteriorPoint) << 10;
        QTest::newRow("pkm-passage, AL") << "pkm-passage" << int(PlannerKind::AugmentedLagrangian) << 10;
        QTest::newRow("five-bar, Ipopt") << "five-bar-pick" << int(PlannerKind::Ipopt) << 10;
        QTest::newRow("hexapod, interior point") << "hexapod-lift-and-turn" << int(PlannerKind::InteriorPoint) << 6;
        QTest::newRow("arm through passages, Ipopt") << "arm-circle" << int(PlannerKind::Ipopt) << 10;
    }
    void aRestoredPlanEqualsTheSolvedOneForEveryRobot()
    {
        QFETCH(QString, name);
        QFETCH(int, solver);
        QFETCH(int, intervals);
        const Project p = small(name.toUtf8().constData(), intervals);
        const PlanRun solved = runPlan(p, PlannerKind(solver));
        QVERIFY(solved.succeeded());

        Project file = p;
        SavedPlans plans;
        plans.inputs = p;
        plans.runs.push_back({solved.robot, solved.solver, solved.result});
        storePlans(file, {plans});
        const std::vector<SavedPlans> groups = savedPlans(reopened(file));
        QCOMPARE(groups.size(), std::size_t(1));
        const SavedPlans& back = groups.front();
        QCOMPARE(back.runs.size(), std::size_t(1));
        const SavedPlan& s = back.runs.front();
        QCOMPARE(s.robot, solved.robot);
        QCOMPARE(int(s.solver), solver);
        // Every double of the solution and the multipliers round-trips exactly through the file.
        QVERIFY(s.result.z == solved.result.z);
        QVERIFY(s.result.constraintMultipliers.size() == solved.result.constraintMultipliers.size());
        QCOMPARE(s.result.history.size(), solved.result.history.size());
        // Its convergence, report by report, as the solve gave it (drawn again on a reopen).
        QVERIFY(!solved.result.convergence.empty());
        QCOMPARE(s.result.convergence.size(), solved.result.convergence.size());
        for (std::size_t i = 0; i < s.result.convergence.size(); ++i) {
            const ConvergenceRecord &a = s.result.convergence[i], &b = solved.result.convergence[i];
            QVERIFY(a.solver == b.solver && a.inner == b.inner && a.objective == b.objective && a.equalityViolation == b.equalityViolation &&
                    a.inequalityViolation == b.inequalityViolation && a.coarseIntervals == b.coarseIntervals);
        }
        QCOMPARE(inputsFingerprint(back.inputs), inputsFingerprint(p));

        const PlanRun restored = restorePlan(back.inputs, s.solver, s.result);
        QCOMPARE(QString::fromStdString(planCsvText(back.inputs, restored)), QString::fromStdString(planCsvText(p, solved)));
        QCOMPARE(restored.travelTime, solved.travelTime);
        QCOMPARE(restored.work, solved.work);
        QCOMPARE(toString(restored.result.status), toString(solved.result.status));
        QCOMPARE(QString::fromStdString(planSummaryText(back.inputs, restored, nullptr)),
                 QString::fromStdString(planSummaryText(p, solved, nullptr)));
    }

    void theArmAlongItsPathIsTimedAgainToTheSameBits()
    {
        Project p = loadProject("arm-circle");
        p.active().applyFlags({{"timing", "path"}});
        const PlanRun solved = runPlan(p, PlannerKind::AugmentedLagrangian);
        QVERIFY(solved.succeeded() && solved.alongPath());
        const PlanRun restored = restorePlan(p, PlannerKind::AugmentedLagrangian, solved.result);
        QCOMPARE(QString::fromStdString(planCsvText(p, restored)), QString::fromStdString(planCsvText(p, solved)));
    }

    void aSavedPlanOfOtherIntervalsIsRefused()
    {
        const Project p = small("pkm-line", 10);
        const PlanRun solved = runPlan(p, PlannerKind::InteriorPoint);
        const QString e = errorOf([&] { (void)restorePlan(small("pkm-line", 12), PlannerKind::InteriorPoint, solved.result); });
        QVERIFY2(e.contains("not a plan of these intervals"), qPrintable(e));
    }

    void badSavedSectionsAreRefusedNamingTheField()
    {
        const Project p = small("pkm-line", 10);
        const PlanRun solved = runPlan(p, PlannerKind::InteriorPoint);
        Project file = p;
        SavedPlans plans;
        plans.inputs = p;
        plans.runs.push_back({solved.robot, solved.solver, solved.result});
        storePlans(file, {plans});
        auto broken = [&](const std::function<void(QJsonObject&)>& edit) {
            Project q = file;
            QJsonObject group = q.results["plans"].toArray()[0].toObject();
            QJsonObject run = group["runs"].toArray()[0].toObject();
            edit(run);
            group["runs"] = QJsonArray{run};
            q.results["plans"] = QJsonArray{group};
            return errorOf([&] { (void)savedPlans(q); });
        };
        QString e = broken([](QJsonObject& run) {
            QJsonObject r = run["result"].toObject();
            QJsonArray z = r["z"].toArray();
            z[3] = "three";
            r["z"] = z;
            run["result"] = r;
        });
        QVERIFY2(e.contains("results.plans[0].runs[0].result.z[3]: expected a number"), qPrintable(e));
        e = broken([](QJsonObject& run) { run["solver"] = "simplex"; });
        QVERIFY2(e.contains("results.plans[0].runs[0].solver"), qPrintable(e));
        e = broken([](QJsonObject& run) { run["robot"] = "delta"; });
        QVERIFY2(e.contains("results.plans[0].runs[0].robot: unknown robot kind 'delta'"), qPrintable(e));
        e = broken([](QJsonObject& run) {
            QJsonObject r = run["result"].toObject();
            r["status"] = "splendid";
            run["result"] = r;
        });
        QVERIFY2(e.contains("results.plans[0].runs[0].result.status"), qPrintable(e));
        // None saved: none read.
        QVERIFY(savedPlans(p).empty());
        storePlans(file, {});
        QVERIFY(!file.results.contains("plans"));
        // A single group object (as the first window that kept plans wrote it) is read too.
        Project single = p;
        storePlans(single, {plans});
        single.results["plans"] = single.results["plans"].toArray()[0];
        QCOMPARE(savedPlans(single).size(), std::size_t(1));
        QJsonObject r = single.results["plans"].toObject();
        r["runs"] = QJsonArray{QJsonObject{{"robot", "delta"}}};
        single.results["plans"] = r;
        QVERIFY(errorOf([&] { (void)savedPlans(single); }).contains("results.plans.runs[0].robot"));
    }

    void theFingerprintTellsInputsApart()
    {
        Project a = loadProject("pkm-line");
        Project b = a;
        b.name = "renamed";
        b.description = "a note";
        QCOMPARE(inputsFingerprint(a), inputsFingerprint(b));  // the name is not an input
        b.robotCase<PlanarPkmCase>().settings.weights.iota = 2.0;
        QVERIFY(inputsFingerprint(a) != inputsFingerprint(b));
        QCOMPARE(inputsFingerprint(a).size(), std::size_t(64));  // SHA-256, hex
        // A robot's own fingerprint: its sections and the planner, not another robot's or which is active.
        Project other = a;
        other.robotCase<FiveBarCase>().bar.endEffectorMass *= 2.0;
        other.activate(FiveBarCase::kKind);
        QCOMPARE(inputsFingerprint(other, PlanarPkmCase::kKind), inputsFingerprint(a, PlanarPkmCase::kKind));
        QVERIFY(inputsFingerprint(other, FiveBarCase::kKind) != inputsFingerprint(a, FiveBarCase::kKind));
        QVERIFY(inputsFingerprint(b, PlanarPkmCase::kKind) != inputsFingerprint(a, PlanarPkmCase::kKind));
        Project d = a;
        d.planner.al.initialPenalty *= 2.0;
        QVERIFY(inputsFingerprint(d, PlanarPkmCase::kKind) != inputsFingerprint(a, PlanarPkmCase::kKind));
        Project c = a;
        c.robotCase<GoughStewartCase>().settings.intervals = 7;  // another robot's section counts too
        QVERIFY(inputsFingerprint(a) != inputsFingerprint(c));
    }
};

QTEST_GUILESS_MAIN(TestSavedPlans)
#include "test_saved_plans.moc"
