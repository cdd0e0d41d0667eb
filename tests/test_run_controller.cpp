// The window's run controller without the window: every run ends with exactly one `finished`, a
// run superseded by a new one delivers nothing more, Cancel stops a run and says so, and the IK
// feed hands over every solved point before the run's end. Run under ThreadSanitizer too
// (CMakePresets.json "tsan"): the run thread, the workers and the GUI thread meet only in the
// feed's lock and the posted queue (RunController::post), and a report there is a real race.
#include "RunController.h"

#include "io/ArmScenario.h"
#include "planning/Seed001Scenarios.h"
#include "robots/PlanarPkmCase.h"
#include "robots/SerialArmCase.h"

#include <QtTest>

using namespace variplan;
using variplan::gui::LiveIkBatch;
using variplan::gui::RunController;

namespace {

/// What a listener of the controller saw, in the GUI thread.
struct Seen {
    int started = 0, finished = 0, ikFinished = 0, planFinished = 0, planReports = 0;
    bool cancelled = false;
    QString error;
    std::size_t ikPoints = 0;
    std::shared_ptr<const IkRun> ik;
    std::shared_ptr<const PlanRun> plan;

    explicit Seen(RunController& c)
    {
        QObject::connect(&c, &RunController::started, [this](RunController::Kind, const QString&) { ++started; });
        QObject::connect(&c, &RunController::ikPoints, [this](const LiveIkBatch& b) {
            ikPoints += b.indices.size();
            for (std::size_t k = 0; k < b.indices.size(); ++k) QVERIFY(b.record(k).status != IkStatus::NotSolved);  // final when fed
        });
        QObject::connect(&c, &RunController::ikFinished, [this](std::shared_ptr<const IkRun> r) {
            ++ikFinished;
            ik = std::move(r);
        });
        QObject::connect(&c, &RunController::planProgress, [this](const std::vector<PlanProgress>& p) { planReports += static_cast<int>(p.size()); });
        QObject::connect(&c, &RunController::planFinished, [this](std::shared_ptr<const PlanRun> r) {
            ++planFinished;
            plan = std::move(r);
        });
        QObject::connect(&c, &RunController::finished, [this](RunController::Kind, bool wasCancelled, const QString& message) {
            ++finished;
            cancelled = wasCancelled;
            error = message;
        });
    }
};

Project armProject(std::size_t points, double k0mm = 1e-5)
{
    ArmScenario s = loadArmScenario("seed000-circle");
    s.pathSpec.count = points;
    s.adaptiveGain.initialGain = gainFromMillimetreUnits(k0mm, s.adaptiveGain.objective);
    s.trajectory.threads = 2;
    return Project::of(SerialArmCase(s));
}

}  // namespace

class TestRunController : public QObject {
    Q_OBJECT
private slots:
    void anIkRunFeedsEveryPointThenEndsOnce()
    {
        RunController controller;
        Seen seen(controller);
        controller.startIk(armProject(20000));
        QTRY_COMPARE_WITH_TIMEOUT(seen.finished, 1, 60000);
        QCOMPARE(seen.started, 1);
        QCOMPARE(seen.ikFinished, 1);
        QVERIFY(!seen.cancelled);
        QVERIFY2(seen.error.isEmpty(), qPrintable(seen.error));
        QCOMPARE(seen.ik->result.count(IkStatus::Converged), std::size_t(20000));
        QCOMPARE(seen.ikPoints, std::size_t(20000));  // the feed delivered every point before the end
        QVERIFY(!controller.isRunning());
    }

    void aNewRunSupersedesTheOldOneAndDropsItsLateResults()
    {
        RunController controller;
        Seen seen(controller);
        controller.startIk(armProject(2000, 1e-9));  // slow on purpose: seconds
        QTRY_VERIFY_WITH_TIMEOUT(seen.ikPoints > 0, 30000);
        controller.startIk(armProject(300));
        QTRY_COMPARE_WITH_TIMEOUT(seen.finished, 1, 60000);
        QTest::qWait(50);  // anything the first run still had in the queue would arrive now
        QCOMPARE(seen.started, 2);
        QCOMPARE(seen.finished, 1);  // the superseded run's end is dropped, not delivered late
        QCOMPARE(seen.ikFinished, 1);
        QCOMPARE(seen.ik->result.size(), std::size_t(300));
        QCOMPARE(seen.ik->result.count(IkStatus::Converged), std::size_t(300));
    }

    void aRunSupersededBeforeItStartsNeverRuns()
    {
        // A job reaches the run thread only once the GUI thread's posted work (the window's repaint)
        // is done; a second click in the same pass supersedes the first before it ever starts.
        RunController controller;
        Seen seen(controller);
        controller.startIk(armProject(2000, 1e-9));  // would take seconds if it ran
        controller.startIk(armProject(300));
        QTRY_COMPARE_WITH_TIMEOUT(seen.finished, 1, 60000);
        QTest::qWait(50);
        QCOMPARE(seen.started, 2);
        QCOMPARE(seen.finished, 1);
        QCOMPARE(seen.ikPoints, std::size_t(300));  // nothing of the first run was fed
        QCOMPARE(seen.ik->result.size(), std::size_t(300));
    }

    void aRunCancelledBeforeItStartsEndsCancelled()
    {
        RunController controller;
        Seen seen(controller);
        controller.startIk(armProject(2000, 1e-9));
        controller.cancel();  // before the event loop hands the job over
        QTRY_COMPARE_WITH_TIMEOUT(seen.finished, 1, 5000);
        QVERIFY(seen.cancelled);
        QCOMPARE(seen.ikFinished, 1);
        QVERIFY(seen.ik->result.cancelled);
        QCOMPARE(seen.ik->result.solvedCount(), std::size_t(0));
    }

    void cancelStopsARunAndSaysSo()
    {
        RunController controller;
        Seen seen(controller);
        controller.startIk(armProject(2000, 1e-9));
        QTRY_VERIFY_WITH_TIMEOUT(seen.ikPoints > 0, 30000);
        controller.cancel();
        QTRY_COMPARE_WITH_TIMEOUT(seen.finished, 1, 30000);
        QVERIFY(seen.cancelled);
        QCOMPARE(seen.ikFinished, 1);  // the partial result, marked cancelled
        QVERIFY(seen.ik->result.cancelled);
        QVERIFY(seen.ik->result.solvedCount() < 2000);
    }

    void aPlanRunReportsItsProgressAndItsResult()
    {
        RunController controller;
        Seen seen(controller);
        PlanarPkmPlanningCase c = seed001Case("seed001-line");
        c.settings.intervals = 10;
        controller.startPlan(Project::of(PlanarPkmCase(c)), PlannerKind::AugmentedLagrangian, nullptr);
        QTRY_COMPARE_WITH_TIMEOUT(seen.finished, 1, 60000);
        QCOMPARE(seen.planFinished, 1);
        QVERIFY2(seen.plan->succeeded(), seen.plan->result.message.c_str());
        QVERIFY(seen.planReports > 0);
    }

    void aRunThatThrowsEndsWithItsMessage()
    {
        RunController controller;
        Seen seen(controller);
        Project p = armProject(100);
        p.robotCase<SerialArmCase>().scenario.pathSpec.type = "csv";
        p.robotCase<SerialArmCase>().scenario.pathSpec.file = "no-such-path.csv";
        controller.startIk(p);
        QTRY_COMPARE_WITH_TIMEOUT(seen.finished, 1, 30000);
        QVERIFY2(seen.error.contains("no-such-path.csv"), qPrintable(seen.error));
        QCOMPARE(seen.ikFinished, 0);
    }

    void anIkOrSpeedUpOfARobotWithoutAnIkPathEndsWithAnError()
    {
        // The planar PKM has no IK path: its IK or speed-up run says so instead of solving another
        // robot's path (or dereferencing none).
        const Project pkm = Project::of(PlanarPkmCase(seed001Case("seed001-line")));
        for (int speedUp : {0, 1}) {
            RunController controller;
            Seen seen(controller);
            if (speedUp) controller.startSpeedUp(pkm, 2, 1);
            else controller.startIk(pkm);
            QTRY_COMPARE_WITH_TIMEOUT(seen.finished, 1, 30000);
            QVERIFY2(seen.error.contains("has no IK path"), qPrintable(seen.error));
            QCOMPARE(seen.ikFinished, 0);
        }
    }
};

QTEST_GUILESS_MAIN(TestRunController)
#include "test_run_controller.moc"
