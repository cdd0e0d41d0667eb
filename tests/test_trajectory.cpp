// Trajectory solves on the thread pool: bit-identical output for any thread count, continuity,
// batched progress, cancellation leaving a consistent partial result, unreachable points reported.
#include "io/JointCsv.h"
#include "io/ArmScenario.h"
#include "path/PathShapes.h"

#include "TestSupport.h"

#include <QtTest>
#include <chrono>
#include <set>
#include <thread>

using namespace variplan;

namespace {
std::string csvFor(const ArmScenario& s, int threads, bool workerColumn = false)
{
    PathIkOptions t = s.resolvedTrajectory();
    t.threads = threads;
    PathIkSolver solver;
    const Path path = s.buildPath();
    return jointCsvText(path, solver.solve(s.arm, path, *s.makeSolver(), t), {workerColumn});
}
}  // namespace

class TestTrajectory : public QObject {
    Q_OBJECT
private slots:
    void identicalBytesForAnyThreadCount_data()
    {
        QTest::addColumn<QString>("scenario");
        QTest::addColumn<QString>("method");
        QTest::addColumn<QString>("warmStart");
        for (const char* s : {"seed000-square", "seed000-lozenge", "seed000-circle"})
            for (const char* m : {"seed", "newton"})
                for (const char* w : {"previous", "initial"})
                    QTest::newRow(qPrintable(QString("%1 %2 %3").arg(s, m, w))) << s << m << w;
    }
    void identicalBytesForAnyThreadCount()
    {
        QFETCH(QString, scenario);
        QFETCH(QString, method);
        QFETCH(QString, warmStart);
        ArmScenario s = loadArmScenario(scenario.toStdString());
        s.method = ikMethodFromString(method.toStdString());
        s.warmStartAuto = false;
        s.trajectory.warmStart = warmStartFromString(warmStart.toStdString());
        const std::string one = csvFor(s, 1);
        QVERIFY(one.size() > 1000 * 60);
        QCOMPARE(csvFor(s, 2), one);
        QCOMPARE(csvFor(s, 8), one);
        QCOMPARE(csvFor(s, 1), one);  // and run to run
        // The serial mode (no pool) computes the same thing.
        PathIkOptions t = s.resolvedTrajectory();
        t.serial = true;
        PathIkSolver solver;
        const Path path = s.buildPath();
        QCOMPARE(jointCsvText(path, solver.solve(s.arm, path, *s.makeSolver(), t), {false}), one);
    }

    void workerColumnIsTheOnlyDifference()
    {
        const ArmScenario s = loadArmScenario("seed000-circle");
        const std::string a = csvFor(s, 1, true), b = csvFor(s, 4, true);
        const JointCsvContents ca = parseJointCsv(a, "a"), cb = parseJointCsv(b, "b");
        QVERIFY(ca.hasWorkerColumn);
        QCOMPARE(ca.result.joints.cols(), cb.result.joints.cols());
        QVERIFY((ca.result.joints.array() == cb.result.joints.array()).all());
        std::set<int> workers;
        for (const auto& p : cb.result.points) workers.insert(p.worker);
        QVERIFY(*workers.begin() >= 0 && *workers.rbegin() < 4);
    }

    void newtonCircleIsContinuousAndExact()
    {
        ArmScenario s = loadArmScenario("seed000-circle");
        s.method = IkMethod::Newton;
        PathIkSolver solver;
        const Path path = s.buildPath();
        const PathIkResult r = solver.solve(s.arm, path, *s.makeSolver(), s.resolvedTrajectory());
        QCOMPARE(r.count(IkStatus::Converged), std::size_t(1000));
        QVERIFY(r.worstError() <= 1e-9);
        // 1000 points on a 1.26 m circle: ~1.3 mm apart, about 3.5 mrad of joint motion per step. A
        // branch flip would be a large fraction of a radian; a chunk boundary whose anchor drifted
        // differently from the chunk's own walk showed as 14 mrad before the anchor chain walked.
        QVERIFY2(r.largestJointStep() < 0.005, qPrintable(QString::number(r.largestJointStep())));
        for (std::size_t i = 0; i < r.size(); ++i)
            QVERIFY((forwardKinematics(s.arm, r.joints.col(static_cast<Eigen::Index>(i))) - path.points[i]).norm() <= 1e-9);
    }

    void seedDynamicSchemeSolvesEverything()
    {
        ArmScenario s = loadArmScenario("seed000-square");
        s.trajectory.scheme = WorkSharing::PointByPoint;
        s.warmStartAuto = false;
        s.trajectory.warmStart = WarmStart::PreviousPoint;
        for (int threads : {1, 3}) {
            PathIkOptions t = s.resolvedTrajectory();
            t.threads = threads;
            PathIkSolver solver;
            const PathIkResult r = solver.solve(s.arm, s.buildPath(), *s.makeSolver(), t);
            QCOMPARE(r.count(IkStatus::Converged), std::size_t(1000));
            QVERIFY(r.largestJointStep() < 0.05);
        }
    }

    void progressIsBatchedAndComplete()
    {
        const ArmScenario s = loadArmScenario("seed000-lozenge");
        PathIkOptions t = s.resolvedTrajectory();
        t.threads = 3;
        struct Seen {
            std::size_t solved, total;
            std::vector<std::uint32_t> indices;  // a batch's indices are a view valid during the call
        };
        std::vector<Seen> batches;
        PathIkSolver solver;
        solver.solve(s.arm, s.buildPath(), *s.makeSolver(), t, [&](const ProgressBatch& b) {
            batches.push_back({b.solved, b.total, {b.indices.begin(), b.indices.end()}});
        });
        QVERIFY(batches.size() >= 2);
        QVERIFY(batches.size() <= 1000 / 10);  // batches, not one event per point
        std::set<std::uint32_t> seen;
        std::size_t last = 0;
        for (const auto& b : batches) {
            QVERIFY(b.solved > last);  // monotone under the solver's lock
            last = b.solved;
            QCOMPARE(b.total, std::size_t(1000));
            for (auto i : b.indices) QVERIFY(seen.insert(i).second);
        }
        QCOMPARE(seen.size(), std::size_t(1000));
        QCOMPARE(last, std::size_t(1000));
    }

    void cancellationStopsInsideASlowPoint_data()
    {
        QTest::addColumn<int>("scheme");
        QTest::newRow("chunked") << static_cast<int>(WorkSharing::Chunked);
        QTest::newRow("seed-dynamic") << static_cast<int>(WorkSharing::PointByPoint);
    }

    void cancellationStopsInsideASlowPoint()
    {
        // A K0 so small that one point needs ~10^8 iterations (seconds): a cancel during it must
        // not wait for the point, and the point is marked not solved, not stored half-done.
        QFETCH(int, scheme);
        ArmScenario s = loadArmScenario("seed000-circle");
        s.adaptiveGain.initialGain = gainFromMillimetreUnits(1e-12, s.adaptiveGain.objective);
        s.adaptiveGain.maxIterations = 100000000;
        PathIkOptions t = s.resolvedTrajectory();
        t.threads = 2;
        t.scheme = static_cast<WorkSharing>(scheme);
        CancelToken cancel;
        std::thread canceller([&] {
            std::this_thread::sleep_for(std::chrono::milliseconds(30));
            cancel.cancel();
        });
        PathIkSolver solver;
        const PathIkResult r = solver.solve(s.arm, s.buildPath(), *s.makeSolver(), t, {}, &cancel);
        canceller.join();
        QVERIFY(r.cancelled);
        QVERIFY2(r.wallSeconds < 2.0, qPrintable(QString("%1 s").arg(r.wallSeconds)));  // the points alone take minutes
        for (std::size_t i = 0; i < r.size(); ++i)
            if (r.points[i].status == IkStatus::NotSolved) QVERIFY(r.joints.col(static_cast<Eigen::Index>(i)).array().isNaN().all());
    }

    void cancellationLeavesConsistentPartialResult()
    {
        ArmScenario s = loadArmScenario("seed000-circle");
        s.adaptiveGain.initialGain = gainFromMillimetreUnits(1e-7, s.adaptiveGain.objective);  // slow on purpose
        PathIkOptions t = s.resolvedTrajectory();
        t.threads = 2;
        CancelToken cancel;
        std::size_t reported = 0;
        PathIkSolver solver;
        const Path path = s.buildPath();
        const PathIkResult r = solver.solve(s.arm, path, *s.makeSolver(), t,
                                                [&](const ProgressBatch& b) {
                                                    reported = b.solved;
                                                    cancel.cancel();
                                                },
                                                &cancel);
        QVERIFY(r.cancelled);
        QVERIFY(r.solvedCount() > 0);
        QVERIFY(r.solvedCount() < 1000);
        QCOMPARE(r.solvedCount(), reported);  // every finished point was reported, none lost
        for (std::size_t i = 0; i < r.size(); ++i) {
            const auto col = r.joints.col(static_cast<Eigen::Index>(i));
            if (r.points[i].status == IkStatus::NotSolved) {
                QVERIFY(col.array().isNaN().all());
                QCOMPARE(r.points[i].worker, std::int16_t(-1));
            } else {
                QVERIFY(col.allFinite());
                QVERIFY(std::abs((forwardKinematics(s.arm, col) - path.points[i]).norm() - r.points[i].error) < 1e-15);
            }
        }
        // The same solver object runs again normally after a cancelled run.
        cancel.reset();
        s.adaptiveGain.initialGain = gainFromMillimetreUnits(1e-5, s.adaptiveGain.objective);
        QCOMPARE(solver.solve(s.arm, path, *s.makeSolver(), t, {}, &cancel).solvedCount(), std::size_t(1000));
    }

    void anExhaustedIterationBudgetStopsTheSolveAndSaysSo()
    {
        // Points that each run to the per-point cap (a tiny K0) would multiply into hours on a long
        // path; the solve stops once the points used iterationBudgetPerPoint x points iterations.
        ArmScenario s = loadArmScenario("seed000-circle");
        s.adaptiveGain.initialGain = gainFromMillimetreUnits(1e-12, s.adaptiveGain.objective);
        s.adaptiveGain.maxIterations = 20000;
        s.pathSpec.count = 200;
        const Path path = s.buildPath();
        for (WorkSharing scheme : {WorkSharing::Chunked, WorkSharing::PointByPoint}) {
            PathIkOptions t = s.resolvedTrajectory();
            t.threads = 2;
            t.scheme = scheme;
            t.iterationBudgetPerPoint = 2000;  // 4 x 10^5 in all: about 20 points of 20000
            CancelToken cancel;
            PathIkSolver solver;
            const PathIkResult r = solver.solve(s.arm, path, *s.makeSolver(), t, {}, &cancel);
            QVERIFY(r.budgetExhausted);
            QVERIFY(!r.cancelled);
            QVERIFY(!cancel.isCancelled());  // the caller's token is left alone
            QCOMPARE(r.iterationBudget, 400000LL);
            QVERIFY2(r.solvedCount() >= 20 && r.solvedCount() < 40, qPrintable(QString::number(r.solvedCount())));
            // At most the points in flight when it ran out go past the budget, each under its own cap.
            QVERIFY(r.totalIterations() <= r.iterationBudget + 2LL * s.adaptiveGain.maxIterations);
            for (std::size_t i = 0; i < r.size(); ++i)
                if (r.points[i].status == IkStatus::NotSolved) QVERIFY(r.joints.col(static_cast<Eigen::Index>(i)).array().isNaN().all());
        }
        // The defaults leave a normal solve alone, and the same solver runs a fresh budget each time.
        s.adaptiveGain.initialGain = gainFromMillimetreUnits(1e-5, s.adaptiveGain.objective);
        PathIkSolver solver;
        const PathIkResult ok = solver.solve(s.arm, path, *s.makeSolver(), s.resolvedTrajectory());
        QVERIFY(!ok.budgetExhausted);
        QCOMPARE(ok.count(IkStatus::Converged), path.size());
    }

    void unreachablePointsAreReportedPerPoint()
    {
        ArmScenario s = loadArmScenario("seed000-circle");
        s.method = IkMethod::Newton;
        const Path path = linePath({1.0, 0.0}, {2.0, 0.0}, 101);  // reach 1.5 m: half the line is outside
        PathIkSolver solver;
        const PathIkResult r = solver.solve(s.arm, path, *s.makeSolver(), s.resolvedTrajectory());
        QCOMPARE(r.solvedCount(), std::size_t(101));
        QCOMPARE(r.count(IkStatus::Unreachable), std::size_t(50));
        QCOMPARE(statusName(r.points[100].status), statusName(IkStatus::Unreachable));
        QVERIFY(std::abs(r.points[100].error - 0.5) < 1e-6);
        QCOMPARE(statusName(r.points[10].status), statusName(IkStatus::Converged));
    }
};

QTEST_GUILESS_MAIN(TestTrajectory)
#include "test_trajectory.moc"
