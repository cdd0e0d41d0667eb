// Parameter studies as parallel jobs: results in index order and identical for any thread count;
// cancellation stops handing out jobs; bad study values rejected before any work.
#include "parallel/JobRunner.h"
#include "studies/PlanningStudies.h"
#include "studies/SavedStudies.h"
#include "io/ArmScenario.h"
#include "project/SavedPlans.h"
#include "robots/PlanarPkmCase.h"
#include "robots/SerialArmCase.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QtTest>
#include <functional>
#include <cmath>

using namespace variplan;

namespace {
/// The PKM case `base`, with Ipopt (useIpopt) or the AL (warm-started unless warmStart is false).
std::vector<StudyPoint> runPlanningStudy(const PlanarPkmPlanningCase& base, StudyParameter parameter, const std::vector<double>& values,
                                         bool useIpopt, int threads, bool warmStart = true)
{
    StudyOptions o;
    o.solver = useIpopt ? PlannerKind::Ipopt : PlannerKind::AugmentedLagrangian;
    o.threads = threads;
    o.warmStart = warmStart;
    return runProjectStudy(Project::of(PlanarPkmCase(base)), parameter, values, o);
}
}  // namespace

class TestStudies : public QObject {
    Q_OBJECT
private slots:
    void jobRunnerKeepsIndexOrder()
    {
        JobRunner runner;
        for (int threads : {1, 2, 5}) {
            int calls = 0;
            const auto r = runner.run<double>(50, [](int i) { return std::sqrt(double(i)); }, threads, nullptr,
                                              [&](int i, int n, const double& v) {
                                                  QCOMPARE(n, calls + 1);  // in order: a bar ends at 100 %
                                                  calls = n;
                                                  QCOMPARE(v, std::sqrt(double(i)));
                                              });
            QCOMPARE(r.size(), std::size_t(50));
            for (int i = 0; i < 50; ++i) QCOMPARE(r[static_cast<std::size_t>(i)], std::sqrt(double(i)));
            QCOMPARE(calls, 50);
        }
        CancelToken cancel;
        cancel.cancel();
        const auto none = runner.run<int>(10, [](int) { return 1; }, 2, &cancel);
        QCOMPARE(std::count(none.begin(), none.end(), 1), 0);
    }

    void studyIsIdenticalForAnyThreadCount()
    {
        PlanarPkmPlanningCase base = seed001Case("seed001-line");
        base.settings.intervals = 8;
        const std::vector<double> masses{15.0, 20.0, 30.0};
        const auto one = runPlanningStudy(base, StudyParameter::EndEffectorMass, masses, false, 1);
        for (int threads : {2, 3}) {
            const auto many = runPlanningStudy(base, StudyParameter::EndEffectorMass, masses, false, threads);
            for (std::size_t i = 0; i < masses.size(); ++i) {
                QCOMPARE(many[i].objective, one[i].objective);  // bit-identical
                QCOMPARE(many[i].travelTime, one[i].travelTime);
            }
        }
        // Heavier end effector: more energy and larger forces.
        QVERIFY(one[2].cost > one[1].cost && one[1].cost > one[0].cost);
        QVERIFY(one[2].maxForce > one[0].maxForce);
        // Ipopt runs one solve at a time inside (MUMPS is not thread-safe) but the study still works.
        const auto ip = runPlanningStudy(base, StudyParameter::Iota, {0.1, 1.0, 10.0}, true, 2);
        for (const auto& pt : ip) QCOMPARE(toString(pt.status), std::string("optimal"));
        QVERIFY(ip[2].travelTime < ip[0].travelTime);  // a larger time weight gives a faster motion
    }

    void warmStartedStudyIsFasterAndThreadIndependent()
    {
        // The AL's default: each value from the previous value's plan, in chains of kWarmStartChain.
        PlanarPkmPlanningCase base = seed001Case("seed001-line");
        base.settings.intervals = 10;
        const std::vector<double> iota{1.0, 1.1, 1.21, 1.331, 1.4641};  // two chains: 0-3 and 4
        const auto warm = runPlanningStudy(base, StudyParameter::Iota, iota, false, 1);
        const auto warm2 = runPlanningStudy(base, StudyParameter::Iota, iota, false, 2);
        const auto cold = runPlanningStudy(base, StudyParameter::Iota, iota, false, 2, false);
        QCOMPARE(kWarmStartChain, 4);
        for (std::size_t i = 0; i < iota.size(); ++i) {
            QCOMPARE(warm2[i].objective, warm[i].objective);  // the chains do not depend on the thread count
            QCOMPARE(toString(warm[i].status), std::string("optimal"));
            const bool head = i % kWarmStartChain == 0;
            QCOMPARE(warm[i].warmStarted, !head);
            QVERIFY(!cold[i].warmStarted);
            QVERIFY(std::abs(warm[i].objective - cold[i].objective) <= 1e-6 * cold[i].objective);  // the same optimum
            if (head) QCOMPARE(warm[i].innerIterations, cold[i].innerIterations);  // a chain's head starts cold
            else QVERIFY2(warm[i].innerIterations * 3 < cold[i].innerIterations,  // measured: 22-28 vs 164-251
                          qPrintable(QString("value %1: %2 warm vs %3 cold inner iterations")
                                         .arg(iota[i]).arg(warm[i].innerIterations).arg(cold[i].innerIterations)));
        }
    }

    void theArmAlongItsPathIsStudiedOverItsTorqueLimitAndTimeWeight()
    {
        // The drawn path timed for each value (the barrier method, no warm start along the path):
        // identical for any thread count; a higher limit is never slower, and the fastest timing
        // uses the limit fully until the time-energy trade-off stops asking for more.
        Project base = loadProject("seed000-circle");
        base.robotCase<SerialArmCase>().planning.timing = ArmTiming::AlongPath;
        StudyOptions o;
        o.solver = PlannerKind::AugmentedLagrangian;
        o.threads = 1;
        const std::vector<double> limits{50.0, 70.0, 90.0};
        const auto one = runProjectStudy(base, StudyParameter::TorqueLimit, limits, o);
        o.threads = 2;
        const auto two = runProjectStudy(base, StudyParameter::TorqueLimit, limits, o);
        for (std::size_t i = 0; i < limits.size(); ++i) {
            QCOMPARE(toString(one[i].status), std::string("optimal"));
            QCOMPARE(two[i].objective, one[i].objective);  // bit-identical
            QVERIFY(!one[i].warmStarted);
            QVERIFY(one[i].maxForce <= limits[i] * (1 + 1e-9));
            if (i > 0) QVERIFY(one[i].travelTime < one[i - 1].travelTime);
        }
        const auto pareto = runProjectStudy(base, StudyParameter::Iota, {0.1, 1.0, 10.0}, o);
        QVERIFY(pareto[0].travelTime > pareto[1].travelTime && pareto[1].travelTime > pareto[2].travelTime);
        QVERIFY(pareto[0].cost < pareto[1].cost && pareto[1].cost < pareto[2].cost);
        // The PKM has no torque limit to study.
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 runPlanningStudy(seed001Case("seed001-line"), StudyParameter::TorqueLimit, {10.0}, true, 1));
    }

    void badValuesAreRejected()
    {
        const PlanarPkmPlanningCase base = seed001Case("seed001-line");
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, runPlanningStudy(base, StudyParameter::Iota, {1.0, -2.0}, true, 1));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, runPlanningStudy(base, StudyParameter::EndEffectorMass, {0.0}, true, 1));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, studyParameterFromString("colour"));
    }

    void studyValuesAreReadAndWrittenExactly()
    {
        QCOMPARE(parseStudyValues(" 0.1, 1,10 "), (std::vector<double>{0.1, 1.0, 10.0}));
        const std::vector<double> odd{0.1 + 0.2, 1.0 / 3.0, 5.07, 1e-300};
        QCOMPARE(parseStudyValues(formatStudyValues(odd)), odd);  // shortest form, exact
        QCOMPARE(QString::fromStdString(formatStudyValues({0.05, 2.0})), QString("0.05, 2"));
        for (const char* bad : {"", "1,,2", "1, x", "nan", "inf"}) {
            try {
                parseStudyValues(bad);
                QFAIL(bad);
            } catch (const std::invalid_argument& e) {
                QVERIFY2(std::string(e.what()).find("is not a number") != std::string::npos, e.what());
            }
        }
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, parseStudyValues(std::string(2 * kMaxStudyValues, ',')));
    }

    void aSavedStudyRoundTripsExactlyAndABrokenOneIsNamed()
    {
        // A study as the window keeps it: through the project file and back, every number the same.
        Project project = Project::of(PlanarPkmCase(seed001Case("seed001-line")));
        project.active().setIntervals(10);
        StudyOptions o;
        o.solver = PlannerKind::AugmentedLagrangian;
        SavedStudy s;
        s.inputs = project;
        s.run.robot = project.activeKind();
        s.run.settings = {"ee-mass", {10.0, 20.0 / 3.0, 30.0}, PlannerKind::AugmentedLagrangian, true};
        s.run.axis = "end-effector mass [kg]";
        s.run.points = runProjectStudy(project, StudyParameter::EndEffectorMass, s.run.settings.values, o);
        s.run.points.erase(s.run.points.begin() + 1);  // as a cancelled study keeps them
        s.run.cancelled = true;
        Project saved = project;
        storeStudies(saved, {s});
        const Project back = projectFromJson(QJsonDocument::fromJson(QByteArray::fromStdString(projectJsonText(saved))).object());
        const std::vector<SavedStudy> read = savedStudies(back);
        QCOMPARE(static_cast<int>(read.size()), 1);
        const StudyRun& r = read.front().run;
        QCOMPARE(r.robot, s.run.robot);
        QCOMPARE(r.settings.parameter, s.run.settings.parameter);
        QCOMPARE(r.settings.values, s.run.settings.values);
        QVERIFY(r.settings.solver == PlannerKind::AugmentedLagrangian && r.settings.warmStart && r.cancelled);
        QCOMPARE(r.axis, s.run.axis);
        QCOMPARE(r.points.size(), s.run.points.size());
        for (std::size_t i = 0; i < r.points.size(); ++i) {
            const StudyPoint &a = r.points[i], &b = s.run.points[i];
            QVERIFY(a.parameter == b.parameter && a.status == b.status && a.travelTime == b.travelTime && a.cost == b.cost && a.work == b.work &&
                    a.objective == b.objective && a.maxViolation == b.maxViolation && a.maxForce == b.maxForce &&
                    a.iterations == b.iterations && a.innerIterations == b.innerIterations && a.warmStarted == b.warmStarted &&
                    a.alongPath == b.alongPath);
        }
        QCOMPARE(inputsFingerprint(read.front().inputs), inputsFingerprint(project));
        // Other results are kept beside them; none left: the section goes.
        saved.results.insert("other", 1);
        storeStudies(saved, {});
        QVERIFY(!saved.results.contains("studies") && saved.results.contains("other"));
        // A broken field is named.
        auto brokenAt = [&](const std::function<void(QJsonObject&)>& breakIt) {
            Project p = project;
            storeStudies(p, {s});
            QJsonArray studies = p.results.value("studies").toArray();
            QJsonObject first = studies[0].toObject();
            breakIt(first);
            studies[0] = first;
            p.results["studies"] = studies;
            try {
                savedStudies(p);
            } catch (const ScenarioError& e) {
                return std::string(e.what());
            }
            return std::string("no error");
        };
        QVERIFY(brokenAt([](QJsonObject& o) { o.insert("robot", "crane"); }).find("results.studies[0].robot") != std::string::npos);
        QVERIFY(brokenAt([](QJsonObject& o) { o.insert("parameter", "colour"); }).find("results.studies[0].parameter") != std::string::npos);
        QVERIFY(brokenAt([](QJsonObject& o) {
                    QJsonArray points = o.value("points").toArray();
                    QJsonObject pt = points[0].toObject();
                    pt.insert("work", "lots");
                    points[0] = pt;
                    o.insert("points", points);
                }).find("results.studies[0].points[0].work") != std::string::npos);
        QVERIFY(brokenAt([](QJsonObject& o) {
                    QJsonArray points = o.value("points").toArray();
                    QJsonObject pt = points[0].toObject();
                    pt.insert("value", 99.0);
                    points[0] = pt;
                    o.insert("points", points);
                }).find("results.studies[0].points[0].value") != std::string::npos);
        QVERIFY(brokenAt([](QJsonObject& o) { o.insert("colour", 1); }).find("colour") != std::string::npos);
    }
};

QTEST_GUILESS_MAIN(TestStudies)
#include "test_studies.moc"
