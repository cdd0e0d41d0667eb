// What session 30 (2026-12-25; an eleventh new user under Xvfb) found and mended in the window, as a
// user meets it: an N out of range stops the plans, not the IK the arm is planned along; a drawn path
// of one point is refused, not a crash; a count beyond an int is kept as the largest int (it showed
// -2147483648); a project with a path point count out of range opens and its autosave recovers
// (refused, and deleted); an autosave that cannot be recovered is kept; a parallel machine's margin
// plot is named for what it shows.

#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "WindowDriver.h"
#include "project/Project.h"
#include "ArmCanvas.h"
#include "PlotPanel.h"
#include "io/FileIo.h"
#include "qcustomplot.h"
#include "robots/FiveBarCase.h"
#include "robots/GoughStewartCase.h"
#include "robots/PlanarPkmCase.h"
#include "robots/SerialArmCase.h"
#include "run/ProjectRuns.h"
#include "LinkTableModel.h"

#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QTemporaryDir>
#include <QFileInfo>
#include <QLabel>
#include <QSettings>
#include <QLineEdit>
#include <QTableView>
#include <QtTest>
#include <limits>

using namespace variplan;
using namespace variplan::gui;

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

    void aDrawnPathsPointCountOfOneIsRefusedNotACrash()
    {
        // A drawn (polyline) path, "Path points" 1: the window closed (an uncaught "path: an open
        // path needs a point count >= 2"), and 4294967297 (bad_alloc).
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        w.document().edit("drawn", [](Project& p) {
            PathSpec& s = p.robotCase<SerialArmCase>().scenario.pathSpec;
            s.type = "polyline";
            s.vertices = {{0.8, 0.2}, {1.0, 0.5}, {0.7, 0.9}};
            s.closed = false;
            s.count = 100;
        });
        QVERIFY(runAndWait(w, "solveIk"));
        auto* points = w.findChild<QLineEdit*>("serial-arm.path.points");
        QVERIFY(points);
        for (const char* typed : {"1", "4294967297"}) {
            typeInto(points, typed);
            QVERIFY(waitForRuns(w));
            QVERIFY2(points->property("invalid").toBool(), typed);
            QVERIFY(!w.action("solveIk")->isEnabled());
            QVERIFY(!w.action("plan")->isEnabled());
        }
        typeInto(points, "0");  // the vertices as drawn
        QVERIFY(waitForRuns(w));
        QVERIFY(!points->property("invalid").toBool());
        QVERIFY(w.action("solveIk")->isEnabled());
    }

    void aCountBeyondAnIntIsKeptAsTheLargestInt()
    {
        // "4294967336" in the PKM's N showed -2147483648 (an undefined cast) beside "must be in 2 ..
        // 100000": a huge positive count read as a negative one.
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        w.document().edit("pkm", [](Project& p) { p.activate(PlanarPkmCase::kKind); });
        auto* n = w.findChild<QLineEdit*>("planar-pkm.planning.intervals");
        QVERIFY(n);
        typeInto(n, "4294967336");
        QCOMPARE(w.document().project().robotCase<PlanarPkmCase>().settings.intervals, std::numeric_limits<int>::max());
        QCOMPARE(n->text(), QString("2147483647"));
        QVERIFY(n->property("invalid").toBool());
        typeInto(n, "-1e12");
        QCOMPARE(w.document().project().robotCase<PlanarPkmCase>().settings.intervals, std::numeric_limits<int>::min());
        // A count held as an unsigned: never below 0, never beyond an int (a saved file reads it back).
        w.document().edit("arm", [](Project& p) { p.activate(SerialArmCase::kKind); });
        auto* points = w.findChild<QLineEdit*>("serial-arm.path.points");
        typeInto(points, "1e30");
        QCOMPARE(w.document().project().robotCase<SerialArmCase>().scenario.pathSpec.count, std::size_t(std::numeric_limits<int>::max()));
        QVERIFY(points->property("invalid").toBool());
        // A negative one is refused as such, not read as 0 ("the points as drawn" on a drawn path).
        w.document().edit("drawn", [](Project& p) {
            PathSpec& s = p.robotCase<SerialArmCase>().scenario.pathSpec;
            s.type = "polyline";
            s.vertices = {{0.8, 0.2}, {1.0, 0.5}};
        });
        typeInto(points, "-5");
        QVERIFY(points->property("invalid").toBool());
        QVERIFY(!w.action("solveIk")->isEnabled());
    }

    void aPathPointCountOutOfRangeIsRecoveredMarked()
    {
        // "Path points" 5000000 is kept and marked (must be <= 4000000); the window then crashed, and
        // the recovery refused the autosave ("serial-arm.path.points: must be in 0 .. 4000000", twice)
        // and deleted it with the unsaved work.
        QTemporaryDir dir;
        ScriptedDialogs d;
        {
            auto* crashed = new MainWindow(&d, dir.path());
            crashed->offerRecovery();
            crashed->document().edit("payload", [](Project& p) { p.robotCase<SerialArmCase>().scenario.arm.payloadMass = 1.25; });
            auto* points = crashed->findChild<QLineEdit*>("serial-arm.path.points");
            QVERIFY(points);
            typeInto(points, "5000000");
            QVERIFY(points->property("invalid").toBool());
            crashed->runs().waitForIdle();
            delete crashed;  // the autosave stays behind, without its lock
        }
        d.recoverAnswer = true;
        MainWindow w(&d, dir.path());
        QVERIFY(showLarge(w));
        w.offerRecovery();
        QVERIFY2(d.errors.isEmpty(), qPrintable(d.errors.join("\n")));
        QCOMPARE(w.document().project().robotCase<SerialArmCase>().scenario.arm.payloadMass, 1.25);
        QCOMPARE(w.document().project().robotCase<SerialArmCase>().scenario.pathSpec.count, std::size_t(5000000));
        auto* points = w.findChild<QLineEdit*>("serial-arm.path.points");
        QVERIFY(points->property("invalid").toBool());
        QVERIFY(!w.action("solveIk")->isEnabled());
        QVERIFY2(w.statusSummary().contains("serial-arm.path.points: must be <= 4000000"), qPrintable(w.statusSummary()));
        w.close();
    }

    void anAutosaveThatCannotBeRecoveredIsKept()
    {
        // Whatever makes a recovery fail, the work in the file is not deleted with it.
        QTemporaryDir dir;
        ScriptedDialogs d;
        {
            auto* crashed = new MainWindow(&d, dir.path());
            crashed->offerRecovery();
            crashed->document().edit("payload", [](Project& p) { p.robotCase<SerialArmCase>().scenario.arm.payloadMass = 1.25; });
            crashed->runs().waitForIdle();
            delete crashed;
        }
        const QStringList autosaves = QDir(dir.path()).entryList({"autosave-*.variplan.json"});
        QCOMPARE(autosaves.size(), 1);
        QFile broken(QDir(dir.path()).filePath(autosaves.front()));
        QVERIFY(broken.open(QIODevice::WriteOnly | QIODevice::Truncate));
        broken.write("{\"format\": \"variplan-project\", ");
        broken.close();
        d.recoverAnswer = true;
        MainWindow w(&d, dir.path());
        QVERIFY(showLarge(w));
        w.offerRecovery();
        QCOMPARE(d.errors.size(), 1);
        const QStringList kept = QDir(dir.path()).entryList({"*.not-recovered.json"});
        QCOMPARE(kept.size(), 1);
        QVERIFY2(w.statusSummary().contains("could not be recovered is kept as") && w.statusSummary().contains(kept.front()), qPrintable(w.statusSummary()));
        w.close();
        // Not offered again, not removed by a clean exit.
        QCOMPARE(QDir(dir.path()).entryList({"autosave-*.variplan.json"}).size(), 0);
        QCOMPARE(QDir(dir.path()).entryList({"*.not-recovered.json"}).size(), 1);
    }

    void aStalePlansTraceIsTheOnePlanned()
    {
        // Planned, then link 2 at 400 mm: the stale plan's trace was drawn with the new link (a bent
        // polygon off the path's start), where its plots kept the plan as planned.
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        w.document().edit("small", [](Project& p) {
            auto& arm = p.robotCase<SerialArmCase>();
            arm.scenario.method = IkMethod::Newton;
            arm.scenario.pathSpec.count = 200;
            arm.planning.intervals = 10;
        });
        QVERIFY(runAndWait(w, "solveIk"));
        QVERIFY(runAndWait(w, "plan"));
        auto* canvas = w.findChild<widgets::ArmCanvas*>();
        const QVector<QPointF> planned = canvas->plannedPath();
        QCOMPARE(planned.size(), qsizetype(11));
        QAbstractItemModel* links = w.findChild<QTableView*>("linkTable")->model();
        QVERIFY(links->setData(links->index(1, widgets::LinkTableModel::Length), "400", Qt::EditRole));
        QVERIFY(waitForRuns(w));
        QVERIFY(w.planIsStale());
        QVERIFY(canvas->isStale());
        QCOMPARE(canvas->plannedPath(), planned);
        QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(waitForRuns(w));
        QVERIFY(!w.planIsStale());
        QCOMPARE(canvas->plannedPath(), planned);
    }

    void aPointOutsideItsBoxIsMarkedAtTheCoordinateOutside()
    {
        // The hexapod's target z at 5000 mm: x and y were marked too, the message naming z alone.
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        w.document().edit("hexapod", [](Project& p) { p.activate(GoughStewartCase::kKind); });
        QTableView* poses = w.findChild<QTableView*>("poseTable");
        QVERIFY(poses);
        QVERIFY(poses->model()->setData(poses->model()->index(1, 2), "5000", Qt::EditRole));
        const auto marked = [&](int row, int column) { return poses->model()->data(poses->model()->index(row, column), Qt::BackgroundRole).isValid(); };
        QVERIFY(marked(1, 2));
        QVERIFY(poses->model()->data(poses->model()->index(1, 2), Qt::ToolTipRole).toString().contains("z = 5 m not in"));
        for (int column : {0, 1, 3, 4, 5}) QVERIFY2(!marked(1, column), qPrintable(QString::number(column)));
        for (int column = 0; column < 6; ++column) QVERIFY(!marked(0, column));
        QVERIFY(!w.action("plan")->isEnabled());
        // The status line still names the point, as a word, the coordinate in its text.
        const QString issue = w.findChild<QLabel*>("validationStatus")->toolTip();
        QVERIFY2(issue.startsWith("Cannot run: Target lies outside the pose box (z = 5 m") && issue.endsWith("(gough-stewart.planning.target)"), qPrintable(issue));
        w.action("undo")->trigger();
        QVERIFY(!marked(1, 2));
        // The PKM: its target's y field alone.
        w.document().edit("pkm", [](Project& p) { p.activate(PlanarPkmCase::kKind); });
        auto* y = w.findChild<QLineEdit*>("planar-pkm.planning.target[1]");
        auto* x = w.findChild<QLineEdit*>("planar-pkm.planning.target[0]");
        QVERIFY(x && y);
        typeInto(y, "5000");
        QVERIFY(y->property("invalid").toBool());
        QVERIFY(!x->property("invalid").toBool());
    }

    void aFileOpenedByARelativeNameIsRememberedOnce()
    {
        // `variplan proj1.json`, then the same file from the menu: Open Recent listed both names.
        QTemporaryDir dir;
        Project p;
        p.robotCase<SerialArmCase>().scenario.pathSpec.count = 50;
        const QString absolute = QDir(dir.path()).filePath("proj1.json");
        saveProjectFile(p, absolute.toStdString());
        // Settings of this process alone (the suite run three at once shared one recent list).
        const QString organisation = QCoreApplication::organizationName();
        QCoreApplication::setOrganizationName("variplan-test-" + QString::number(QCoreApplication::applicationPid()));
        QSettings().remove("recentFiles");
        const QString before = QDir::currentPath();
        QDir::setCurrent(dir.path());
        {
            ScriptedDialogs d;
            MainWindow w(&d);
            QVERIFY(w.openProject("proj1.json"));
            // The document knows it by its absolute name too (the autosave records it).
            QCOMPARE(w.document().fileName(), QFileInfo(absolute).absoluteFilePath());
            QVERIFY(w.openProject(absolute));
            QVERIFY(w.openProject("pkm-line"));  // a built-in: remembered by its name
            QVERIFY(waitForRuns(w));
        }
        QDir::setCurrent(before);
        const QStringList recent = QSettings().value("recentFiles").toStringList();
        QSettings().clear();
        QCoreApplication::setOrganizationName(organisation);
        QCOMPARE(recent, (QStringList{"pkm-line", QFileInfo(absolute).canonicalFilePath()}));
    }

    void theConvergencePlotsTopAxisNamesTheInteriorPointsOnIt()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        useSmallFiveBar(w);
        QCustomPlot* plot = w.findChild<QDockWidget*>("Convergence dock")->findChild<widgets::PlotPanel*>()->plot();
        QVERIFY(runAndWait(w, "planInteriorPoint"));
        QCOMPARE(plot->xAxis2->label(), QString("interior-point iterations (VariPlan's)"));
        QVERIFY(runAndWait(w, "planIpopt"));
        QCOMPARE(plot->xAxis2->label(), QString("Ipopt iterations"));
        QVERIFY(runAndWait(w, "compare"));
        QCOMPARE(plot->xAxis2->label(), QString("interior-point iterations (Ipopt, VariPlan's)"));
    }

    void aLegTooShortForTheWorkspaceIsMarkedAtTheLeg()
    {
        // The PKM's leg at 500 mm: "Workspace x min" alone was marked ("the legs (L = 0.500000 m)
        // cannot reach their rails"), the leg length just typed not.
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        w.document().edit("pkm", [](Project& p) { p.activate(PlanarPkmCase::kKind); });
        auto* leg = w.findChild<QLineEdit*>("planar-pkm.robot.L");
        QVERIFY(leg);
        typeInto(leg, "500");
        QVERIFY(leg->property("invalid").toBool());
        QVERIFY2(leg->toolTip().contains("the legs (L = 0.5 m) cannot reach their rails") && leg->toolTip().contains("a longer leg or a narrower workspace"),
                 qPrintable(leg->toolTip()));
        const QString issue = w.findChild<QLabel*>("validationStatus")->toolTip();
        QVERIFY2(issue.startsWith("Cannot run: Leg length L"), qPrintable(issue));
        QVERIFY(!w.action("plan")->isEnabled());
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
