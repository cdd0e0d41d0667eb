// Seed 001's planning problem: exact derivatives against finite differences for every cost and
// constraint, the trapezoidal initial solution, Ipopt's reference solve obeying the discrete
// dynamics and the limits, infeasible problems reported honestly, bad settings rejected by name.
#include "dynamics/PlanarPkmDynamics.h"
#include "planning/AugmentedLagrangian.h"
#include "planning/Continuation.h"
#include "planning/InjectedFault.h"
#include "planning/IpoptSolver.h"
#include "planning/NonFiniteEvaluation.h"
#include "planning/TimeEnergyProblem.h"
#include "studies/Seed001Table2.h"

#include "BuiltInProblems.h"
#include "PlanningTestSupport.h"
#include "robots/PlanarPkmCase.h"

#include <QtTest>
#include <cstring>

using namespace variplan;
Q_DECLARE_METATYPE(variplan::TimeEnergyWeights::SingularityForm)

namespace {
TimeEnergySettings everyConstraint()
{
    TimeEnergySettings s;
    s.intervals = 8;
    s.passages = {{Eigen::Vector2d(0.0, -1.4), 1e-3, -1}, {Eigen::Vector2d(0.4, -1.1), 2e-3, 5}};
    s.maxSpeed = 0.5;
    s.maxAcceleration = 3.0;
    s.weights.delta = 1e-3;
    s.weights.U = (Eigen::Matrix2d() << 2e-4, 5e-5, 5e-5, 1e-4).finished();
    return s;
}
}  // namespace

class TestPlanning : public QObject {
    Q_OBJECT
private slots:
    void derivativesMatchFiniteDifferences_data()
    {
        using Form = TimeEnergyWeights::SingularityForm;
        QTest::addColumn<bool>("actuator");
        QTest::addColumn<bool>("friction");
        QTest::addColumn<double>("delta");
        QTest::addColumn<Form>("form");
        QTest::addColumn<bool>("paperType2");
        QTest::newRow("rigid") << false << false << 1e-3 << Form::Integrated << false;
        QTest::newRow("actuators+friction") << true << true << 1e-3 << Form::Integrated << false;
        // delta large enough that its terms dominate: the integrated form's q-h coupling is checked.
        QTest::newRow("delta integrated (eq. 83-84)") << false << false << 0.5 << Form::Integrated << false;
        QTest::newRow("delta per sample") << false << false << 0.5 << Form::PerSample << false;
        QTest::newRow("paper's type-2 row (eq. 112)") << false << false << 1e-3 << Form::Integrated << true;
    }
    void derivativesMatchFiniteDifferences()
    {
        QFETCH(bool, actuator);
        QFETCH(bool, friction);
        QFETCH(double, delta);
        QFETCH(TimeEnergyWeights::SingularityForm, form);
        QFETCH(bool, paperType2);
        PlanarPkm pkm = PlanarPkm::seed001();
        pkm.actuator.enabled = actuator;
        pkm.friction.enabled = friction;
        pkm.friction.smoothing = 0.05;  // keep tanh well resolved by the finite differences
        TimeEnergySettings settings = everyConstraint();
        settings.weights.delta = delta;
        settings.weights.deltaForm = form;
        if (paperType2) settings.type2Condition = Type2Condition::LegVertical;
        const PlanarPkmTimeEnergyProblem problem(pkm, settings);
        Eigen::VectorXd z = problem.initialPoint();
        z += 0.01 * Eigen::VectorXd::LinSpaced(z.size(), -1.0, 1.0);  // off the symmetric initial path
        const QString failure = derivativeCheckFailure(problem, z);
        QVERIFY2(failure.isEmpty(), qPrintable(failure));
    }

    void thePapersTypeTwoConditionIsMetOnlyAtTheSamples()
    {
        // Eq. 112 as the paper states it: ((|x| + r - R) / L)^2 >= margin^2, zero with a leg vertical.
        const PlanarPkm pkm = PlanarPkm::seed001();
        const double vertical = pkm.baseHalfWidth - pkm.platformHalfWidth;
        QVERIFY(singularityMargins(pkm, {vertical, -1.2}).paperType2 < 1e-15);
        QVERIFY(singularityMargins(pkm, {-vertical, -1.2}).paperType2 < 1e-15);
        // ... where the machine is not singular at all: the leg's Jinv row is (0, 1), det != 0.
        QVERIFY(singularityMargins(pkm, {vertical, -1.2}).type2 > 0.3);
        QVERIFY(std::abs(planarPkmInverseJacobian(pkm, {vertical, -1.2})(0, 0)) < 1e-15);
        // Planned with it, every sample keeps the margin, yet the line's motion from x = -0.7 to 0.7
        // must pass both vertical-leg positions: it does so between two samples.
        TimeEnergySettings s;
        s.type2Condition = Type2Condition::LegVertical;
        const PlanarPkmTimeEnergyProblem problem(pkm, s);
        const PlanResult r = solveWithIpopt(problem);
        QVERIFY2(r.status == PlanStatus::Optimal, r.message.c_str());
        int straddles = 0;
        const auto samples = problem.samples(r.z);
        for (std::size_t k = 0; k < samples.size(); ++k) {
            QVERIFY(singularityMargins(pkm, Point2(samples[k].p[0], samples[k].p[1])).paperType2 >= s.type2Margin - 1e-6);
            if (k + 1 < samples.size() && (std::abs(samples[k].p[0]) - vertical) * (std::abs(samples[k + 1].p[0]) - vertical) < 0) ++straddles;
        }
        QCOMPARE(straddles, 2);
        QCOMPARE(QString::fromStdString(toString(type2ConditionFromString("leg-vertical"))), QString("leg-vertical"));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, type2ConditionFromString("upright"));
    }

    void singularityCostIsIntegratedOverTime()
    {
        // The paper's form (eq. 83-84): delta sum_k h_k varpi(q_k); the other: delta sum_k varpi(q_k).
        TimeEnergySettings s;
        s.intervals = 6;
        s.weights.delta = 0.7;
        const PlanarPkmTimeEnergyProblem integrated(PlanarPkm::seed001(), s);
        s.weights.deltaForm = TimeEnergyWeights::SingularityForm::PerSample;
        const PlanarPkmTimeEnergyProblem perSample(PlanarPkm::seed001(), s);
        s.weights.delta = 0.0;
        const PlanarPkmTimeEnergyProblem none(PlanarPkm::seed001(), s);
        const Eigen::VectorXd z = integrated.initialPoint();
        double timeIntegral = 0.0, sampleSum = 0.0;
        for (int k = 0; k <= 6; ++k) {
            const double varpi = integrated.robot().singularityCost(z.segment(integrated.p(k), 2), nullptr);
            sampleSum += varpi;
            if (k < 6) timeIntegral += z[integrated.h(k)] * varpi;
        }
        QVERIFY(std::abs(integrated.objective(z) - none.objective(z) - 0.7 * timeIntegral) < 1e-12 * integrated.objective(z));
        QVERIFY(std::abs(perSample.objective(z) - none.objective(z) - 0.7 * sampleSum) < 1e-12 * perSample.objective(z));
        QCOMPARE(QString::fromStdString(toString(TimeEnergyWeights{}.deltaForm)), QString("integrated"));  // the default
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, singularityFormFromString("sometimes"));
    }

    void trapezoidalInitialSolution()
    {
        TimeEnergySettings s;
        s.intervals = 40;
        const PlanarPkmTimeEnergyProblem problem(PlanarPkm::seed001(), s);
        const auto samples = problem.samples(problem.initialPoint());
        QCOMPARE(samples.size(), std::size_t(41));
        QVERIFY((samples.front().p - s.start).norm() < 1e-12);
        QVERIFY((samples.back().p - s.target).norm() < 1e-9);
        QVERIFY(samples.front().w.norm() == 0.0 && samples.back().w.norm() == 0.0);
        double vmax = 0.0;
        for (const auto& smp : samples) vmax = std::max(vmax, smp.w.norm());
        QVERIFY(std::abs(vmax - 0.2) < 1e-9);  // cruises at the profile's speed
        // Travel time of the profile: length / v + v / a.
        const double length = (s.target - s.start).norm();
        QVERIFY(std::abs(problem.travelTime(problem.initialPoint()) - (length / 0.2 + 0.2 / 2.0)) < 1e-9);
    }

    void ipoptSolvesTheSeedLine()
    {
        TimeEnergySettings s;
        s.intervals = 20;
        const PlanarPkmTimeEnergyProblem problem(PlanarPkm::seed001(), s);
        const PlanResult r = solveWithIpopt(problem);
        QVERIFY2(r.status == PlanStatus::Optimal, r.message.c_str());
        QVERIFY(r.equalityViolation <= 1e-6);
        QVERIFY(r.inequalityViolation <= 1e-6);
        QVERIFY(r.objective < problem.objective(problem.initialPoint()));
        // The solution obeys the discrete model: states from the recursion, forces from the dynamics.
        const auto smp = problem.samples(r.z);
        for (std::size_t k = 0; k + 1 < smp.size(); ++k) {
            const double h = smp[k].h;
            QVERIFY(h >= s.hMin - 1e-9 && h <= s.hMax + 1e-9);
            QVERIFY((smp[k + 1].p - (smp[k].p + h * smp[k].w + 0.5 * h * h * smp[k].v)).norm() < 1e-6);
            QVERIFY((smp[k + 1].w - (smp[k].w + h * smp[k].v)).norm() < 1e-6);
            QVERIFY((smp[k].tau - planarPkmActuatorForces(problem.pkm(), smp[k].p, smp[k].w, smp[k].v)).norm() < 1e-9);
            QVERIFY((smp[k].tau.array() <= problem.pkm().forceMax.array() + 1e-6).all());
            QVERIFY((smp[k].tau.array() >= problem.pkm().forceMin.array() - 1e-6).all());
        }
        QVERIFY((smp.back().p - s.target).norm() < 1e-6);
    }

    void passagePointsAreMet()
    {
        TimeEnergySettings s;
        s.intervals = 24;
        s.passages = {{Eigen::Vector2d(0.0, -1.4), 1e-3, -1}, {Eigen::Vector2d(0.4, -1.1), 1e-3, -1}, {Eigen::Vector2d(0.5, -1.0), 1e-3, -1}};
        const PlanarPkmTimeEnergyProblem problem(PlanarPkm::seed001(), s);
        const PlanResult r = solveWithIpopt(problem);
        QVERIFY2(r.status == PlanStatus::Optimal, r.message.c_str());
        for (std::size_t j = 0; j < s.passages.size(); ++j) {
            const int k = problem.passageSamples()[j];
            QVERIFY(k > 0 && k < s.intervals);
            QVERIFY((r.z.segment<2>(problem.p(k)) - s.passages[j].position).norm() <= 1e-3 + 1e-7);
        }
        QVERIFY(problem.passageSamples()[0] < problem.passageSamples()[1]);
    }

    void infeasibleProblemsEndWithAStatus()
    {
        PlanarPkm weak = PlanarPkm::seed001();
        weak.forceMin = {-50, -50};  // below the gravity load (~200-300 N per slider)
        weak.forceMax = {50, 50};
        TimeEnergySettings s;
        s.intervals = 10;
        const PlanarPkmTimeEnergyProblem problem(weak, s);
        IpoptOptions o;
        o.maxIterations = 300;
        const PlanResult r = solveWithIpopt(problem, o);
        QVERIFY(r.status != PlanStatus::Optimal && r.status != PlanStatus::Acceptable);
        QVERIFY(r.z.allFinite());
        QVERIFY(!r.message.empty());
        // h bounds that cannot fit the path in the time limit.
        TimeEnergySettings tight;
        tight.intervals = 10;
        tight.hMax = 0.01;  // 10 x 10 ms for a 1.6 m path
        const PlanResult r2 = solveWithIpopt(PlanarPkmTimeEnergyProblem(PlanarPkm::seed001(), tight), o);
        QVERIFY(r2.status != PlanStatus::Optimal);
        QVERIFY(r2.equalityViolation > 1e-3 || r2.inequalityViolation > 1e-3);
        // The augmented Lagrangian says so too, in bounded time and without NaNs.
        for (const PlanarPkmTimeEnergyProblem& p : {PlanarPkmTimeEnergyProblem(weak, tight), PlanarPkmTimeEnergyProblem(PlanarPkm::seed001(), tight)}) {
            const PlanResult al = solveWithAugmentedLagrangian(p);
            QCOMPARE(toString(al.status), std::string("infeasible"));
            QVERIFY(al.z.allFinite());
            QVERIFY(al.equalityViolation > 1e-3);
        }
    }

    void seed001StudyHelpers()
    {
        PlanarPkmPlanningCase c = seed001Case("seed001-line");
        c.settings.intervals = 10;
        const InitialSolutionCheck init = checkInitialSolution(c);
        QVERIFY(init.travelTime > 7.0 && init.travelTime < 8.5);  // 1.6 m at 0.2 m/s + ramps
        QVERIFY(init.maxForce[0] > 100.0 && init.maxForce[1] > 100.0);  // at least half the weight
        const PlanSummary ref = summarisePlan(c, true);
        QCOMPARE(toString(ref.status), std::string("optimal"));
        const PlanSummary limited = summarisePlan(c, false, 4, 7);  // the paper's NPrimal / NDual
        QVERIFY(limited.inner <= 4 * 7 && limited.outer <= 7);
        QVERIFY(limited.objective >= ref.objective * 0.99);
        PlanarPkmPlanningCase passage = seed001Case("seed001-passage");
        passage.settings.intervals = 24;  // with 12 the automatic sample choice leaves Ipopt locally infeasible
        const PlanarPkmTimeEnergyProblem problem(passage.pkm, passage.settings);
        const PlanResult r = solveWithIpopt(problem);
        QVERIFY2(r.status == PlanStatus::Optimal && passagePrecision(passage, r.z) <= 1e-3 * (1 + 1e-6),
                 qPrintable(QString("%1 %2").arg(QString::fromStdString(toString(r.status))).arg(passagePrecision(passage, r.z))));
        QVERIFY_THROWS_EXCEPTION(std::invalid_argument, seed001Case("seed001-spiral"));
    }

    void theHessianAfterAnEvaluationThereIsTheHessianAlone()
    {
        // The Hessian takes tau and the Jacobians of the evaluation at the same point (computed once):
        // bit for bit what it computes itself, for every robot; never another problem's or point's
        // (a study's problems differ in a mass only and start from the same point).
        for (const char* name : {"pkm-line", "arm-circle", "hexapod-lift-and-turn", "five-bar-pick"}) {
            const auto problem = builtInProblem(name, 6);
            const Eigen::VectorXd z = problem->initialPoint() * (1.0 + 1e-3);
            Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(problem->constraintCount(), -1.0, 2.0);
            Eigen::VectorXd alone, after, g, c, jac, values;
            double f = 0.0;
            problem->evaluate(z, values);  // no derivatives: nothing to reuse
            problem->hessianValues(z, 0.7, lambda, alone);
            problem->evaluateWithDerivatives(z, f, g, c, jac);
            problem->hessianValues(z, 0.7, lambda, after);
            QVERIFY2(alone.size() == after.size() && std::memcmp(alone.data(), after.data(), sizeof(double) * alone.size()) == 0, name);
            // Another point, and another problem at the same point, are their own.
            Eigen::VectorXd moved = z;
            moved[0] += 1e-6;
            problem->evaluateWithDerivatives(z, f, g, c, jac);
            Eigen::VectorXd atMoved, movedAlone;
            problem->hessianValues(moved, 0.7, lambda, atMoved);
            problem->evaluate(moved, values);
            problem->hessianValues(moved, 0.7, lambda, movedAlone);
            QVERIFY2(std::memcmp(atMoved.data(), movedAlone.data(), sizeof(double) * atMoved.size()) == 0, name);
            const auto heavier = builtInProblem(name, 6, {{"ee-mass", "3.5"}});
            heavier->evaluate(z, values);
            Eigen::VectorXd own;
            heavier->hessianValues(z, 0.7, lambda, own);
            problem->evaluateWithDerivatives(z, f, g, c, jac);
            Eigen::VectorXd afterOther;
            heavier->hessianValues(z, 0.7, lambda, afterOther);
            QVERIFY2(std::memcmp(own.data(), afterOther.data(), sizeof(double) * own.size()) == 0, name);
            QVERIFY2(own != alone, name);  // (the other mass shows in the forces: the check can tell them apart)
        }
    }

    void frictionAtItsDefaultSmoothingPlansWithBothSolvers()
    {
        // Regression: friction and the actuator on, the default 1e-3 m/s smoothing (the hexapod's
        // case in test_hexapod_planning; the PKM's closed form never had the nested tanh).
        PlanarPkm pkm = PlanarPkm::seed001();
        pkm.friction.enabled = pkm.actuator.enabled = true;
        TimeEnergySettings s;
        s.intervals = 10;
        const PlanarPkmTimeEnergyProblem problem(pkm, s);
        Eigen::VectorXd h;
        problem.hessianValues(problem.initialPoint(), 1.0, Eigen::VectorXd::Ones(problem.constraintCount()), h);
        QVERIFY(h.allFinite());
        const PlanResult ip = solveWithIpopt(problem);
        QVERIFY2(ip.usable(), ip.message.c_str());
        const PlanResult al = solveTimeEnergy(problem);
        QVERIFY2(al.usable(), al.message.c_str());
        // Coulomb friction makes the cost non-convex: the two reach different local optima (measured:
        // AL 5.6009, Ipopt 5.7810); the AL's must be no worse than 1 % above Ipopt's.
        QVERIFY2(al.objective <= 1.01 * ip.objective, qPrintable(QString("AL %1, Ipopt %2").arg(al.objective).arg(ip.objective)));
    }

    void aNonFiniteEvaluationNamesItsStageInsideTheBoundsOnly()
    {
        // Inside the variable bounds the model must be finite: the problem throws, naming the stage,
        // the quantity, the robot and the state; both solvers end with that message.
        TimeEnergySettings s;
        s.intervals = 10;
        const PlanarPkmTimeEnergyProblem clean(PlanarPkm::seed001(), s);
        const auto poisoned = withNanHessianAtStage(clean, 4);
        Eigen::VectorXd h;
        try {
            poisoned->hessianValues(poisoned->initialPoint(), 1.0, Eigen::VectorXd::Ones(poisoned->constraintCount()), h);
            QFAIL("the NaN went through");
        } catch (const NonFiniteEvaluation& e) {
            QCOMPARE(e.stage(), 4);
            QCOMPARE(QString::fromStdString(e.quantity()), QString("force Hessian"));
            QVERIFY2(QString(e.what()).startsWith("non-finite force Hessian at stage 4 of 10 of the planar PKM 'seed001-pkm': q = ("), e.what());
        }
        for (const PlanResult& r : {solveWithIpopt(*poisoned), solveWithAugmentedLagrangian(*poisoned)}) {
            QVERIFY(r.status == PlanStatus::Failed);
            QVERIFY2(QString::fromStdString(r.message).contains("force Hessian at stage 4 of 10"), r.message.c_str());
        }
        // Outside them it may not be (beyond the box the legs cannot reach their rails): the value
        // comes back non-finite for the solver's line search to reject, and nothing throws.
        Eigen::VectorXd z = clean.initialPoint(), g;
        z[clean.p(5)] = 2.5;  // x far past the workspace's 0.8 m: |dx| > L
        QVERIFY(!std::isfinite(clean.evaluate(z, g)) || !g.allFinite());
    }

    void badSettingsAreRejectedByName_data()
    {
        QTest::addColumn<int>("which");
        QTest::addColumn<QString>("expected");
        QTest::newRow("negative U") << 0 << "weights.U";
        QTest::newRow("negative iota") << 1 << "weights.iota";
        QTest::newRow("target outside") << 2 << "target";
        QTest::newRow("passage outside") << 3 << "passages[0]";
        QTest::newRow("h bounds") << 4 << "h_min";
        QTest::newRow("mass") << 5 << "end_effector_mass";
    }
    void badSettingsAreRejectedByName()
    {
        QFETCH(int, which);
        QFETCH(QString, expected);
        PlanarPkm pkm = PlanarPkm::seed001();
        TimeEnergySettings s;
        switch (which) {
        case 0: s.weights.U(0, 0) = -1; break;
        case 1: s.weights.iota = -0.5; break;
        case 2: s.target = Eigen::Vector2d(0.0, -3.0); break;
        case 3: s.passages = {{Eigen::Vector2d(2.0, -1.0), 1e-3, -1}}; break;
        case 4: s.hMin = 0.0; break;
        case 5: pkm.endEffectorMass = -20; break;
        }
        try {
            PlanarPkmTimeEnergyProblem problem(pkm, s);
            QFAIL("accepted");
        } catch (const std::invalid_argument& e) {
            QVERIFY2(QString(e.what()).contains(expected), e.what());
        }
    }
};

QTEST_GUILESS_MAIN(TestPlanning)
#include "test_planning.moc"
