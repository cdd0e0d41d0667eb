// What a live window needs from the core, tested headless: planning progress and cancellation
// (AL and Ipopt, and a solve waiting for the Ipopt lock), IK progress batches that carry their
// records, the project document (round trip, older formats, every error keyed by field), the
// orchestration layer, and actuator work in joules checked against an independent integration.
#include "project/Project.h"
#include "parallel/JobRunner.h"
#include "planning/AugmentedLagrangian.h"
#include "planning/IpoptSolver.h"
#include "planning/PlanarPkmPlanningRobot.h"
#include "run/ProjectRuns.h"
#include "studies/PlanningStudies.h"
#include "studies/SpeedUpMeasurement.h"
#include "robots/PlanarPkmCase.h"
#include "robots/SerialArmCase.h"

#include <QTemporaryDir>
#include <QtTest>
#include <chrono>
#include <thread>

using namespace variplan;
using Clock = std::chrono::steady_clock;

namespace {
/// The default project on a shorter circle (fast IK), with the Newton solver.
Project smallArmProject(std::size_t points = 200)
{
    Project p = Project::defaults();
    p.robotCase<SerialArmCase>().scenario.method = IkMethod::Newton;
    p.robotCase<SerialArmCase>().scenario.pathSpec.count = points;
    p.robotCase<SerialArmCase>().planning.intervals = 30;
    return p;
}

double millisecondsSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }
}  // namespace

class TestLiveRuns : public QObject {
    Q_OBJECT
private slots:
    void alReportsProgressAndMatchesItsHistory()
    {
        Project p = Project::of(PlanarPkmCase(seed001Case("seed001-line")));
        p.robotCase<PlanarPkmCase>().settings.intervals = 10;
        std::vector<PlanProgress> reports;
        const int variables = buildPlanningProblem(p, nullptr)->variableCount();
        const PlanRun run = runPlan(p, PlannerKind::AugmentedLagrangian, nullptr,
                                    [&](const PlanProgress& r) {
                                        QVERIFY(r.iterate && r.iterate->size() == variables);
                                        reports.push_back(r);
                                    });
        QVERIFY(run.succeeded());
        int outers = 0, inners = 0;
        for (const PlanProgress& r : reports) {
            if (r.kind == PlanProgress::Kind::Outer) {
                const OuterIterationRecord& h = run.result.history[static_cast<std::size_t>(outers++)];
                QCOMPARE(r.outer, h.outer);
                QCOMPARE(r.objective, h.objective);
                QCOMPARE(r.travelTime, h.travelTime);
                QCOMPARE(r.cost, h.cost);
            } else {
                QVERIFY(r.kind == PlanProgress::Kind::Inner);
                ++inners;
            }
        }
        QCOMPARE(outers, static_cast<int>(run.result.history.size()));
        QVERIFY(inners >= run.result.innerIterations / 10 - outers);
        // Progress does not change the iterates.
        const PlanRun quiet = runPlan(p, PlannerKind::AugmentedLagrangian);
        QCOMPARE(quiet.result.objective, run.result.objective);
    }

    void cancellingTheArmAlPlanReturnsWithinAHundredMilliseconds()
    {
        const Project p = smallArmProject();
        const IkRun ik = runIk(p);
        CancelToken cancel;
        Clock::time_point cancelledAt;
        int reportsAfterCancel = 0;
        const auto progress = [&](const PlanProgress& r) {
            if (cancel.isCancelled()) ++reportsAfterCancel;
            if (r.inner >= 50 && !cancel.isCancelled()) {
                cancelledAt = Clock::now();
                cancel.cancel();
            }
        };
        const PlanRun run = runPlan(p, PlannerKind::AugmentedLagrangian, &ik, progress, &cancel);
        const double ms = millisecondsSince(cancelledAt);
        QCOMPARE(toString(run.result.status), std::string("cancelled"));
        QVERIFY2(ms < 100.0, qPrintable(QString("returned %1 ms after the cancel").arg(ms)));
        QCOMPARE(run.result.z.size(), run.problem->variableCount());
        QVERIFY(run.result.z.allFinite());
        QVERIFY(run.result.innerIterations >= 50);
        QCOMPARE(run.samples.size(), static_cast<std::size_t>(p.robotCase<SerialArmCase>().planning.intervals + 1));
    }

    void ipoptReportsEveryIterationAndStopsOnCancel()
    {
        Project p = Project::of(PlanarPkmCase(seed001Case("seed001-line")));
        p.robotCase<PlanarPkmCase>().settings.intervals = 20;
        int reports = 0;
        const PlanRun full = runPlan(p, PlannerKind::Ipopt, nullptr, [&](const PlanProgress& r) {
            QVERIFY(r.solver == PlanProgress::Solver::Ipopt);
            ++reports;
        });
        QVERIFY(full.succeeded());
        QCOMPARE(reports, full.result.iterations + 1);  // iteration 0 is reported too
        CancelToken cancel;
        const PlanRun stopped = runPlan(p, PlannerKind::Ipopt, nullptr, [&](const PlanProgress& r) {
            if (r.inner == 5) cancel.cancel();
        }, &cancel);
        QCOMPARE(toString(stopped.result.status), std::string("cancelled"));
        QVERIFY(stopped.result.iterations <= 6);
    }

    void aSolveWaitingForTheIpoptLockCanBeCancelled()
    {
        Project p = Project::of(PlanarPkmCase(seed001Case("seed001-line")));
        p.robotCase<PlanarPkmCase>().settings.intervals = 60;
        CancelToken stopFirst, stopSecond;
        std::atomic<bool> started{false};
        std::thread first([&] {
            runPlan(p, PlannerKind::Ipopt, nullptr, [&](const PlanProgress&) { started = true; }, &stopFirst);
        });
        while (!started) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        stopSecond.cancel();
        const auto t0 = Clock::now();
        const PlanResult waiting = solveWithIpopt(PlanarPkmTimeEnergyProblem(p.robotCase<PlanarPkmCase>().pkm, p.robotCase<PlanarPkmCase>().settings), [&] {
            IpoptOptions o;
            o.cancel = &stopSecond;
            return o;
        }());
        const double ms = millisecondsSince(t0);
        stopFirst.cancel();
        first.join();
        QCOMPARE(toString(waiting.status), std::string("cancelled"));
        QVERIFY2(ms < 100.0, qPrintable(QString("%1 ms").arg(ms)));
    }

    void ikBatchesCarryTheirRecords()
    {
        for (WorkSharing scheme : {WorkSharing::Chunked, WorkSharing::PointByPoint}) {
            Project p = smallArmProject(500);
            p.robotCase<SerialArmCase>().scenario.trajectory.scheme = scheme;
            p.robotCase<SerialArmCase>().scenario.trajectory.threads = 2;
            p.robotCase<SerialArmCase>().scenario.trajectory.reportInterval = 7;
            std::vector<PointRecord> seen(500);
            std::vector<int> hits(500, 0);
            std::size_t largest = 0;
            const IkRun run = runIk(p, [&](const ProgressBatch& b) {
                largest = std::max(largest, b.indices.size());
                for (std::size_t j = 0; j < b.indices.size(); ++j) {
                    seen[b.indices[j]] = b.record(j);
                    ++hits[b.indices[j]];
                    QCOMPARE(b.joints(j).size(), Eigen::Index(3));
                }
            });
            for (std::size_t i = 0; i < 500; ++i) {
                QCOMPARE(hits[i], 1);
                QCOMPARE(seen[i].error, run.result.points[i].error);
                QCOMPARE(seen[i].worker, run.result.points[i].worker);
                QCOMPARE(seen[i].iterations, run.result.points[i].iterations);
            }
            if (scheme == WorkSharing::PointByPoint) QVERIFY(largest <= 7);
            else QCOMPARE(largest, std::size_t(50));
        }
    }

    void jobRunnerHandsResultsToDoneAndCancelsInsideAJob()
    {
        JobRunner runner;
        CancelToken cancel;
        std::vector<int> doneOrder;
        const auto r = runner.run<int>(
            4,
            [&](int i) {
                if (i == 1) {  // a long job that stops once cancelled
                    cancel.cancel();
                    while (!cancel.isCancelled()) {}
                    return -1;
                }
                return i * 10;
            },
            1, &cancel, [&](int i, int, const int& v) { doneOrder.push_back(v); QCOMPARE(v, i == 1 ? -1 : i * 10); });
        QCOMPARE(r[0], 0);
        QCOMPARE(r[1], -1);
        QCOMPARE(r[2], 0);  // never started
        QCOMPARE(doneOrder.size(), std::size_t(2));
    }

    void speedUpIsMeasuredCellByCellWithEveryRepeat()
    {
        ArmScenario s = smallArmProject(2000).robotCase<SerialArmCase>().scenario;
        std::vector<SpeedUpCell> seen;
        const auto cells = measureSpeedUpCells(s, 2, 3, [&](const SpeedUpCell& c) { seen.push_back(c); });
        QCOMPARE(cells.size(), std::size_t(9));  // serial, 1 and 2 workers, 3 repeats each
        QCOMPARE(seen.size(), cells.size());
        for (std::size_t k = 0; k < cells.size(); ++k) {
            QCOMPARE(cells[k].threads, static_cast<int>(k / 3));
            QCOMPARE(cells[k].repeat, static_cast<int>(k % 3));
            QVERIFY(cells[k].seconds > 0);
        }
        CancelToken cancel;
        const auto stopped = measureSpeedUpCells(s, 2, 3, [&](const SpeedUpCell& c) {
            if (c.threads == 1 && c.repeat == 0) cancel.cancel();
        }, &cancel);
        QCOMPARE(stopped.size(), std::size_t(4));
    }

    void speedUpSummaryKeepsTheSpread()
    {
        const std::vector<SpeedUpCell> cells{{0, 0, 2.0}, {0, 1, 2.0}, {1, 0, 2.0}, {1, 1, 2.0}, {2, 0, 1.0}, {2, 1, 1.25}};
        const auto rows = summarizeSpeedUp(cells);
        QCOMPARE(rows.size(), std::size_t(2));
        QCOMPARE(rows[0].threads, 1);
        QCOMPARE(rows[0].efficiency, 1.0);
        QCOMPARE(rows[1].meanSeconds, 1.125);
        QCOMPARE(rows[1].meanSpeedUp, 2.0 / 1.125);
        QCOMPARE(rows[1].minSpeedUp, 1.6);
        QCOMPARE(rows[1].maxSpeedUp, 2.0);
        QCOMPARE(rows[1].efficiency, 2.0 / (2 * 1.125));
        QVERIFY(summarizeSpeedUp({{1, 0, 1.0}}).empty());  // no serial cell: no speed-up
    }

    void armStudiesReportEachPointAndStop()
    {
        Project p = smallArmProject();
        p.robotCase<SerialArmCase>().planning.intervals = 12;
        p.robotCase<SerialArmCase>().planning.passages = 1;
        StudyOptions o;
        o.solver = PlannerKind::AugmentedLagrangian;
        o.threads = 1;
        int done = 0;
        o.done = [&](int, const StudyPoint& pt) {
            ++done;
            QVERIFY(!pt.history.empty());  // T and cost per outer iteration
            QCOMPARE(pt.history.back().travelTime, pt.travelTime);
        };
        const auto points = runProjectStudy(p, StudyParameter::Iota, {0.2, 5.0}, o);
        QCOMPARE(done, 2);
        QVERIFY(points[0].travelTime > points[1].travelTime);  // a larger time weight, a faster motion
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, runProjectStudy(p, StudyParameter::LegMass, {1.0}, o));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, runProjectStudy(p, StudyParameter::EndEffectorMass, {-1.0}, o));
        // Cancelled inside the first job: it returns cancelled and the next never starts.
        CancelToken cancel;
        o.cancel = &cancel;
        o.done = {};
        o.solver = PlannerKind::AugmentedLagrangian;
        p.planner.al.innerSolver = AugmentedLagrangianOptions::InnerSolver::Stagewise;  // slow enough to be cancelled in the first job
        const IkRun ik = runIk(p);
        std::thread stopper([&] {
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            cancel.cancel();
        });
        const auto stopped = runProjectStudy(p, StudyParameter::Iota, {0.2, 5.0, 1.0}, o, &ik);
        stopper.join();
        QCOMPARE(toString(stopped[2].status), std::string("failed"));  // default: never run
        QVERIFY(stopped[0].status == PlanStatus::Cancelled || stopped[1].status == PlanStatus::Cancelled);
    }

    void projectRoundTripsThroughItsFile()
    {
        QTemporaryDir dir;
        Project p = smallArmProject();
        p.name = "round trip";
        p.robotCase<SerialArmCase>().planning.passageIndices = {40, 90, 150};
        p.robotCase<SerialArmCase>().planning.u = 2e-4;
        p.planner.solver = PlannerKind::Ipopt;
        p.planner.al.initialPenalty = 500;
        p.planner.al.preconditioner = AugmentedLagrangianOptions::Preconditioner::Diagonal;
        p.planner.ipopt.maxIterations = 123;
        p.robotCase<PlanarPkmCase>().settings.weights.iota = 0.5;
        p.robotCase<SerialArmCase>().scenario.arm.links[1].length = 0.45;
        const std::string file = dir.filePath("p.variplan.json").toStdString();
        saveProjectFile(p, file);
        QVERIFY(isProjectFile(file));
        const Project back = loadProject(file);
        QCOMPARE(projectJsonText(back), projectJsonText(p));
        QCOMPARE(back.robotCase<SerialArmCase>().planning.passageIndices, (std::vector<std::size_t>{40, 90, 150}));
        QCOMPARE(back.planner.ipopt.maxIterations, 123);
        QCOMPARE(back.robotCase<SerialArmCase>().scenario.arm.links[1].length, 0.45);
        // Passages placed by index are where the planner puts them.
        const PlanRun run = runPlan(back, PlannerKind::Ipopt);
        QCOMPARE(run.passagePathIndices, (std::vector<std::size_t>{40, 90, 150}));
        QVERIFY(run.succeeded());
    }

    void olderFormatsLoadIntoAProject()
    {
        const Project arm = loadProject("seed000-square");
        QVERIFY(arm.isActive<SerialArmCase>());
        QCOMPARE(arm.robotCase<SerialArmCase>().scenario.pathSpec.type, std::string("square"));
        const Project pkm = loadProject("seed001-passage");
        QVERIFY(pkm.isActive<PlanarPkmCase>());
        QCOMPARE(pkm.robotCase<PlanarPkmCase>().settings.passages.size(), std::size_t(3));
    }

    void validationListsEveryErrorByField()
    {
        Project p = Project::defaults();
        p.robotCase<SerialArmCase>().scenario.arm.links[1].length = -0.2;
        p.robotCase<SerialArmCase>().scenario.arm.links[2].mass = 0.0;
        p.robotCase<SerialArmCase>().scenario.adaptiveGain.decrementFactor = 0.5;
        p.robotCase<SerialArmCase>().planning.torqueLimit = -1;
        p.planner.al.initialPenalty = 0;
        p.planner.ipopt.tolerance = -1;
        p.robotCase<SerialArmCase>().scenario.pathSpec.count = 5000000;  // over kMaxPathPoints
        const ValidationReport r = validateProject(p);
        QStringList keys;
        for (const FieldIssue& i : r.issues()) keys << QString::fromStdString(i.key);
        for (const char* k : {"serial-arm.robot.links[1].length", "serial-arm.robot.links[2].mass", "serial-arm.solver.adaptive_gain.decrement_factor",
                              "serial-arm-planning.torque_limit", "planner.al.initial_penalty", "planner.ipopt.tolerance", "serial-arm.path.points"})
            QVERIFY2(keys.contains(k), qPrintable(keys.join(", ")));
        QVERIFY(r.find("serial-arm.robot.links") != nullptr);
        QVERIFY(r.find("serial-arm.robot.payload_mass") == nullptr);
        p.robotCase<SerialArmCase>().scenario.pathSpec.count = 1000;  // (in a file, an out-of-range count is a reader's error, listed alone)
        // A file with those errors names them all.
        QTemporaryDir dir;
        const std::string file = dir.filePath("bad.json").toStdString();
        saveProjectFile(p, file);
        try {
            loadProject(file);
            QFAIL("a bad project loaded");
        } catch (const ScenarioError& e) {
            const QString m = e.what();
            QVERIFY2(m.contains("links[1].length") && m.contains("links[2].mass") && m.contains("planner.al.initial_penalty"),
                     qPrintable(m));
        }
        QVERIFY(validateProject(Project::defaults()).ok());
    }

    void pkmPlanningSettingsListEveryErrorByField()
    {
        Project p = Project::defaults();
        p.activate(PlanarPkmCase::kKind);
        TimeEnergySettings& s = p.robotCase<PlanarPkmCase>().settings;
        s.intervals = 1;
        s.hMin = -0.1;
        s.target = Eigen::Vector2d(5.0, 5.0);
        s.type2Margin = 1.5;
        s.passages = {{Eigen::Vector2d(0.0, -1.3), 0.0, -1}, {Eigen::Vector2d(9.0, -1.3), 1e-3, -1}};
        s.weights.iota = -1;
        const ValidationReport r = validateProject(p);
        QStringList keys;
        for (const FieldIssue& i : r.issues()) keys << QString::fromStdString(i.key);
        for (const char* k : {"planar-pkm.planning.intervals", "planar-pkm.planning.h_min", "planar-pkm.planning.target[0]", "planar-pkm.planning.type2_margin",
                              "planar-pkm.planning.passages[0].tolerance", "planar-pkm.planning.passages[1].position[0]", "planar-pkm.planning.weights.iota"})
            QVERIFY2(keys.contains(k), qPrintable(keys.join(", ")));
        QVERIFY2(!r.find("planar-pkm.planning.start"), qPrintable(keys.join(", ")));  // nor a coordinate of it
        // The throwing form keeps its first message.
        const PlanarPkmPlanningRobot robot(p.robotCase<PlanarPkmCase>().pkm, 0.05, 0.05);
        try {
            s.validate(robot);
            QFAIL("bad settings validated");
        } catch (const std::invalid_argument& e) {
            QCOMPARE(QString(e.what()), QString("intervals must be in 2 .. 100000"));
        }
    }

    void workIsTheIntegralOfActuatorPowerInJoules()
    {
        // The arm, rest to rest and without friction: the signed work of the torques equals the
        // change of potential energy, and the unsigned work the fine integral of |power|.
        Project p = smallArmProject();
        p.robotCase<SerialArmCase>().planning.intervals = 12;
        p.robotCase<SerialArmCase>().planning.passages = 1;
        const PlanRun run = runPlan(p, PlannerKind::Ipopt);
        QVERIFY(run.succeeded());
        const TimeEnergyProblem& problem = *run.problem;
        double absolute = 0.0, signedWork = 0.0;
        for (std::size_t k = 0; k + 1 < run.samples.size(); ++k) {
            const PlannedSample& s = run.samples[k];
            constexpr int steps = 400;
            for (int i = 0; i < steps; ++i) {
                const double t = (i + 0.5) * s.h / steps;
                const Eigen::VectorXd q = s.p + t * s.w + 0.5 * t * t * s.v, w = s.w + t * s.v;
                const double power = problem.robot().forces(q, w, s.v).dot(w);
                absolute += std::abs(power) * s.h / steps;
                signedWork += power * s.h / steps;
            }
        }
        QVERIFY2(std::abs(run.work - absolute) < 2e-3 * absolute, qPrintable(QString("%1 vs %2").arg(run.work).arg(absolute)));
        auto potential = [&](const Eigen::VectorXd& q) {
            const SerialArm& arm = p.robotCase<SerialArmCase>().scenario.arm;
            double e = 0.0, angle = 0.0, y = 0.0;
            for (int i = 0; i < arm.dof(); ++i) {
                const ArmLink& l = arm.links[static_cast<std::size_t>(i)];
                angle += q[i];
                e += l.mass * arm.gravity * (y + l.comDistance * std::sin(angle));
                y += l.length * std::sin(angle);
            }
            return e + arm.payloadMass * arm.gravity * y;
        };
        const double dPotential = potential(run.samples.back().p) - potential(run.samples.front().p);
        QVERIFY2(std::abs(signedWork - dPotential) < 1e-3 * std::max(1.0, std::abs(dPotential)),
                 qPrintable(QString("signed work %1 J, potential change %2 J").arg(signedWork).arg(dPotential)));
        QVERIFY(run.work >= std::abs(dPotential));
        QCOMPARE(run.samples.front().work, 0.0);
        for (std::size_t k = 1; k < run.samples.size(); ++k) QVERIFY(run.samples[k].work >= run.samples[k - 1].work);
    }

    void pkmPowerUsesTheSliderSpeeds()
    {
        Project p = Project::of(PlanarPkmCase(seed001Case("seed001-line")));
        p.robotCase<PlanarPkmCase>().settings.intervals = 10;
        const PlanRun run = runPlan(p, PlannerKind::Ipopt);
        const PlanarPkm& pkm = p.robotCase<PlanarPkmCase>().pkm;
        for (const PlannedSample& s : run.samples) {
            // Slider speeds by central differences of the slider positions along the EE velocity.
            const double dt = 1e-6;
            const Point2 a(s.p[0] - dt * s.w[0], s.p[1] - dt * s.w[1]), b(s.p[0] + dt * s.w[0], s.p[1] + dt * s.w[1]);
            const Eigen::Vector2d speed = (*sliderPositions(pkm, b) - *sliderPositions(pkm, a)) / (2 * dt);
            QVERIFY(std::abs(s.power - s.tau.dot(speed)) < 1e-5 * std::max(1.0, std::abs(s.power)));
        }
    }
};

QTEST_GUILESS_MAIN(TestLiveRuns)
#include "test_live_runs.moc"
