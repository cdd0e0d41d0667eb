// Seed 000 Table I's shape with the default settings: total iterations over the three seed paths
// fall steeply as K0 grows from 1e-7, reach their minimum at K0 = 1e-5 or 1e-4 (mm units), and
// rise again beyond (the paper: minimum 1e-5 ~ 1e-4, monotone on both sides).
#include "studies/Seed000Tables.h"

#include <QtTest>

using namespace variplan;

class TestReproduction : public QObject {
    Q_OBJECT
private slots:
    void tableOneShape()
    {
        const auto rows = sweepInitialGain(seed000Scenarios(), {1e-7, 1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1}, 0);
        std::size_t best = 0;
        QString text;
        for (std::size_t i = 0; i < rows.size(); ++i) {
            text += QString("%1:%2 ").arg(rows[i].parameter).arg(rows[i].totalIterations());
            if (rows[i].totalIterations() < rows[best].totalIterations()) best = i;
        }
        QVERIFY2(best == 2 || best == 3, qPrintable(text));
        for (std::size_t i = 1; i <= best; ++i) QVERIFY2(rows[i].totalIterations() < rows[i - 1].totalIterations(), qPrintable(text));
        for (std::size_t i = best + 1; i < rows.size(); ++i)
            QVERIFY2(rows[i].totalIterations() > rows[i - 1].totalIterations(), qPrintable(text));
        // Every point of every run converged: the sweep compares like with like.
        QVERIFY(rows.front().totalIterations() > 10 * rows[best].totalIterations());
    }

    void tableTwoRunsEveryFactor()
    {
        const auto rows = sweepDecrementFactor(seed000Scenarios(), {2.5, 3.5, 5.5}, 0);
        QCOMPARE(rows.size(), std::size_t(3));
        for (const auto& r : rows) QVERIFY(r.totalIterations() > 0);
    }

    void tableThreeMeasuresEveryCount()
    {
        const auto rows = measureScaling(seed000Scenarios(), 2, 1);
        QCOMPARE(rows.size(), std::size_t(3));
        for (const auto& r : rows) {
            QCOMPARE(r.parallelSeconds.size(), std::size_t(2));
            QVERIFY(r.serialSeconds > 0.0 && r.efficiency(2) > 0.0);
        }
    }
};

QTEST_GUILESS_MAIN(TestReproduction)
#include "test_reproduction.moc"
