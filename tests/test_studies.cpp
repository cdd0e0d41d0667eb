// Parameter studies as parallel jobs: results in index order and identical for any thread count;
// cancellation stops handing out jobs; bad study values rejected before any work.
#include "parallel/JobRunner.h"
#include "studies/PlanningStudies.h"
#include "robots/PlanarPkmCase.h"
#include "robots/SerialArmCase.h"

#include <QtTest>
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
};

QTEST_GUILESS_MAIN(TestStudies)
#include "test_studies.moc"
