// What session 30 (2026-12-25) found and mended in the window, as a user meets it: an N out of range
// stops the plans, not the IK the arm is planned along (Solve IK was greyed, and an edit of the arm
// was not solved again); a parallel machine's margin plot is named for what it shows.

#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "WindowDriver.h"
#include "project/Project.h"
#include "PlotPanel.h"
#include "robots/FiveBarCase.h"
#include "robots/GoughStewartCase.h"
#include "robots/PlanarPkmCase.h"
#include "robots/SerialArmCase.h"
#include "run/ProjectRuns.h"
#include "LinkTableModel.h"

#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QTableView>
#include <QtTest>

using namespace variplan;
using namespace variplan::gui;

namespace {
void useSmallFiveBar(MainWindow& w)
{
    w.document().edit("five-bar", [](Project& p) {
        p.activate(FiveBarCase::kKind);
        p.robotCase<FiveBarCase>().settings.intervals = 6;
    });
}
}  // namespace

class TestGuiSixthSession : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void anIntervalCountOutOfRangeStopsThePlansNotTheIk()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        w.document().edit("small", [](Project& p) { p.robotCase<SerialArmCase>().scenario.pathSpec.count = 200; });
        QVERIFY(runAndWait(w, "solveIk"));
        auto* intervals = w.findChild<QLineEdit*>("serial-arm-planning.intervals");
        QVERIFY(intervals);
        typeInto(intervals, "1");
        QVERIFY(intervals->property("invalid").toBool());
        QVERIFY(!w.action("plan")->isEnabled());
        QVERIFY(w.action("solveIk")->isEnabled());
        QVERIFY(w.action("speedUp")->isEnabled());
        // An edit of the arm is solved again (the IK kept the arm before it, marked stale) ...
        QAbstractItemModel* links = w.findChild<QTableView*>("linkTable")->model();
        QVERIFY(links->setData(links->index(0, widgets::LinkTableModel::Length), "600", Qt::EditRole));
        QVERIFY(waitForRuns(w));
        std::string why;
        QVERIFY2(w.lastIk() && ikMatchesProject(*w.lastIk(), w.document().project(), &why), why.c_str());
        QVERIFY2(w.statusSummary().contains("200/200 solved"), qPrintable(w.statusSummary()));
        // ... and F5 solves it, while the validation read-out still names the N.
        QTest::keyClick(&w, Qt::Key_F5);
        QVERIFY(waitForRuns(w));
        QVERIFY2(w.statusSummary().contains("200/200 solved"), qPrintable(w.statusSummary()));
        const QString validation = w.findChild<QLabel*>("validationStatus")->toolTip();
        QVERIFY2(validation.contains("serial-arm-planning.intervals"), qPrintable(validation));
        // A problem of the arm itself still stops the IK.
        QVERIFY(links->setData(links->index(0, widgets::LinkTableModel::Length), "-5", Qt::EditRole));
        QVERIFY(!w.action("solveIk")->isEnabled());
        typeInto(intervals, "30");
        QVERIFY(!w.action("solveIk")->isEnabled());
        QVERIFY(links->setData(links->index(0, widgets::LinkTableModel::Length), "600", Qt::EditRole));
        QVERIFY(w.action("solveIk")->isEnabled());
        QVERIFY(w.action("plan")->isEnabled());
    }

    void aParallelMachinesMarginPlotIsNamedForWhatItShows()
    {
        // The five-bar's "Manipulability" tab plotted its singularity margins (sines), as the PKM's
        // and the hexapod's (det J^-1 ratio) do.
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        auto* dock = w.findChild<QDockWidget*>("Manipulability dock");
        QVERIFY(dock);
        const auto shown = [&w] { return w.findChild<QDockWidget*>("Manipulability dock")->findChild<widgets::PlotPanel*>()->shownTitle(); };
        QCOMPARE(dock->windowTitle(), QString("Manipulability"));
        for (const auto& [kind, title] : {std::pair{FiveBarCase::kKind, "Singularity margins"}, {PlanarPkmCase::kKind, "Singularity margins"},
                                          {GoughStewartCase::kKind, "Singularity margin"}, {SerialArmCase::kKind, "Manipulability"}}) {
            const std::string k = kind;
            w.document().edit("switch", [k](Project& p) { p.activate(k); });
            QCOMPARE(dock->windowTitle(), QString(title));
            QCOMPARE(shown(), QString(title));
            QCOMPARE(dock->toggleViewAction()->text(), QString(title));  // the View menu's entry
        }
        // Its plot, drawn, reads it on top.
        useSmallFiveBar(w);
        QVERIFY(runAndWait(w, "plan"));
        QVERIFY2(shown() == "Singularity margins" && w.findChild<QDockWidget*>("Manipulability dock")->findChild<widgets::PlotPanel*>()->drawnTitle().startsWith("Singularity margins"),
                 qPrintable(w.findChild<QDockWidget*>("Manipulability dock")->findChild<widgets::PlotPanel*>()->drawnTitle()));
    }
};

QTEST_MAIN(TestGuiSixthSession)
#include "test_gui_sixth_session.moc"
