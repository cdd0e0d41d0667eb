// Both single-point solvers: convergence on reachable points, honest statuses on unreachable and
// singular ones, bounded work (no hang), and the seed solver's named settings.
#include "ik/NewtonSolver.h"
#include "ik/SecondaryCriterion.h"
#include "ik/AdaptiveGainDescent.h"

#include "TestSupport.h"

#include <QtTest>
#include <numbers>
#include <random>

using namespace variplan;

class TestIkSolvers : public QObject {
    Q_OBJECT
private slots:
    void bothConvergeOnRandomReachablePoints()
    {
        const SerialArm arm = SerialArm::seed000();
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> r(0.1, 1.4), a(-std::numbers::pi, std::numbers::pi);
        const AdaptiveGainDescent seed;
        const NewtonSolver newton;
        IkWorkspace ws;
        for (int i = 0; i < 200; ++i) {
            const double rad = r(rng), ang = a(rng);
            const Point2 target(rad * std::cos(ang), rad * std::sin(ang));
            const IkResult n = newton.solve(arm, target, {arm.initialConfiguration, 0.0}, ws);
            QCOMPARE(statusName(n.status), statusName(IkStatus::Converged));
            QVERIFY(n.error <= 1e-9);
            QVERIFY((forwardKinematics(arm, n.q) - target).norm() <= 1e-9);
            const IkResult s = seed.solve(arm, target, {arm.initialConfiguration, 0.0}, ws);
            QCOMPARE(statusName(s.status), statusName(IkStatus::Converged));
            QVERIFY(s.error <= seed.options().maxError);
            QVERIFY(std::abs((forwardKinematics(arm, s.q) - target).norm() - s.error) < 1e-15);
        }
    }

    void unreachableBeyondReach()
    {
        const SerialArm arm = SerialArm::seed000();
        IkWorkspace ws;
        for (const IkSolver* solver : std::initializer_list<const IkSolver*>{new NewtonSolver, new AdaptiveGainDescent}) {
            const IkResult r = solver->solve(arm, {2.0, 0.0}, {arm.initialConfiguration, 0.0}, ws);
            QCOMPARE(statusName(r.status), statusName(IkStatus::Unreachable));
            // Closest configuration: stretched towards it. The seed crawls near that singular
            // boundary and stops after IkSolver::kUnreachableIterations, ~3 mm short of it.
            const bool seed = solver->name() == "adaptive-gain";
            QVERIFY(r.iterations <= IkSolver::kUnreachableIterations);
            QVERIFY2(std::abs(r.error - 0.5) < (seed ? 5e-3 : 1e-4), qPrintable(QString::number(r.error)));
            QCOMPARE(r.error, (Point2(2.0, 0.0) - forwardKinematics(arm, r.q)).norm());  // to the target, not the boundary
            QVERIFY(forwardKinematics(arm, r.q).x() > (seed ? 1.495 : 1.4999));
            delete solver;
        }
    }

    void anUnreachablePointCostsBoundedWork()
    {
        // The seed's per-point cap (2 x 10^5) spent on a point known to be unreachable made a wholly
        // unreachable 1000-point path take 16 s; the descent towards the boundary is capped instead.
        const SerialArm arm = SerialArm::seed000();
        IkWorkspace ws;
        const AdaptiveGainDescent seed;
        QVERIFY(seed.options().maxIterations > 10 * IkSolver::kUnreachableIterations);
        const IkResult far = seed.solve(arm, {3.0, 3.0}, {arm.initialConfiguration, 0.0}, ws);
        QCOMPARE(statusName(far.status), statusName(IkStatus::Unreachable));
        QCOMPARE(far.iterations, IkSolver::kUnreachableIterations);
        // A reachable point is not capped by it: a tiny K0 runs to the solver's own cap.
        AdaptiveGainOptions slow;
        slow.initialGain = 1e-9;
        slow.maxIterations = 3 * IkSolver::kUnreachableIterations;
        const IkResult near = AdaptiveGainDescent(slow).solve(arm, {0.3, 0.7}, {arm.initialConfiguration, 0.0}, ws);
        QCOMPARE(statusName(near.status), statusName(IkStatus::MaxIterations));
        QCOMPARE(near.iterations, slow.maxIterations);
    }

    void exactlyAtFullExtension()
    {
        const SerialArm arm = SerialArm::seed000();
        IkWorkspace ws;
        const NewtonSolver newton;
        const IkResult r = newton.solve(arm, {0.0, 1.5}, {arm.initialConfiguration, 0.0}, ws);
        QVERIFY(r.iterations <= newton.options().maxIterations + 20);
        QVERIFY2(r.error < 1e-6, qPrintable(QString::number(r.error)));
        QVERIFY(r.status == IkStatus::Converged || r.status == IkStatus::MaxIterations);
        const AdaptiveGainDescent seed;
        const IkResult s = seed.solve(arm, {0.0, 1.5}, {arm.initialConfiguration, 0.0}, ws);
        QVERIFY(s.iterations <= seed.options().maxIterations);
        QVERIFY(s.error < 1e-3);
    }

    void originOfUnequalTwoLinkArm()
    {
        SerialArm two = SerialArm::uniform(2, 0.5);
        two.links[1].length = 0.3;
        two.initialConfiguration = Eigen::Vector2d(0.2, 0.5);
        IkWorkspace ws;
        for (const IkSolver* solver : std::initializer_list<const IkSolver*>{new NewtonSolver, new AdaptiveGainDescent}) {
            const IkResult r = solver->solve(two, {0.0, 0.0}, {two.initialConfiguration, 0.0}, ws);
            QCOMPARE(statusName(r.status), statusName(IkStatus::Unreachable));
            // Folded: |0.5 - 0.3| (the seed within the 2000 iterations an unreachable point gets).
            QVERIFY2(std::abs(r.error - 0.2) < (solver->name() == "adaptive-gain" ? 2e-3 : 1e-4), qPrintable(QString::number(r.error)));
            delete solver;
        }
    }

    void gainUnitsConvertExplicitly()
    {
        QCOMPARE(gainFromMillimetreUnits(1e-5, DescentObjective::Distance), 1e-2);
        QCOMPARE(gainFromMillimetreUnits(1e-5, DescentObjective::SquaredError), 10.0);
        QCOMPARE(gainToMillimetreUnits(1e-2, DescentObjective::Distance), 1e-5);
        // The same physical gain gives the same iterates whichever unit it was quoted in:
        // a step in metres equals the step in millimetres.
        const SerialArm arm = SerialArm::seed000();
        AdaptiveGainOptions o;
        o.initialGain = gainFromMillimetreUnits(1e-5, o.objective);
        const IkResult r = AdaptiveGainDescent(o).solve(arm, {0.49, 0.51}, {arm.initialConfiguration, 0.0},
                                                        *std::make_unique<IkWorkspace>());
        QCOMPARE(statusName(r.status), statusName(IkStatus::Converged));
    }

    void seedSettingsChangeTheIteration()
    {
        const SerialArm arm = SerialArm::seed000();
        IkWorkspace ws;
        const Point2 target(0.3, 0.7);
        AdaptiveGainOptions keep;
        keep.initialGain = gainFromMillimetreUnits(1e-1, keep.objective);  // far too big: overshoots
        AdaptiveGainOptions reject = keep;
        reject.overshootPolicy = OvershootPolicy::Reject;
        const IkResult a = AdaptiveGainDescent(keep).solve(arm, target, {arm.initialConfiguration, 0.0}, ws);
        const IkResult b = AdaptiveGainDescent(reject).solve(arm, target, {arm.initialConfiguration, 0.0}, ws);
        QCOMPARE(statusName(a.status), statusName(IkStatus::Converged));
        QCOMPARE(statusName(b.status), statusName(IkStatus::Converged));
        QVERIFY(a.iterations != b.iterations);
        QVERIFY(a.gain < keep.initialGain);  // K was decremented
        // Carry-over starts from the gain it is given; reset ignores it.
        AdaptiveGainOptions carry;
        carry.gainPolicy = GainPolicy::CarryOver;
        const IkResult c1 = AdaptiveGainDescent(carry).solve(arm, target, {arm.initialConfiguration, 1e-4}, ws);
        const IkResult c2 = AdaptiveGainDescent(AdaptiveGainOptions{}).solve(arm, target, {arm.initialConfiguration, 1e-4}, ws);
        QVERIFY(c1.iterations != c2.iterations);
        // An iteration cap is honoured and reported.
        AdaptiveGainOptions capped;
        capped.initialGain = 1e-9;
        capped.maxIterations = 50;
        const IkResult m = AdaptiveGainDescent(capped).solve(arm, target, {arm.initialConfiguration, 0.0}, ws);
        QCOMPARE(statusName(m.status), statusName(IkStatus::MaxIterations));
        QCOMPARE(m.iterations, 50);
    }

    void newtonSecondaryCriterionKeepsPositionAndLowersG()
    {
        const SerialArm arm = SerialArm::seed000();
        IkWorkspace ws;
        const Point2 target(0.4, 0.6);
        const IkResult plain = NewtonSolver().solve(arm, target, {arm.initialConfiguration, 0.0}, ws);
        for (auto c : {SecondaryCriterion::JointCentre, SecondaryCriterion::Manipulability, SecondaryCriterion::PotentialEnergy}) {
            NewtonSolverOptions o;
            o.criterion = c;
            o.maxIterations = 400;
            const IkResult r = NewtonSolver(o).solve(arm, target, {arm.initialConfiguration, 0.0}, ws);
            QCOMPARE(statusName(r.status), statusName(IkStatus::Converged));
            QVERIFY(r.error <= 1e-9);
            QVERIFY2(criterionValue(c, arm, r.q) < criterionValue(c, arm, plain.q),
                     qPrintable(QString::fromStdString(toString(c))));
        }
    }

    void seedFunctionalCarriesTheSecondaryCriterion()
    {
        // Eq. 3-4 inside the steepest descent: Phi = E + lambda g. With the distance objective E is an
        // exact penalty: the point is met to max_error and g only moves along the self-motion (K only
        // shrinks, so it moves little). With the squared error Phi's minimiser trades accuracy for g:
        // g falls, the point is missed by O(lambda), and the status says so instead of looping.
        const SerialArm arm = SerialArm::seed000();
        IkWorkspace ws;
        const Point2 target(0.3, 0.7);
        const auto g = [&](const IkResult& r) { return criterionValue(SecondaryCriterion::JointCentre, arm, r.q); };
        AdaptiveGainOptions o;
        o.initialGain = 1.0;
        o.overshootPolicy = OvershootPolicy::Reject;
        const IkResult plain = AdaptiveGainDescent(o).solve(arm, target, {arm.initialConfiguration, 0.0}, ws);
        o.criterion = SecondaryCriterion::JointCentre;
        o.criterionWeight = 1.0;
        const IkResult exact = AdaptiveGainDescent(o).solve(arm, target, {arm.initialConfiguration, 0.0}, ws);
        QCOMPARE(statusName(exact.status), statusName(IkStatus::Converged));
        QVERIFY(exact.error <= o.maxError);
        QVERIFY(g(exact) < g(plain));
        o.objective = DescentObjective::SquaredError;
        o.criterionWeight = 0.1;
        const IkResult traded = AdaptiveGainDescent(o).solve(arm, target, {arm.initialConfiguration, 0.0}, ws);
        QCOMPARE(statusName(traded.status), statusName(IkStatus::MaxIterations));  // not within max_error
        QVERIFY(traded.error > 1e-3 && traded.error < 1e-2);
        QVERIFY(g(plain) - g(traded) > 100 * (g(plain) - g(exact)));
        QVERIFY(traded.iterations < o.maxIterations);  // it stalls and stops, it does not run to the cap
        // With no criterion the descent is List 1 exactly: the weight alone changes nothing.
        AdaptiveGainOptions w;
        w.criterionWeight = 0.5;
        const IkResult same = AdaptiveGainDescent(w).solve(arm, target, {arm.initialConfiguration, 0.0}, ws);
        const IkResult base = AdaptiveGainDescent().solve(arm, target, {arm.initialConfiguration, 0.0}, ws);
        QCOMPARE(same.iterations, base.iterations);
        QVERIFY(same.q == base.q);
        AdaptiveGainOptions bad;
        bad.criterionWeight = -1.0;
        try {
            AdaptiveGainDescent s(bad);
            QFAIL("accepted a negative weight");
        } catch (const std::invalid_argument& e) {
            QVERIFY(QString(e.what()).contains("solver.adaptive_gain.criterion_weight"));
        }
    }

    void badOptionsAreRejectedByName()
    {
        AdaptiveGainOptions o;
        o.decrementFactor = 0.5;
        try {
            AdaptiveGainDescent s(o);
            QFAIL("accepted");
        } catch (const std::invalid_argument& e) {
            QVERIFY(QString(e.what()).contains("decrement_factor"));
        }
        NewtonSolverOptions n;
        n.tolerance = -1;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, NewtonSolver{n});
        IkWorkspace ws;
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument,
                                 NewtonSolver().solve(SerialArm::seed000(), {0.5, 0.5}, {Eigen::Vector2d::Zero(), 0.0}, ws));
    }
};

QTEST_GUILESS_MAIN(TestIkSolvers)
#include "test_ik_solvers.moc"
