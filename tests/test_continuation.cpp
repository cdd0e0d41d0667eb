// Continuation in N (planning/Continuation): the prolongation keeps the trajectory exactly and no
// piece below h_min, the levels, and a continued solve that still matches Ipopt, or starts its
// finest level cold in the fixed-time regime and says so.
#include "common/CancelToken.h"
#include "planning/Continuation.h"
#include "planning/IpoptSolver.h"
#include "planning/PlanProgress.h"
#include "planning/Seed001Scenarios.h"

#include <QtTest>

using namespace variplan;

class TestContinuation : public QObject {
    Q_OBJECT
private slots:
    void levelsDivideByThree()
    {
        QCOMPARE(continuationLevels(100, 10), (std::vector<int>{100, 34, 12}));
        QCOMPARE(continuationLevels(30, 10), (std::vector<int>{30, 10}));
        QCOMPARE(continuationLevels(20, 10), (std::vector<int>{20}));
        QCOMPARE(continuationLevels(300, 0), (std::vector<int>{300}));
    }

    void prolongationKeepsTheTrajectory()
    {
        TimeEnergySettings s;
        s.intervals = 7;
        const PlanarPkmTimeEnergyProblem coarse(PlanarPkm::seed001(), s);
        Eigen::VectorXd u = coarse.initialControls();
        u[3 * 2 + 2] = s.hMin;  // one interval held at h_min: it must stay whole
        const Eigen::VectorXd fine = prolongControls(u, 2, 20, s.hMin, s.hMax);
        QCOMPARE(fine.size(), Eigen::Index(3 * 20));
        s.intervals = 20;
        const PlanarPkmTimeEnergyProblem fineProblem(PlanarPkm::seed001(), s);
        Eigen::VectorXd zc, zf;
        coarse.expand(u, zc);
        fineProblem.expand(fine, zf);
        // Same end state, same total time, every piece >= h_min, the h_min interval uncut.
        QVERIFY((zc.segment(coarse.p(7), 4) - zf.segment(fineProblem.p(20), 4)).cwiseAbs().maxCoeff() < 1e-12);
        QVERIFY(std::abs(coarse.travelTime(zc) - fineProblem.travelTime(zf)) < 1e-12);
        int atMin = 0;
        for (int k = 0; k < 20; ++k) {
            QVERIFY(fine[3 * k + 2] >= s.hMin);
            if (fine[3 * k + 2] == s.hMin) ++atMin;
        }
        QCOMPARE(atMin, 1);
        // Every coarse sample is a fine sample: walk the pieces and compare the states there.
        int at = 0;
        for (int k = 0; k < 7; ++k) {
            QVERIFY((zc.segment(coarse.p(k), 4) - zf.segment(fineProblem.p(at), 4)).cwiseAbs().maxCoeff() < 1e-12);
            double h = 0.0;
            while (h < u[3 * k + 2] - 1e-15) h += fine[3 * at++ + 2];
        }
        // No cut exists when every piece would fall below h_min.
        QCOMPARE(prolongControls(u, 2, 7 * 1000, s.hMin, s.hMax).size(), Eigen::Index(0));
    }

    void aPinnedSampleLandsOnItsFineSample()
    {
        TimeEnergySettings s;
        s.intervals = 7;
        const PlanarPkmTimeEnergyProblem coarse(PlanarPkm::seed001(), s);
        const Eigen::VectorXd u = coarse.initialControls();
        // Unpinned, coarse sample 3 lands wherever the longest-piece rule puts it; pinned to fine
        // sample 12, the first 3 intervals get exactly 12 pieces and the other 4 the remaining 8.
        const std::vector<int> free = prolongationPieces(u, 2, 20, s.hMin, s.hMax);
        QVERIFY(free[0] + free[1] + free[2] != 12);
        const std::vector<int> pieces = prolongationPieces(u, 2, 20, s.hMin, s.hMax, {{3, 12}});
        QCOMPARE(static_cast<int>(pieces.size()), 7);
        QCOMPARE(pieces[0] + pieces[1] + pieces[2], 12);
        QCOMPARE(pieces[3] + pieces[4] + pieces[5] + pieces[6], 8);
        QCOMPARE(prolongControls(u, 2, 20, s.hMin, s.hMax, {{3, 12}}), cutIntervals(u, 2, pieces));
        // Impossible pins: fewer fine pieces than coarse intervals before it, or out of order.
        QVERIFY(prolongationPieces(u, 2, 20, s.hMin, s.hMax, {{3, 2}}).empty());
        QVERIFY(prolongationPieces(u, 2, 20, s.hMin, s.hMax, {{4, 12}, {3, 13}}).empty());
        QVERIFY(!prolongationPieces(u, 2, 20, s.hMin, s.hMax, {{3, 12}, {3, 12}}).empty());  // the same pin twice
    }

    void multipliersAreProlongedRowByRow()
    {
        PlanarPkmPlanningCase c = seed001Case("seed001-passage");
        c.settings.intervals = 10;
        const PlanarPkmTimeEnergyProblem coarse(c.pkm, c.settings);
        const PlanResult r = solveWithAugmentedLagrangian(coarse);
        QVERIFY2(r.status == PlanStatus::Optimal || r.status == PlanStatus::Acceptable, r.message.c_str());
        c.settings.intervals = 30;
        const PlanarPkmTimeEnergyProblem fine(c.pkm, c.settings);
        const std::vector<int> pieces = prolongationPieces(coarse.controlsOf(r.z), 2, 30, c.settings.hMin, c.settings.hMax,
                                                           {{coarse.passageSamples()[0], fine.passageSamples()[0]}});
        QVERIFY(!pieces.empty());
        Eigen::VectorXd rows, bounds;
        prolongMultipliers(coarse, fine, pieces, r, rows, bounds);
        QCOMPARE(rows.size(), Eigen::Index(fine.constraintCount()));
        QCOMPARE(bounds.size(), Eigen::Index(fine.variableCount()));
        const Eigen::VectorXd& y = r.constraintMultipliers;
        QVERIFY(y.cwiseAbs().maxCoeff() > 0.0);
        // The passage row's multiplier (a one-off row) carries over as it is; the forces of a cut
        // interval share their coarse multiplier over the pieces, so the sum per interval stays.
        QCOMPARE(rows[fine.passageRow(0)], y[coarse.passageRow(0)]);
        int at = 0;
        for (int k = 0; k < 10; ++k) {
            Eigen::Vector2d sum = Eigen::Vector2d::Zero();
            for (int j = 0; j < pieces[static_cast<std::size_t>(k)]; ++j, ++at) sum += rows.segment(fine.forceRow(at), 2);
            QVERIFY((sum - y.segment(coarse.forceRow(k), 2)).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + y.cwiseAbs().maxCoeff()));
        }
        QCOMPARE(at, 30);
        QCOMPARE(rows.segment(fine.targetRow(), 4), y.segment(coarse.targetRow(), 4));
        // A solve of the passage case continued from N = 10 carries them: it says so and is optimal.
        AugmentedLagrangianOptions o;
        o.innerSolver = AugmentedLagrangianOptions::InnerSolver::Stagewise;  // the continuation is the DDP's
        o.continuationIntervals = 10;
        const PlanResult continued = solveTimeEnergy(fine, o);
        QVERIFY2(continued.status == PlanStatus::Optimal || continued.status == PlanStatus::Acceptable, continued.message.c_str());
        QVERIFY2(continued.method.find("10 -> 30 (warm)") != std::string::npos, continued.method.c_str());
    }

    void continuedSolveMatchesIpopt()
    {
        PlanarPkmPlanningCase c = seed001Case("seed001-line");
        c.settings.intervals = 30;
        const PlanarPkmTimeEnergyProblem p(c.pkm, c.settings);
        AugmentedLagrangianOptions o;
        o.innerSolver = AugmentedLagrangianOptions::InnerSolver::Stagewise;  // the continuation is the DDP's
        o.continuationIntervals = 10;
        const PlanResult r = solveTimeEnergy(p, o);
        QVERIFY2(r.status == PlanStatus::Optimal || r.status == PlanStatus::Acceptable, r.message.c_str());
        QVERIFY2(r.method.find("10 -> 30 (warm)") != std::string::npos, r.method.c_str());
        QVERIFY(r.equalityViolation <= 1e-6 && r.inequalityViolation <= 1e-6);
        const PlanResult ref = solveWithIpopt(p);
        QVERIFY2(std::abs(r.objective - ref.objective) < 0.01 * ref.objective,
                 qPrintable(QString("%1 vs %2").arg(r.objective).arg(ref.objective)));
        QCOMPARE(solveTimeEnergy(p, o).z, r.z);  // repeatable
    }

    void progressFollowsEveryLevelAsOneSolve()
    {
        // The window's convergence plot and status bar see the coarse levels too: marked by their N,
        // without iterates (of another size), inner iterations counting on from level to level.
        PlanarPkmPlanningCase c = seed001Case("seed001-line");
        c.settings.intervals = 30;
        const PlanarPkmTimeEnergyProblem p(c.pkm, c.settings);
        AugmentedLagrangianOptions o;
        o.innerSolver = AugmentedLagrangianOptions::InnerSolver::Stagewise;  // the continuation is the DDP's
        std::vector<PlanProgress> seen;
        std::vector<Eigen::Index> sizes;
        o.progress = [&](const PlanProgress& r) {
            seen.push_back(r);
            sizes.push_back(r.iterate ? r.iterate->size() : -1);
        };
        const PlanResult r = solveTimeEnergy(p, o);
        QVERIFY2(r.method.find("10 -> 30 (warm)") != std::string::npos, r.method.c_str());
        int coarse = 0, fine = 0;
        for (std::size_t i = 0; i < seen.size(); ++i) {
            if (i > 0) {
                QVERIFY(seen[i].inner >= seen[i - 1].inner);
                QVERIFY(seen[i].seconds >= seen[i - 1].seconds);
                QVERIFY2(!(seen[i - 1].coarseIntervals == 0 && seen[i].coarseIntervals != 0), "a coarse level after the finest");
            }
            if (seen[i].coarseIntervals != 0) {
                QCOMPARE(seen[i].coarseIntervals, 10);
                QCOMPARE(sizes[i], Eigen::Index(-1));
                ++coarse;
            } else {
                QCOMPARE(sizes[i], Eigen::Index(p.variableCount()));
                ++fine;
            }
        }
        QVERIFY(coarse > 0 && fine > 0);
        QVERIFY(seen.back().inner <= r.innerIterations);  // the result counts every level too
    }

    void cancelledInACoarseLevelItGivesThatLevelsIterateProlonged()
    {
        // Cancelled while its N = 10 level runs, the N = 30 solve ends with that level's last iterate
        // prolonged to N = 30 (it gave the kinematic start, which the window then drew as the
        // "partial: last iterate"), the same trajectory as the level's (prolongation keeps it).
        PlanarPkmPlanningCase c = seed001Case("seed001-line");
        c.settings.intervals = 30;
        const PlanarPkmTimeEnergyProblem p(c.pkm, c.settings);
        CancelToken cancel;
        AugmentedLagrangianOptions o;
        o.innerSolver = AugmentedLagrangianOptions::InnerSolver::Stagewise;  // the continuation is the DDP's
        o.cancel = &cancel;
        int reports = 0;
        o.progress = [&](const PlanProgress& r) {
            if (r.coarseIntervals == 10 && ++reports == 3) cancel.cancel();
        };
        const PlanResult r = solveTimeEnergy(p, o);
        QVERIFY2(r.status == PlanStatus::Cancelled, r.message.c_str());
        QVERIFY2(r.message.find("cancelled during the continuation at N = 10 (its last iterate, prolonged to N = 30)") != std::string::npos,
                 r.message.c_str());
        QCOMPARE(r.z.size(), Eigen::Index(p.variableCount()));
        QVERIFY(r.z.allFinite());
        QVERIFY(r.z != p.initialPoint());
        QCOMPARE(r.objective, p.objective(r.z));  // of what it returns, not of the coarse level
        QVERIFY(r.innerIterations > 0);
        // Moved from the start towards the plan: its travel time is the level's, not the start's.
        QVERIFY(std::abs(p.travelTime(r.z) - p.travelTime(p.initialPoint())) > 1e-6);
    }

    void fixedTimeRegimeStartsCold()
    {
        PlanarPkmPlanningCase c = seed001Case("seed001-line");
        c.settings.intervals = 30;
        c.settings.hMin = 0.05;  // 30 h_min = 1.5 s > the optimal T ~1.12 s; 10 h_min = 0.5 s is not
        const PlanarPkmTimeEnergyProblem p(c.pkm, c.settings);
        AugmentedLagrangianOptions o;
        o.innerSolver = AugmentedLagrangianOptions::InnerSolver::Stagewise;  // the continuation is the DDP's
        o.continuationIntervals = 10;
        const PlanResult r = solveTimeEnergy(p, o);
        QVERIFY2(r.method.find("10 -> (T < N h_min: cold) 30 (cold)") != std::string::npos, r.method.c_str());
        QVERIFY(r.status == PlanStatus::Optimal || r.status == PlanStatus::Acceptable);
        QVERIFY(std::abs(p.travelTime(r.z) - 30 * c.settings.hMin) < 1e-6);
    }

    void aCoarseLevelThatFailsEndsTheContinuation()
    {
        // seed001-passage at N = 100: its N = 12 level pins three passages to the samples of a
        // 12-interval path, which no trajectory meets (Ipopt says so too). The levels after it would
        // start cold and lead the finest into worse local optima, so the finest level is solved cold,
        // exactly as without continuation.
        PlanarPkmPlanningCase c = seed001Case("seed001-passage");
        c.settings.intervals = 100;
        const PlanarPkmTimeEnergyProblem p(c.pkm, c.settings);
        AugmentedLagrangianOptions o;  // continuation down to 10 intervals: the default (of the DDP's inner loop)
        o.innerSolver = AugmentedLagrangianOptions::InnerSolver::Stagewise;
        QCOMPARE(o.continuationIntervals, 10);
        const PlanResult r = solveTimeEnergy(p, o);
        QVERIFY2(r.method.find("12 -> (not solved: cold) 100 (cold)") != std::string::npos, r.method.c_str());
        QVERIFY2(r.status == PlanStatus::Optimal || r.status == PlanStatus::Acceptable, r.message.c_str());
        o.continuationIntervals = 0;
        const PlanResult cold = solveTimeEnergy(p, o);
        QCOMPARE(r.z, cold.z);
        QVERIFY(r.innerIterations > cold.innerIterations);  // the coarse level's work is counted
    }
};

QTEST_GUILESS_MAIN(TestContinuation)
#include "test_continuation.moc"
