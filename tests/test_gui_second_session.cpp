// What a second new user's session found (2026-12-24, a helper driving the window under Xvfb), as a
// user meets it: File > New shows no plan of the last project; Export plots writes the robot on
// screen's plots only; a switch of robot leaves the arm's plots titled and their legends off the
// data; the player scrubs the arm's plan after its IK is solved again; status lines do not outlive
// what they say (a replay stopped, a field fixed, a cancelled plan's progress).

#include "ArmCanvas.h"
#include "GoughStewartCanvas.h"
#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "PlotBoard.h"
#include "PlotPanel.h"
#include "WindowDriver.h"
#include "FieldForm.h"
#include "LinkTableModel.h"
#include "qcustomplot.h"
#include "io/ArmScenario.h"
#include "project/Project.h"
#include "robots/FiveBarCase.h"
#include "robots/GoughStewartCase.h"
#include "robots/PlanarPkmCase.h"
#include "robots/SerialArmCase.h"

#include <QAction>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QSlider>
#include <QSpinBox>
#include <QTableView>
#include <QTableWidget>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

using namespace variplan;
using namespace variplan::gui;

namespace {
void activate(MainWindow& w, const char* kind)
{
    w.document().edit("robot", [kind](Project& p) { p.activate(kind); });
}

struct Titles {
    QString x, y;
    bool outside = false;
    Qt::Alignment corner;
    bool operator==(const Titles& o) const = default;
};
Titles titlesOf(widgets::PlotPanel* p)
{
    return {p->plot()->xAxis->label(), p->plot()->yAxis->label(), p->legendOutside(),
            p->plot()->axisRect()->insetLayout()->insetAlignment(0)};
}
}  // namespace

class TestGuiSecondSession : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aNewProjectShowsNoPlanOfTheLastOne()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        QVERIFY(runAndWait(w, "solveIk"));
        activate(w, GoughStewartCase::kKind);
        QVERIFY(runAndWait(w, "plan"));
        auto* hexapod = w.findChild<widgets::GoughStewartCanvas*>();
        QVERIFY(hexapod && hexapod->showsForces());
        activate(w, SerialArmCase::kKind);
        QVERIFY(waitForRuns(w));
        QVERIFY(runAndWait(w, "plan"));
        QVERIFY2(w.plots().panel("Torques")->pointCount(0) > 0, qPrintable(w.statusSummary()));
        d.unsavedAnswer = Dialogs::Unsaved::Discard;
        w.action("new")->trigger();
        QVERIFY(waitForRuns(w));
        // On the arm, as before New: no plan plotted (its torques stayed, unmarked), none to play.
        QVERIFY(!w.shownRun());
        QCOMPARE(w.plots().panel("Torques")->pointCount(0), 0);
        QVERIFY2(w.plots().panel("Torques")->hint().contains("Plan (F6)"), qPrintable(w.plots().panel("Torques")->hint()));
        QCOMPARE(w.plots().panel("Torques")->note(), QString());
        // A plan of inputs New does not have (not the defaults): no "Plan is stale" over the new
        // project's canvas (the reset marked the old plans stale, and the mark stayed).
        auto* arm = qobject_cast<widgets::ArmCanvas*>(w.canvas());
        w.document().edit("payload", [](Project& p) { p.robotCase<SerialArmCase>().scenario.arm.payloadMass = 0.7; });
        QVERIFY(runAndWait(w, "solveIk"));
        QVERIFY(runAndWait(w, "plan"));
        QVERIFY(arm && !arm->isStale());
        w.action("new")->trigger();
        QVERIFY(waitForRuns(w));
        QVERIFY(!w.shownRun() && !arm->isStale() && !w.planIsStale());
        // The hexapod's legs by stroke again, not by the last project's plan's forces.
        activate(w, GoughStewartCase::kKind);
        QVERIFY(!hexapod->showsForces());
        QCOMPARE(w.plots().panel("Leg lengths")->pointCount(0), 0);
    }

    void exportPlotsWritesTheRobotOnScreensPlotsOnly()
    {
        QTemporaryDir dir;
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        QVERIFY(runAndWait(w, "solveIk"));
        activate(w, GoughStewartCase::kKind);
        QVERIFY(runAndWait(w, "plan"));
        activate(w, SerialArmCase::kKind);
        QVERIFY(waitForRuns(w));
        const QStringList files = w.exportPlots(dir.filePath("plots"));
        int withData = 0;  // the robot on screen's plots that hold data (an empty one's file would show its hint alone)
        for (const QString& tab : w.activeRobot().plotTabs()) withData += w.plots().panel(tab)->hasData();
        QVERIFY(withData >= 2);  // the IK's error and joint angles
        QCOMPARE(files.size(), 2 * withData);
        for (const QString& f : files) QVERIFY2(!f.contains("leg-lengths"), qPrintable(f));  // the hexapod's, of its plan
    }

    void aSwitchOfRobotLeavesTheArmsPlotsTitledAndTheirLegendsOffTheData()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(runAndWait(w, "solveIk"));
        QTest::qWait(100);
        auto* error = w.plots().panel("Error and iterations");
        auto* joints = w.plots().panel("Joint angles");
        const Titles errorBefore = titlesOf(error), jointsBefore = titlesOf(joints);
        QCOMPARE(errorBefore.x, QString("path point"));
        QCOMPARE(jointsBefore.y, QString("joint angle [deg]"));
        // The five-bar planned (its joint angles over time), then the arm again: the IK's plots as they were.
        activate(w, FiveBarCase::kKind);
        QVERIFY(runAndWait(w, "plan"));
        QCOMPARE(joints->plot()->xAxis->label(), QString("time [s]"));
        activate(w, SerialArmCase::kKind);
        QVERIFY(waitForRuns(w));
        QTest::qWait(100);
        const auto show = [](const Titles& t) { return QString("%1 | %2 | outside %3 | corner %4").arg(t.x, t.y).arg(t.outside).arg(int(t.corner)); };
        QVERIFY2(titlesOf(error) == errorBefore, qPrintable(show(titlesOf(error)) + " vs " + show(errorBefore)));
        QVERIFY2(titlesOf(joints) == jointsBefore, qPrintable(show(titlesOf(joints)) + " vs " + show(jointsBefore)));
        QCOMPARE(error->plot()->yAxis2->label(), QString("iterations"));
    }

    void thePlayerScrubsTheArmsPlanAfterItsIkIsSolvedAgain()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        QVERIFY(runAndWait(w, "solveIk"));
        QVERIFY(runAndWait(w, "plan"));
        QVERIFY2(w.shownRun(), qPrintable(w.statusSummary()));
        auto* scrub = w.findChild<QSlider*>("scrub");
        const int samples = static_cast<int>(w.shownRun()->samples.size());
        QCOMPARE(scrub->maximum(), samples - 1);
        QVERIFY(runAndWait(w, "solveIk"));  // the same inputs: the plan stays on screen
        QVERIFY(w.shownRun());
        QCOMPARE(scrub->maximum(), samples - 1);  // the plan's samples still (it was the IK's 1000 points)
        scrub->setValue(samples / 2);
        QVERIFY2(w.findChild<QLabel*>("playerReadOut")->text().startsWith(QString("sample %1").arg(samples / 2)),
                 qPrintable(w.findChild<QLabel*>("playerReadOut")->text()));
    }

    void statusLinesDoNotOutliveWhatTheySay()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        QVERIFY(runAndWait(w, "solveIk"));
        // A replay stopped (Esc): its "k of n" line goes.
        w.findChild<QSpinBox*>("replayPace")->setValue(1);
        w.action("replay")->trigger();
        QVERIFY(w.action("cancel")->isEnabled());
        w.action("cancel")->trigger();
        QVERIFY2(w.statusSummary().startsWith("Replay stopped at"), qPrintable(w.statusSummary()));
        // A field's text refused, then fixed by an edit: the refusal goes.
        auto* mass = w.form("armRobot") ? w.form("armRobot")->editor("serial-arm.robot.payload_mass") : nullptr;
        if (!mass)
            for (widgets::FieldForm* f : w.findChildren<widgets::FieldForm*>())
                if (f->isVisible() && (mass = f->editor("serial-arm.robot.payload_mass"))) break;
        QVERIFY(mass);
        mass->setFocus();
        mass->selectAll();
        QTest::keyClicks(mass, "abc");
        w.action("plan")->trigger();
        QVERIFY2(w.statusSummary().startsWith("Cannot run: "), qPrintable(w.statusSummary()));
        mass->selectAll();
        QTest::keyClicks(mass, "0.5");
        QTest::keyClick(mass, Qt::Key_Return);
        QVERIFY(waitForRuns(w));
        QVERIFY2(!w.statusSummary().startsWith("Cannot run: "), qPrintable(w.statusSummary()));
        // A cancelled plan leaves an empty progress bar, not "0 %".
        activate(w, GoughStewartCase::kKind);
        w.action("planAl")->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(w.plots().panel("Convergence")->pointCount(0) > 3, 20000);
        w.action("cancel")->trigger();
        QVERIFY(waitForRuns(w, 20000));
        auto* bar = w.statusBar()->findChild<QProgressBar*>();
        QVERIFY2(bar->text().isEmpty(), qPrintable(bar->text()));
    }

    void theStatusLineComesBackToThePlanWhenAnEditIsUndone()
    {
        // A user's session: "abc" in a field, Plan ("Cannot run"), the number back ("Ready"), then -5
        // (invalid) and Ctrl+Z: the line stayed blank with the plan current again.
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        w.document().edit("pkm", [](Project& p) {
            p.activate(PlanarPkmCase::kKind);
            p.active().setIntervals(10);
        });
        QVERIFY(runAndWait(w, "plan"));
        const QString planLine = w.statusSummary();
        QVERIFY2(planLine.startsWith("interior point optimal: T = "), qPrintable(planLine));
        QLineEdit* mass = w.form("pkmRobot")->editor("planar-pkm.robot.leg_mass");
        QVERIFY(mass);
        const QString before = mass->text();
        typeInto(mass, "abc", false);
        w.action("plan")->trigger();
        QVERIFY2(w.statusSummary().startsWith("Cannot run: "), qPrintable(w.statusSummary()));
        typeInto(mass, before);
        QCOMPARE(w.statusSummary(), QString("Ready: every field holds a number"));
        typeInto(mass, "-5");
        QVERIFY(waitForRuns(w));
        QVERIFY2(w.statusSummary().startsWith(planLine) && w.statusSummary().contains("[stale"), qPrintable(w.statusSummary()));
        w.action("undo")->trigger();
        QVERIFY(waitForRuns(w));
        QCOMPARE(mass->text(), before);
        QVERIFY(!w.planIsStale());
        QCOMPARE(w.statusSummary(), planLine);
        w.document().markSaved();
    }

    void aProjectSavedWithAValueOutOfRangeOpensWithItMarked()
    {
        // A new user typed a leg length the validation refuses (marked red, kept in the project),
        // planned before, saved: Open then refused the file ("planar-pkm.robot.L must be <= 100 m")
        // and every plan in it was lost. It opens with the field marked; the CLI still refuses it.
        QTemporaryDir dir;
        const QString file = dir.filePath("bad-leg.json");
        {
            ScriptedDialogs d;
            MainWindow w(&d);
            QVERIFY(showLarge(w));
            useSmallPkm(w);
            QVERIFY(runAndWait(w, "plan"));
            QLineEdit* leg = w.form("pkmRobot")->editor("planar-pkm.robot.L");
            QVERIFY(leg);
            typeInto(leg, "1e300");
            QVERIFY(!w.action("plan")->isEnabled());
            d.nextFile = file;
            w.action("saveAs")->trigger();
            QVERIFY2(w.statusSummary().startsWith("Saved"), qPrintable(w.statusSummary()));
        }
        QVERIFY_THROWS_EXCEPTION(ScenarioError, loadProject(file.toStdString()));
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        QVERIFY(w.openProject(file));
        QVERIFY(d.errors.isEmpty());
        QCOMPARE(w.document().project().activeKind(), std::string(PlanarPkmCase::kKind));
        QCOMPARE(w.document().project().robotCase<PlanarPkmCase>().pkm.legLength, 1e297);  // typed in mm
        QLineEdit* leg = w.form("pkmRobot")->editor("planar-pkm.robot.L");
        QVERIFY(leg && leg->isVisible());
        QVERIFY2(leg->text().contains("e+300") || leg->text().contains("e300"), qPrintable(leg->text()));  // shown in mm
        QVERIFY(!w.action("plan")->isEnabled());
        // What is wrong, in the status bar; the plan of the file is back, marked stale.
        auto* validation = w.findChild<QLabel*>("validationStatus");
        QVERIFY(validation);
        QVERIFY2(validation->toolTip().startsWith("Cannot run: ") && validation->toolTip().contains("planar-pkm.robot.L"),
                 qPrintable(validation->toolTip()));
        QVERIFY2(w.statusSummary().contains("Restored from the project") && w.planIsStale(), qPrintable(w.statusSummary()));
        // Mended, it plans.
        typeInto(leg, "1972.5");  // seed 001's
        QVERIFY2(w.action("plan")->isEnabled(), qPrintable(validation->toolTip()));
        QVERIFY(runAndWait(w, "plan"));
        QVERIFY2(w.statusSummary().startsWith("interior point optimal"), qPrintable(w.statusSummary()));
        w.document().markSaved();
    }

    void aLinkLengthOutOfRangeAndBackKeepsTheLinkAUniformRod()
    {
        // A user's session: link 1 length 1e308 (refused: at most 100 m), then 900 mm: the inertia
        // stayed inf ("link 1 inertia must be a finite number") until an undo.
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        QAbstractItemModel* links = w.findChild<QTableView*>("linkTable")->model();
        const QModelIndex length = links->index(0, widgets::LinkTableModel::Length), inertia = links->index(0, widgets::LinkTableModel::Inertia);
        QVERIFY(links->setData(length, "1e308", Qt::EditRole));
        QVERIFY(!w.action("plan")->isEnabled());
        QVERIFY(links->setData(length, "900", Qt::EditRole));
        const ArmLink& l = w.document().project().robotCase<SerialArmCase>().scenario.arm.links[0];
        QCOMPARE(l.length, 0.9);
        QCOMPARE(l.inertia, l.mass * 0.9 * 0.9 / 12.0);
        QVERIFY2(links->data(inertia, Qt::DisplayRole).toString() != "inf", qPrintable(links->data(inertia, Qt::DisplayRole).toString()));
        QVERIFY(w.action("plan")->isEnabled());
        w.document().markSaved();
    }

    void aPathPartlyOutOfTheArmsReachIsNotPlanned()
    {
        // A seventh session: a path drawn past the arm's reach, its IK "971/1000 solved, 29
        // unreachable", then Plan: "optimal", ending 5 cm short of the path's end, and the CLI said
        // "1000 solved". The plan now says why it cannot be made, and nothing is planned.
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        w.document().edit("far", [](Project& p) {
            PathSpec& s = p.robotCase<SerialArmCase>().scenario.pathSpec;
            s.centre = {0.3, 1.3};
            s.size = 0.3;
            s.count = 200;
        });
        QVERIFY(runAndWait(w, "solveIk"));
        QVERIFY(w.lastIk() && w.lastIk()->result.count(IkStatus::Unreachable) > 0);
        for (const char* plan : {"plan", "planIpopt"}) {
            QVERIFY(runAndWait(w, plan));
            QVERIFY2(w.statusSummary().contains("of the IK path's 200 points are out of the arm's reach (the first: point ") &&
                         w.statusSummary().contains("the plan would leave the path there"),
                     qPrintable(w.statusSummary()));
            QVERIFY(!w.lastPlan(PlannerKind::InteriorPoint) && !w.lastPlan(PlannerKind::Ipopt));
        }
        w.document().markSaved();
    }

    void anUndoBackOverARePlanBringsTheEarlierPlansBack()
    {
        // A seventh session: Compare filled the table, the start was moved and planned again, then
        // Undo: the table stayed empty and the newer plan showed stale over the older inputs (plans were
        // of one set of inputs, the older ones dropped). Undo now brings them back, current; Redo the newer.
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        activate(w, PlanarPkmCase::kKind);
        QVERIFY(runAndWait(w, "compare"));
        auto* table = w.findChild<QTableWidget*>("comparisonTable");
        QVERIFY(table && table->item(0, 2));
        const auto compared = w.lastPlan(PlannerKind::AugmentedLagrangian);
        w.document().edit("start", [](Project& p) { p.robotCase<PlanarPkmCase>().settings.start = Eigen::Vector2d(-0.6, -1.0); });
        QVERIFY(w.planIsStale());
        QVERIFY(runAndWait(w, "plan"));
        const auto moved = w.lastPlan(PlannerKind::InteriorPoint);
        QVERIFY(!w.planIsStale() && !table->item(0, 2) && moved);
        w.action("undo")->trigger();
        QVERIFY(!w.planIsStale());
        QCOMPARE(w.lastPlan(PlannerKind::AugmentedLagrangian), compared);
        QVERIFY2(table->item(0, 2) && table->item(0, 2)->text() == "optimal", "the Compare's table is back");
        QVERIFY2(w.statusSummary().contains("objective AL") && !w.statusSummary().contains("stale"), qPrintable(w.statusSummary()));
        QVERIFY(!w.plots().panel("Torques")->note().contains("stale"));
        w.action("redo")->trigger();
        QVERIFY(!w.planIsStale());
        QCOMPARE(w.lastPlan(PlannerKind::InteriorPoint), moved);
        QVERIFY(!table->item(0, 2));
        // A Compare of these inputs, undone while it runs: its three plans are one set for them (they
        // went to three, the last alone coming back), and the plans of the inputs on screen stay.
        w.action("compare")->trigger();
        w.action("undo")->trigger();
        QVERIFY(waitForRuns(w, 60000));
        QVERIFY(!w.planIsStale());
        QCOMPARE(w.lastPlan(PlannerKind::AugmentedLagrangian), compared);
        QVERIFY2(w.statusSummary().contains("planned for inputs an undo has left"), qPrintable(w.statusSummary()));
        w.action("redo")->trigger();
        QVERIFY(!w.planIsStale());
        QVERIFY2(table->item(0, 2) && table->item(0, 2)->text() == "optimal", "the Compare of the moved start is one, whole");
        QVERIFY(w.lastPlan(PlannerKind::AugmentedLagrangian) != compared);
        w.document().markSaved();
    }

    void anIkReadOutGoesWhenTheArmChangesUnderIt()
    {
        // A seventh session: link 1 length -100 mm (refused) left "point 0: error 1.57e-13 mm, ...",
        // the read-out of the IK of the arm before, beside "Cannot run: link 1 length must be > 0 m".
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        QVERIFY(runAndWait(w, "solveIk"));
        auto* readOut = w.findChild<QLabel*>("playerReadOut");
        QVERIFY2(readOut && readOut->text().startsWith("point 0: error"), qPrintable(readOut ? readOut->text() : QString()));
        QAbstractItemModel* links = w.findChild<QTableView*>("linkTable")->model();
        const QModelIndex length = links->index(0, widgets::LinkTableModel::Length);
        QVERIFY(links->setData(length, "-100", Qt::EditRole));
        QVERIFY(!w.action("plan")->isEnabled());
        QVERIFY2(readOut->text().isEmpty(), qPrintable(readOut->text()));
        // The IK's plots say they are of other inputs (they showed the last IK unmarked).
        for (const char* plot : {"Error and iterations", "Joint angles", "Manipulability"})
            QVERIFY2(w.plots().panel(plot)->note().startsWith("stale: the set-up changed since this IK"), plot);
        // Back to a length the IK follows: the read-out of its new IK, the plots current.
        QVERIFY(links->setData(length, "600", Qt::EditRole));
        QVERIFY(waitForRuns(w));
        QTRY_VERIFY2(readOut->text().startsWith("point 0: error"), qPrintable(readOut->text()));
        QVERIFY2(!w.plots().panel("Error and iterations")->note().startsWith("stale"), qPrintable(w.plots().panel("Error and iterations")->note()));
        // While waypoints are dragged the live IK (Newton, of the path under the mouse) is read where
        // the player is (the review of this change: the read-out went blank and the slider to 0).
        w.showAt(5);
        QVERIFY2(readOut->text().startsWith("point 5: error"), qPrintable(readOut->text()));
        auto* canvas = w.findChild<widgets::ArmCanvas*>();
        const QVector<QPointF> waypoints{{0.2, 0.6}, {0.5, 0.7}, {0.7, 0.4}};
        emit canvas->waypointsEdited(waypoints, true);
        emit canvas->waypointsEdited({{0.2, 0.6}, {0.5, 0.72}, {0.7, 0.4}}, true);
        QVERIFY2(readOut->text().startsWith("point 5: error"), qPrintable(readOut->text()));
        w.document().markSaved();
    }

    void aDrawnPathIsNamedForWhatItIs()
    {
        // A new user drew a path over arm-circle and saved: the CLI said "scenario arm-circle" over a
        // polyline. The name follows the path; a name of the user's own stays.
        QTemporaryDir dir;
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1400, 900);
        w.show();
        const auto scenario = [&w] { return w.document().project().robotCase<SerialArmCase>().scenario; };
        QCOMPARE(scenario().name, std::string("arm-circle"));
        auto* canvas = w.findChild<widgets::ArmCanvas*>();
        canvas->setTool(widgets::ArmCanvas::Tool::AddWaypoints);
        for (QPointF world : {QPointF(0.3, 0.8), QPointF(0.7, 0.6), QPointF(0.6, 0.2)})
            QTest::mouseClick(canvas, Qt::LeftButton, {}, canvas->toScreen(world).toPoint());
        QCOMPARE(scenario().name, std::string("drawn path"));
        QVERIFY2(scenario().description.starts_with("3 waypoints drawn in the window"), scenario().description.c_str());
        // Saved and read back as the CLI reads it.
        d.nextFile = dir.filePath("drawn.json");
        w.action("saveAs")->trigger();
        QCOMPARE(loadProject(d.nextFile.toStdString()).robotCase<SerialArmCase>().scenario.name, std::string("drawn path"));
        // The chooser's shapes are the seed's (its square was centred on the circle's centre, and its
        // IK another's than `variplan-cli solve arm-square`); a line is no built-in's.
        auto* chooser = w.findChild<QComboBox*>("pathChooser");
        for (const char* shape : {"square", "lozenge", "circle"}) {
            chooser->setCurrentIndex(chooser->findText(shape));
            emit chooser->activated(chooser->currentIndex());
            const ArmScenario seed = loadArmScenario(std::string("arm-") + shape);
            QCOMPARE(scenario().name, seed.name);
            QCOMPARE(scenario().description, seed.description);
            QCOMPARE(scenario().buildPath().points, seed.buildPath().points);
        }
        chooser->setCurrentIndex(chooser->findText("line"));
        emit chooser->activated(chooser->currentIndex());
        QCOMPARE(scenario().name, std::string("line path"));
        QCOMPARE(scenario().description, std::string("a line from (200, 800) mm to (800, 200) mm, 1000 points"));
        // Undo takes the name back with the path.
        w.action("undo")->trigger();
        QCOMPARE(scenario().name, std::string("arm-circle"));
        // A name of the user's own is kept over a new path.
        w.document().edit("name", [](Project& p) {
            p.robotCase<SerialArmCase>().scenario.name = "cell 4 weld seam";
            p.robotCase<SerialArmCase>().scenario.description = "theirs";
        });
        chooser->setCurrentIndex(chooser->findText("square"));
        emit chooser->activated(chooser->currentIndex());
        QCOMPARE(scenario().name, std::string("cell 4 weld seam"));
        QCOMPARE(scenario().description, std::string("theirs"));
        QVERIFY(waitForRuns(w));
        w.document().markSaved();
    }
};

QTEST_MAIN(TestGuiSecondSession)
#include "test_gui_second_session.moc"
