// What session 31 (2026-12-25) mended from the new users' list, as a user meets it: a machine typed
// invalid is still drawn as the last valid one, and its canvas now says so; after a Compare the
// reference lines (h bounds, force limits) come after every solver in the legends; the speed-up plot
// says that its speed-up and its efficiency have two baselines; a stale plan's status line is cut
// between words before its mark, never inside a number; a point with two coordinates outside its box
// is marked at both (a passage's cells too); an autosave whose recovery closed VariPlan is kept, not
// offered again at every start; a Compare's solve that did not succeed is named so on the plots and the
// status line.

#include "GuiTestSupport.h"
#include "GoughStewartCanvas.h"
#include "MainWindow.h"
#include "PlanarPkmCanvas.h"
#include "PlotPanel.h"
#include "StatusSummary.h"
#include "WindowDriver.h"
#include "project/Project.h"
#include "qcustomplot.h"
#include "robots/GoughStewartCase.h"
#include "robots/PlanarPkmCase.h"
#include "robots/SerialArmCase.h"

#include <QDir>
#include <QLabel>
#include <QTemporaryDir>
#include <QLineEdit>
#include <QToolButton>
#include <QTableView>
#include <QRegularExpression>
#include <QtTest>

using namespace variplan;
using namespace variplan::gui;

namespace {
/// A plot's legend entries, top to bottom.
QStringList legendEntries(QCustomPlot* plot)
{
    QStringList entries;
    for (int i = 0; i < plot->legend->itemCount(); ++i)
        if (auto* item = qobject_cast<QCPPlottableLegendItem*>(plot->legend->item(i))) entries << item->plottable()->name();
    return entries;
}
}  // namespace

class TestGuiSeventhSession : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aRefusedMachineIsDrawnAsTheLastValidOneAndSaysSo()
    {
        // The PKM's leg typed 500 mm (too short for the workspace): the canvas went on drawing the
        // old legs with nothing to say they were not the ones typed.
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        w.document().edit("pkm", [](Project& p) { p.activate(PlanarPkmCase::kKind); });
        auto* canvas = w.findChild<widgets::PlanarPkmCanvas*>();
        QVERIFY(canvas && canvas->isVisible());
        QVERIFY(canvas->refusedMachineNote().isEmpty());
        auto* leg = w.findChild<QLineEdit*>("planar-pkm.robot.L");
        QVERIFY(leg);
        const QString valid = leg->text();
        typeInto(leg, "500");
        QVERIFY(leg->property("invalid").toBool());
        QVERIFY2(canvas->refusedMachineNote().startsWith("Drawn: the last valid machine (the one set is refused: L: the legs (L = 0.5 m)"),
                 qPrintable(canvas->refusedMachineNote()));
        QCOMPARE(canvas->toolTip(), canvas->refusedMachineNote());
        typeInto(leg, valid);
        QVERIFY(!leg->property("invalid").toBool());
        QVERIFY(canvas->refusedMachineNote().isEmpty());
        QVERIFY(canvas->toolTip().isEmpty());

        // The hexapod's legend says it first.
        w.document().edit("hexapod", [](Project& p) { p.activate(GoughStewartCase::kKind); });
        auto* hexapod = w.findChild<widgets::GoughStewartCanvas*>();
        QVERIFY(hexapod && hexapod->isVisible());
        QVERIFY(!hexapod->legendLines().join(' ').contains("Drawn: the last valid machine"));
        auto* mass = w.findChild<QLineEdit*>("gough-stewart.robot.platform_mass");
        QVERIFY(mass);
        typeInto(mass, "-1");
        QVERIFY(mass->property("invalid").toBool());
        QVERIFY2(hexapod->legendLines().front().startsWith("Drawn: the last valid machine (the one set is refused: platform_mass"),
                 qPrintable(hexapod->legendLines().join(" | ")));
    }

    void aComparesLegendsListTheSolversBeforeTheReferenceLines()
    {
        // After a Compare the Timing legend read "h_k (interior point), h bounds, h_k (Ipopt), ...".
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        useSmallPkm(w);
        QVERIFY(runAndWait(w, "compare"));
        const QStringList timing = legendEntries(w.plots().panel("Timing")->plot());
        const qsizetype bounds = timing.indexOf("h bounds");
        QVERIFY2(bounds == timing.size() - 1, qPrintable(timing.join(", ")));
        QVERIFY2(timing.filter(QRegularExpression("^h_k \\(")).size() >= 3, qPrintable(timing.join(", ")));
        const QStringList forces = legendEntries(w.plots().panel("Torques")->plot());
        qsizetype lastSolver = -1, firstLimit = forces.size();
        for (qsizetype i = 0; i < forces.size(); ++i) {
            if (forces[i].startsWith("limit")) firstLimit = std::min(firstLimit, i);
            else lastSolver = i;
        }
        QVERIFY2(firstLimit < forces.size() && lastSolver < firstLimit, qPrintable(forces.join(", ")));
    }

    void theSpeedUpPlotSaysItsTwoBaselines()
    {
        // A user read a speed-up of 1.25 and an efficiency of 1 at one worker as a contradiction: the
        // speed-up is against the serial solve, the efficiency against one pool worker.
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        w.document().edit("points", [](Project& p) { p.robotCase<SerialArmCase>().scenario.pathSpec.count = 60; });
        QVERIFY(runAndWait(w, "speedUp"));
        widgets::PlotPanel* speed = w.plots().panel("Speed-up");
        QCustomPlot* plot = speed->plot();
        double atOne = 0.0;
        for (int k = 0; k < plot->graph(1)->data()->size(); ++k)
            if (speed->key(1, k) == 1.0) atOne = speed->value(1, k);
        QVERIFY(atOne > 0.0);
        QCOMPARE(speed->note(), QString("at 1 worker T_serial / T_1 = %1").arg(atOne, 0, 'f', 2));
        QVERIFY2(speed->drawnTitle().contains(speed->note()), qPrintable(speed->drawnTitle()));
        QVERIFY(legendEntries(plot).contains("efficiency T_1 / (p T_p) (ours)"));
        // Kept through the edits after it (each refresh wiped it), under the stale mark while stale.
        const QString note = speed->note();
        w.document().edit("payload", [](Project& p) { p.robotCase<SerialArmCase>().scenario.arm.payloadMass += 0.5; });
        QVERIFY(waitForRuns(w));
        QCOMPARE(speed->note(), note);
        w.document().edit("points", [](Project& p) { p.robotCase<SerialArmCase>().scenario.pathSpec.count = 80; });
        QVERIFY(waitForRuns(w));
        QVERIFY2(speed->note().startsWith("stale: ") && speed->note().endsWith("; " + note), qPrintable(speed->note()));
        w.action("undo")->trigger();
        QVERIFY(waitForRuns(w));
        QCOMPARE(speed->note(), note);
    }

    void aPointWithTwoCoordinatesOutsideIsMarkedAtBoth()
    {
        // The hexapod's target at x = 5000 mm and z = 5000 mm: z was marked only once x was mended.
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        w.document().edit("hexapod", [](Project& p) { p.activate(GoughStewartCase::kKind); });
        QTableView* poses = w.findChild<QTableView*>("poseTable");
        QVERIFY(poses);
        QAbstractItemModel* m = poses->model();
        QVERIFY(m->rowCount() >= 3);  // the start, the target, the passages (the scenario has one)
        const auto marked = [&](int row, int column) { return m->data(m->index(row, column), Qt::BackgroundRole).isValid(); };
        QVERIFY(m->setData(m->index(1, 0), "5000", Qt::EditRole));
        QVERIFY(m->setData(m->index(1, 2), "5000", Qt::EditRole));
        QVERIFY(marked(1, 0) && marked(1, 2));
        QVERIFY(m->data(m->index(1, 0), Qt::ToolTipRole).toString().contains("x = 5 m not in"));
        QVERIFY(m->data(m->index(1, 2), Qt::ToolTipRole).toString().contains("z = 5 m not in"));
        for (int column : {1, 3, 4, 5}) QVERIFY2(!marked(1, column), qPrintable(QString::number(column)));
        // Mending x leaves z marked, and the status line names it.
        w.action("undo")->trigger();
        QVERIFY(!marked(1, 2) && marked(1, 0));
        w.action("undo")->trigger();
        QVERIFY(!marked(1, 0));
        // A passage's pose: the coordinate outside, alone.
        QVERIFY(m->setData(m->index(2, 1), "5000", Qt::EditRole));
        QVERIFY(marked(2, 1));
        QVERIFY(m->data(m->index(2, 1), Qt::ToolTipRole).toString().contains("y = 5 m not in"));
        for (int column : {0, 2, 3, 4, 5}) QVERIFY2(!marked(2, column), qPrintable(QString::number(column)));
        const QString issue = w.findChild<QLabel*>("validationStatus")->toolTip();
        // Named as the row (it read "passage 1 position (gough-stewart.planning.passages[0] lies outside ...").
        QVERIFY2(issue.startsWith("Cannot run: passage 1 lies outside the pose box (y = 5 m not in") &&
                     issue.endsWith(" (gough-stewart.planning.passages[0].position[1])"),
                 qPrintable(issue));
        QVERIFY(!w.action("plan")->isEnabled());

        // The PKM's passage table (added by its button): the y cell alone.
        w.document().edit("pkm", [](Project& p) { p.activate(PlanarPkmCase::kKind); });
        QToolButton* add = nullptr;
        for (QToolButton* b : w.findChildren<QToolButton*>("addPassage"))
            if (b->isVisible()) add = b;
        QVERIFY(add);
        QTest::mouseClick(add, Qt::LeftButton);
        QTableView* table = nullptr;
        for (QTableView* t : w.findChildren<QTableView*>("passageTable"))
            if (t->isVisible()) table = t;
        QVERIFY(table);
        QAbstractItemModel* pm = table->model();
        QCOMPARE(pm->rowCount(), 1);
        QVERIFY(pm->setData(pm->index(0, 1), "5000", Qt::EditRole));
        QVERIFY(pm->data(pm->index(0, 1), Qt::BackgroundRole).isValid());
        QVERIFY(pm->data(pm->index(0, 1), Qt::ToolTipRole).toString().contains("y = 5 m not in"));
        QVERIFY(!pm->data(pm->index(0, 0), Qt::BackgroundRole).isValid());
    }

    void anAutosaveWhoseRecoveryClosedTheWindowIsNotOfferedAgain()
    {
        // An imported path crashed the window; the autosave was offered at the next start, crashed it
        // again, and so at every start: only declining it (which deleted the work) ended the loop.
        QTemporaryDir dir;
        ScriptedDialogs d;
        const auto crashAfter = [&](bool recover, bool edit) {
            d.recoverAnswer = recover;
            auto* w = new MainWindow(&d, dir.path());
            w->offerRecovery();
            if (edit) w->document().edit("payload", [](Project& p) { p.robotCase<SerialArmCase>().scenario.arm.payloadMass += 0.25; });
            w->runs().waitForIdle();
            const QString status = w->statusSummary();
            delete w;  // no clean exit: the autosave stays, its lock gone
            return status;
        };
        const auto files = [&](const char* pattern) { return QDir(dir.path()).entryList({pattern}); };
        crashAfter(false, true);
        QCOMPARE(files("autosave-*.variplan.json").size(), 1);
        // Recovered, then an edit: offered again after a crash (the work since is in it).
        crashAfter(true, true);
        QCOMPARE(files("autosave-*.variplan.json").size(), 1);
        QVERIFY(files("*.recovered").isEmpty());
        // Recovered, and closed before any edit: the next start keeps it aside, unasked.
        crashAfter(true, false);
        QCOMPARE(files("*.recovered").size(), 1);
        d.recoverAnswer = false;  // were it asked, declining would delete it
        const QString status = crashAfter(false, false);
        QCOMPARE(files("autosave-*.variplan.json").size(), 0);
        const QStringList kept = files("*.not-recovered.json");
        QCOMPARE(kept.size(), 1);
        QVERIFY(files("*.recovered").isEmpty());
        QVERIFY2(status.contains("may have closed VariPlan (it ended before any edit): it is kept as") && status.contains(kept.front()), qPrintable(status));
        // The work is in it, as saved: File > Open reads it.
        QVERIFY(readProject(QDir(dir.path()).filePath(kept.front()).toStdString()).robotCase<SerialArmCase>().scenario.arm.payloadMass > 0.0);
    }

    void aComparesSolveThatDidNotSucceedIsNamedSoOnThePlots()
    {
        // A Compare cancelled during Ipopt: its partial plan was drawn as "F1..F6 (Ipopt)" and the
        // status line read "... Ipopt 1.4467718 (gaps none: ...". The PKM carrying 40 kg: none succeeds.
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        useSmallPkm(w);
        w.document().edit("mass", [](Project& p) { p.robotCase<PlanarPkmCase>().pkm.endEffectorMass = 40.0; });
        QVERIFY(runAndWait(w, "compare"));
        const QStringList forces = legendEntries(w.plots().panel("Torques")->plot());
        QVERIFY2(forces.contains("F1 (Ipopt, infeasible)"), qPrintable(forces.join(", ")));
        const QStringList timing = legendEntries(w.plots().panel("Timing")->plot());
        QVERIFY2(!timing.filter(QRegularExpression("^h_k \\(Ipopt, infeasible\\)")).isEmpty(), qPrintable(timing.join(", ")));
        QVERIFY2(w.statusSummary().contains(QRegularExpression("Ipopt [-0-9.e+]+ \\(infeasible\\)")), qPrintable(w.statusSummary()));
    }

    void aStalePlansStatusLineIsCutBetweenWordsBeforeItsMark()
    {
        // In a narrow window the line was cut in the middle to keep its stale mark: "T = 0.8…3 s".
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        useSmallPkm(w);
        QVERIFY(runAndWait(w, "compare"));
        w.document().edit("U", [](Project& p) { p.robotCase<PlanarPkmCase>().settings.weights.U *= 2.0; });
        QVERIFY(waitForRuns(w));
        auto* summary = w.findChild<StatusSummary*>();
        QVERIFY(summary);
        const QString whole = summary->text();
        QVERIFY2(whole.endsWith("[stale: the set-up changed since this plan]"), qPrintable(whole));
        const QString line = whole.left(whole.indexOf("  [stale"));
        for (const int width : {1400, 900, 600}) {
            w.resize(width, 800);
            QTRY_VERIFY(summary->width() < summary->fontMetrics().horizontalAdvance(whole));
            const QString shown = summary->shownText();
            QVERIFY2(shown.endsWith("  [stale: the set-up changed since this plan]") || shown.endsWith("  [stale]"), qPrintable(shown));
            // What is left of the line is its first words whole, then " …".
            const QString head = shown.left(shown.indexOf("  [stale"));
            QVERIFY2(head.endsWith(" …"), qPrintable(shown));
            const QString words = head.chopped(2);
            QVERIFY2(line.startsWith(words) && (line.size() == words.size() || line[words.size()] == ' ' || line[words.size()] == ','),
                     qPrintable(shown + " | " + line));
            QVERIFY(summary->fontMetrics().horizontalAdvance(shown) <= summary->width());
        }
    }
};

QTEST_MAIN(TestGuiSeventhSession)
#include "test_gui_seventh_session.moc"
