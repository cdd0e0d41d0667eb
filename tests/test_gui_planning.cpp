// Planning in the window, driven as a user drives it, offscreen: the AL and Ipopt from the Run menu
// and their comparison, re-plans warm-started from the last plan after an edit, and the hexapod
// opened, edited and planned. (The rest of the window: test_gui_workbench.)
#include "GuiTestSupport.h"
#include "GoughStewartCanvas.h"
#include "PlanarPkmCanvas.h"
#include "ArmCanvas.h"
#include "FiveBarCanvas.h"
#include "FieldForm.h"
#include "MainWindow.h"
#include "PlotPanel.h"
#include "WindowDriver.h"
#include "io/FileIo.h"
#include "model/GoughStewart.h"
#include "run/ProjectRuns.h"
#include "robots/FiveBarCase.h"
#include "robots/GoughStewartCase.h"
#include "robots/PlanarPkmCase.h"
#include "robots/SerialArmCase.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QWheelEvent>
#include <QLabel>
#include <QDockWidget>
#include <QSpinBox>
#include <QLineEdit>
#include <QProcess>
#include <QScrollArea>
#include <QScrollBar>
#include <QTabBar>
#include <QTableView>
#include <QTemporaryDir>
#include <QStatusBar>
#include <QtTest>
#include <cmath>
#include <qcustomplot.h>

using namespace variplan;
using namespace variplan::gui;

namespace {
}  // namespace

class TestGuiPlanning : public QObject {
    Q_OBJECT
private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QSettings().remove("planner/warmStartReplans");  // the default, whatever an earlier run left
    }

    void theWindowShowsOnlyTheActiveRobotsPartsAfterASwitch()
    {
        // The robot chooser lists the workbenches; choosing one shows its canvas, docks, plot tabs,
        // actions and player controls, and none of another robot's (robots/RobotWorkbench.h).
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* chooser = w.findChild<QComboBox*>("robotKind");
        QCOMPARE(chooser->count(), static_cast<int>(w.robots().size()));
        for (int i = 0; i < chooser->count(); ++i) QCOMPARE(chooser->itemText(i), w.robots()[static_cast<std::size_t>(i)]->title());
        auto dock = [&w](const QString& title) { return w.findChild<QDockWidget*>(title + " dock"); };
        auto armParts = [&] {
            return std::vector<bool>{dock("IK and trajectory")->isVisible(), dock("Error and iterations")->isVisible(),
                                     dock("Workers")->isVisible(), w.findChild<QComboBox*>("pathChooser")->isVisible(),
                                     w.findChild<QSpinBox*>("replayPace")->isVisible(), w.action("solveIk")->isVisible(),
                                     w.action("replay")->isVisible(), w.action("importCsv")->isVisible()};
        };
        QVERIFY(w.document().project().isActive<SerialArmCase>());
        for (const bool shown : armParts()) QVERIFY(shown);
        QVERIFY(!dock("Leg lengths")->isVisible());
        QCOMPARE(w.canvas(), static_cast<QWidget*>(w.findChild<widgets::ArmCanvas*>()));

        // The planar PKM, chosen as a user does: none of the arm's parts, its own shown.
        chooser->setCurrentIndex(1);
        emit chooser->activated(1);
        QVERIFY(w.document().project().isActive<PlanarPkmCase>());
        for (const bool shown : armParts()) QVERIFY(!shown);
        QVERIFY(w.findChild<widgets::PlanarPkmCanvas*>()->isVisible() && !w.findChild<widgets::ArmCanvas*>()->isVisible());
        QVERIFY(w.findChild<QTableView*>("passageTable")->isVisible());
        for (const char* tab : {"Torques", "Timing", "Manipulability", "Convergence"}) QVERIFY2(dock(tab)->isVisible(), tab);
        QVERIFY(!dock("Leg lengths")->isVisible());
        // The hexapod: its leg lengths tab; the View menu offers only what the robot has.
        chooser->setCurrentIndex(2);
        emit chooser->activated(2);
        QVERIFY(w.document().project().isActive<GoughStewartCase>());
        QVERIFY(dock("Leg lengths")->isVisible() && !dock("Error and iterations")->isVisible());
        QVERIFY(!dock("Error and iterations")->toggleViewAction()->isVisible() && dock("Leg lengths")->toggleViewAction()->isVisible());
        // Undo goes back robot by robot, the arm's parts with it.
        w.action("undo")->trigger();
        QVERIFY(w.document().project().isActive<PlanarPkmCase>());
        w.action("undo")->trigger();
        QVERIFY(w.document().project().isActive<SerialArmCase>());
        for (const bool shown : armParts()) QVERIFY(shown);
        QVERIFY(!dock("Leg lengths")->isVisible());
    }

    void aBreakdownInTheModelIsShownWithItsStage()
    {
        // The window shows why a plan failed: the stage, quantity and state of the first NaN (here a
        // poisoned kernel, planning/InjectedFault.h), not only "failed".
        qputenv("VARIPLAN_INJECT_NAN_HESSIAN_AT_STAGE", "3");
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        const bool ran = runAndWait(w, "planIpopt");
        qunsetenv("VARIPLAN_INJECT_NAN_HESSIAN_AT_STAGE");
        QVERIFY(ran);
        const auto run = w.lastPlan(PlannerKind::Ipopt);
        QVERIFY(run && !run->succeeded());
        QVERIFY2(w.statusSummary().contains("Ipopt failed") &&
                     w.statusSummary().contains("non-finite force Hessian at stage 3 of 10 of the planar PKM 'seed001-pkm': q = ("),
                 qPrintable(w.statusSummary()));
    }

    void planWithTheAlThenCompareWithIpopt()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        QVERIFY(runAndWait(w, "planAl"));
        QVERIFY(w.lastPlan(PlannerKind::AugmentedLagrangian));
        QVERIFY(runAndWait(w, "compare"));
        const auto al = w.lastPlan(PlannerKind::AugmentedLagrangian), ip = w.lastPlan(PlannerKind::Ipopt);
        QVERIFY(al && ip && al->succeeded() && ip->succeeded());
        QVERIFY(std::abs(al->result.objective - ip->result.objective) < 1e-3 * ip->result.objective);
        auto* c = w.plots().panel("Convergence");
        QVERIFY(c->pointCount(0) > 0 && c->pointCount(1) > 0);
        QVERIFY(w.statusSummary().contains("gap"));
        // The torque plot shows the AL's plan (the one shown, exported, drawn on the canvas) and, dashed
        // after its own series, the headless Ipopt plan's forces as the reference.
        const PlanRun headless = runPlan(w.document().project(), PlannerKind::Ipopt);
        auto* tp = w.plots().panel("Torques");
        QCOMPARE(w.shownRun(), al);
        QCOMPARE(tp->pointCount(0), 11);
        const int dof = static_cast<int>(headless.samples.front().tau.size());
        const int reference = tp->plot()->graphCount() - dof;  // the overlay's first series
        QVERIFY(tp->plot()->graph(reference)->name().contains("Ipopt"));
        for (int k = 0; k < 11; ++k) {
            QCOMPARE(tp->value(0, k), al->samples[static_cast<std::size_t>(k)].tau[0]);
            QCOMPARE(tp->value(reference, k), headless.samples[static_cast<std::size_t>(k)].tau[0]);
        }
        // An edit marks the plan stale.
        w.document().edit("iota", [](Project& p) { p.robotCase<PlanarPkmCase>().settings.weights.iota = 0.5; });
        QVERIFY(w.planIsStale());
    }

    void theInteriorPointPlansFromItsShortcutAndExportsWhatTheCliWrites()
    {
        // Plan the PKM with the AL, then with the default planner from its shortcut (F6), VariPlan's interior point:
        // the interior point's plan is the one shown (status line, torques, canvas), its iterations
        // are the Convergence plot's interior-point series ending at its objective, and its CSV is the
        // CLI's for the same project and solver.
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        QVERIFY(runAndWait(w, "planAl"));
        QVERIFY(w.action("planInteriorPoint")->isEnabled());
        QCOMPARE(w.action("planInteriorPoint")->shortcut(), QKeySequence(Qt::CTRL | Qt::Key_F6));
        // F6 plans with the project's planner, the menu naming it: the interior point, the default.
        QCOMPARE(w.action("plan")->shortcut(), QKeySequence(Qt::Key_F6));
        QVERIFY2(w.action("plan")->text().contains("interior point, the default"), qPrintable(w.action("plan")->text()));
        QTest::keyClick(&w, Qt::Key_F6);
        QVERIFY(waitForRuns(w));
        const auto run = w.lastPlan(PlannerKind::InteriorPoint);
        QVERIFY(run && run->succeeded());
        QVERIFY2(run->result.method.find("interior point") != std::string::npos, run->result.method.c_str());
        QVERIFY2(w.statusSummary().startsWith("interior point optimal"), qPrintable(w.statusSummary()));
        QCOMPARE(w.shownRun(), run);
        const auto al = w.lastPlan(PlannerKind::AugmentedLagrangian);
        QVERIFY(std::abs(run->result.objective - al->result.objective) < 1e-3 * al->result.objective);
        auto* tp = w.plots().panel("Torques");
        QCOMPARE(tp->pointCount(0), static_cast<int>(run->samples.size()));
        for (int k = 0; k < tp->pointCount(0); ++k) QCOMPARE(tp->value(0, k), run->samples[static_cast<std::size_t>(k)].tau[0]);
        auto* c = w.plots().panel("Convergence");
        QCOMPARE(c->pointCount(4), run->result.iterations + 1);  // one point per iterate, the start included
        QVERIFY(std::abs(c->value(4, c->pointCount(4) - 1) - run->result.objective) <= 1e-9 * run->result.objective);
        QVERIFY(c->plot()->graph(4)->name().contains("interior-point"));
        // The same plan from the command line.
        QTemporaryDir dir;
        const QString project = dir.filePath("planar-pkm.json"), plan = dir.filePath("gui-plan.csv");
        d.nextFile = project;
        w.action("saveAs")->trigger();
        QVERIFY(w.exportPlanCsv(plan));
        QProcess cli;
        cli.start(VARIPLAN_CLI, {"plan", project, "--solver", "interior-point", "--out", dir.filePath("cli-plan.csv")});
        QVERIFY(cli.waitForFinished(60000) && cli.exitCode() == 0);
        QCOMPARE(readFileText(plan.toStdString()), readFileText(dir.filePath("cli-plan.csv").toStdString()));
        // The AL chosen as the project's planner in the Solver options: F6 says so and plans with it;
        // an undo brings the default back.
        auto* planner = w.findChild<QComboBox*>("planner");
        QVERIFY(planner && planner->currentIndex() == 0 && planner->currentText().startsWith("interior point"));
        planner->setCurrentIndex(1);
        emit planner->activated(1);
        QVERIFY(w.document().project().planner.solver == PlannerKind::AugmentedLagrangian);
        QVERIFY2(w.action("plan")->text().contains("AL, the project's planner"), qPrintable(w.action("plan")->text()));
        w.action("undo")->trigger();
        QCOMPARE(planner->currentIndex(), 0);
        QVERIFY(w.action("plan")->text().contains("interior point, the default"));
        w.action("redo")->trigger();
        QTest::keyClick(&w, Qt::Key_F6);
        QVERIFY(waitForRuns(w));
        QCOMPARE(w.shownRun(), w.lastPlan(PlannerKind::AugmentedLagrangian));
        QVERIFY(w.statusSummary().startsWith("AL "));
        w.document().markSaved();
    }

    void theConvergencePlotMarksTheContinuationLevels()
    {
        // At N = 30 the AL with its DDP inner loop solves N = 10 first (the default continuation):
        // the convergence plot shows both levels' iterations, one dotted line labelled at each
        // level's start; at N = 10 (no coarser level) none.
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        w.document().edit("inner", [](Project& p) { p.planner.al.innerSolver = AugmentedLagrangianOptions::InnerSolver::Stagewise; });
        auto labels = [&] {
            QStringList l;
            QCustomPlot* plot = w.plots().panel("Convergence")->plot();
            for (int i = 0; i < plot->itemCount(); ++i)
                if (auto* t = qobject_cast<QCPItemText*>(plot->item(i)); t && t->property("levelMark").toBool()) l << t->text();
            return l;
        };
        QVERIFY(runAndWait(w, "planAl"));
        QCOMPARE(labels(), QStringList());
        w.document().edit("intervals", [](Project& p) { p.robotCase<PlanarPkmCase>().settings.intervals = 30; });
        QVERIFY(runAndWait(w, "planAl"));
        const auto run = w.lastPlan(PlannerKind::AugmentedLagrangian);
        QVERIFY2(run->result.method.find("10 -> 30") != std::string::npos, run->result.method.c_str());
        QCOMPARE(labels(), (QStringList{"N = 10", "finest level"}));
        auto* c = w.plots().panel("Convergence");
        QVERIFY(c->pointCount(0) > 0);
        QCOMPARE(c->value(0, c->pointCount(0) - 1), run->result.objective);  // the last point is the plan's
    }

    void aRePlanAfterAnEditStartsFromTheLastPlan()
    {
        // Plan the PKM with the AL, change the time weight a little, plan again: the second run
        // starts from the first plan (the status line says so) and needs far fewer inner
        // iterations than the same plan from the kinematic start; unticking the Run menu's choice
        // plans cold again.
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        QAction* warm = w.action("warmStartReplans");
        QVERIFY(warm && warm->isCheckable() && warm->isChecked());  // on by default
        QVERIFY(runAndWait(w, "planAl"));
        QVERIFY(!w.lastPlan(PlannerKind::AugmentedLagrangian)->warmStarted);  // nothing to start from yet
        QVERIFY(!w.statusSummary().contains("warm start"));
        w.document().edit("iota", [](Project& p) { p.robotCase<PlanarPkmCase>().settings.weights.iota = 1.1; });
        QVERIFY(runAndWait(w, "planAl"));
        const auto warmRun = w.lastPlan(PlannerKind::AugmentedLagrangian);
        QVERIFY(warmRun->warmStarted && warmRun->succeeded());
        QVERIFY2(w.statusSummary().contains("warm start"), qPrintable(w.statusSummary()));
        const PlanRun cold = runPlan(w.document().project(), PlannerKind::AugmentedLagrangian);
        QVERIFY2(warmRun->result.innerIterations * 3 < cold.result.innerIterations,  // measured 22 vs 251
                 qPrintable(QString("%1 warm vs %2 cold").arg(warmRun->result.innerIterations).arg(cold.result.innerIterations)));
        QVERIFY(std::abs(warmRun->result.objective - cold.result.objective) <= 1e-6 * cold.result.objective);
        // Off: the same plan from the kinematic start, as the CLI's.
        warm->trigger();
        QVERIFY(!warm->isChecked());
        QVERIFY(runAndWait(w, "planAl"));
        const auto coldRun = w.lastPlan(PlannerKind::AugmentedLagrangian);
        QVERIFY(!coldRun->warmStarted);
        QCOMPARE(coldRun->result.innerIterations, cold.result.innerIterations);
        QVERIFY(!w.statusSummary().contains("warm start"));
        // A different N cannot reuse the plan: cold, even when asked.
        warm->trigger();
        w.document().edit("N", [](Project& p) { p.robotCase<PlanarPkmCase>().settings.intervals = 12; });
        QVERIFY(runAndWait(w, "planAl"));
        QVERIFY(!w.lastPlan(PlannerKind::AugmentedLagrangian)->warmStarted);
    }

    void theHexapodOpensEditsAndPlansInTheWindow()
    {
        // A hexapod scenario saved by the CLI opens in the window: its editors and canvas show, a
        // pose edit in the table is one undo step, and an Ipopt plan fills the leg plots and colours
        // the legs by force.
        QTemporaryDir dir;
        const QString file = dir.filePath("gough-stewart.json");
        QProcess cli;
        cli.start(VARIPLAN_CLI, {"export-scenario", "seed001-hexapod", file});
        QVERIFY(cli.waitForFinished(60000) && cli.exitCode() == 0);
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1400, 900);
        w.show();
        d.nextFile = file;
        w.action("open")->trigger();
        QVERIFY2(d.errors.isEmpty(), qPrintable(d.errors.join('\n')));
        QVERIFY(w.document().project().isActive<GoughStewartCase>());
        QVERIFY(w.findChild<widgets::GoughStewartCanvas*>()->isVisible() && !w.findChild<widgets::PlanarPkmCanvas*>()->isVisible());
        QVERIFY(w.findChild<QCheckBox*>("hexapodFriction")->isVisible() && !w.findChild<QCheckBox*>("pkmFriction")->isVisible());
        QTableView* poses = w.findChild<QTableView*>("poseTable");
        QVERIFY(poses && poses->isVisible());
        QCOMPARE(poses->model()->rowCount(), 3);  // start, target, one passage
        // Target z (mm) edited in the table: the document holds metres; undo brings it back.
        const double z = w.document().project().robotCase<GoughStewartCase>().settings.target[2];
        QVERIFY(poses->model()->setData(poses->model()->index(1, 2), "1120", Qt::EditRole));
        QCOMPARE(w.document().project().robotCase<GoughStewartCase>().settings.target[2], 1.12);
        w.action("undo")->trigger();
        QCOMPARE(w.document().project().robotCase<GoughStewartCase>().settings.target[2], z);
        // A pose outside the box is marked in its row.
        QVERIFY(poses->model()->setData(poses->model()->index(0, 0), "900", Qt::EditRole));
        QVERIFY(poses->model()->data(poses->model()->index(0, 0), Qt::ToolTipRole).toString().contains("pose box"));
        QVERIFY(!w.action("planIpopt")->isEnabled());
        // The status bar names it as a word, with the coordinate and the box's bounds (a user read
        // "gough-stewart.planning.start lies outside the pose box" with neither).
        const QString issue = w.findChild<QLabel*>("validationStatus")->toolTip();
        QVERIFY2(issue.startsWith("Cannot run: Start lies outside the pose box (x = 0.9 m not in -0.") &&
                     issue.endsWith("(gough-stewart.planning.start)"),
                 qPrintable(issue));
        w.action("undo")->trigger();
        QVERIFY(w.action("planIpopt")->isEnabled());
        // The singularity cost's form: the paper's integrated one by default, per sample on choice.
        auto* form = w.findChild<QComboBox*>("hexapodDeltaForm");
        QVERIFY(form && form->isVisible() && form->currentIndex() == 0);
        form->setCurrentIndex(1);
        emit form->activated(1);
        QVERIFY(w.document().project().robotCase<GoughStewartCase>().settings.weights.deltaForm == TimeEnergyWeights::SingularityForm::PerSample);
        w.action("undo")->trigger();
        QVERIFY(w.document().project().robotCase<GoughStewartCase>().settings.weights.deltaForm == TimeEnergyWeights::SingularityForm::Integrated);
        QCOMPARE(form->currentIndex(), 0);
        // Plan (Ipopt, a short N) and look at the plots and the canvas.
        w.document().edit("N", [](Project& p) { p.robotCase<GoughStewartCase>().settings.intervals = 8; });
        QVERIFY(runAndWait(w, "planIpopt"));
        auto* legs = w.plots().panel("Leg lengths");
        QCOMPARE(legs->pointCount(0), 9);
        QCOMPARE(legs->pointCount(5), 9);
        const auto run = w.lastPlan(PlannerKind::Ipopt);
        QVERIFY(run && run->robot == GoughStewartCase::kKind);
        QCOMPARE(legs->value(2, 0), legLengths(w.document().project().robotCase<GoughStewartCase>().hexapod, Vector6d(run->samples[0].p))[2] * 1e3);
        QCOMPARE(w.plots().panel("Torques")->pointCount(5), 9);
        w.showAt(4);
        QVERIFY(w.findChild<widgets::GoughStewartCanvas*>()->showsForces());
        QVERIFY((w.findChild<widgets::GoughStewartCanvas*>()->pose() - Vector6d(run->samples[4].p)).norm() == 0.0);
        // The oblique view turns when dragged.
        const double before = w.findChild<widgets::GoughStewartCanvas*>()->azimuth();
        const QPoint c = w.findChild<widgets::GoughStewartCanvas*>()->viewRect(widgets::GoughStewartCanvas::View::Oblique).center().toPoint();
        QTest::mousePress(w.findChild<widgets::GoughStewartCanvas*>(), Qt::LeftButton, {}, c);
        QMouseEvent move(QEvent::MouseMove, QPointF(c + QPoint(40, 0)), QPointF(w.findChild<widgets::GoughStewartCanvas*>()->mapToGlobal(c + QPoint(40, 0))),
                         Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(w.findChild<widgets::GoughStewartCanvas*>(), &move);
        QTest::mouseRelease(w.findChild<widgets::GoughStewartCanvas*>(), Qt::LeftButton, {}, c + QPoint(40, 0));
        QVERIFY(std::abs(w.findChild<widgets::GoughStewartCanvas*>()->azimuth() - before - 0.4) < 1e-9);
        w.document().markSaved();
    }

    void theWheelChangesOnlyAFocusedComboAndShortcutsWorkFromATextField()
    {
        // A wheel over an editor panel's combo box it merely passes over changes nothing (it used to
        // switch the work sharing and start a re-solve); once the user clicked it, the wheel is its.
        QTemporaryDir dir;
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QApplication::setActiveWindow(&w);
        auto* scheme = w.findChild<QComboBox*>("scheme");
        QVERIFY(scheme && scheme->isVisible() && !scheme->hasFocus());
        const int before = scheme->currentIndex(), steps = w.document().undoStack()->index();
        auto wheel = [](QWidget* target) {
            const QPointF at(target->width() / 2.0, target->height() / 2.0);
            QWheelEvent e(at, target->mapToGlobal(at), QPoint(), QPoint(0, -120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
            QApplication::sendEvent(target, &e);
        };
        wheel(scheme);
        QCOMPARE(scheme->currentIndex(), before);
        QCOMPARE(w.document().undoStack()->index(), steps);
        scheme->setFocus();
        wheel(scheme);
        QVERIFY(scheme->currentIndex() != before);
        // Ctrl+E exports the joints with a text field focused (the field used to take it as "end of line":
        // under xcb, whose key bindings give it Ctrl+E; without the guard this fails there, checked with
        // xvfb-run and QT_QPA_PLATFORM=xcb -- the offscreen platform's bindings leave Ctrl+E alone).
        QVERIFY(runAndWait(w, "solveIk"));
        auto* points = w.form("ik")->editor("serial-arm.path.points");
        points->setFocus();
        QVERIFY(points->hasFocus());
        d.nextFile = dir.filePath("joints.csv");
        QTest::keyClick(points, Qt::Key_E, Qt::ControlModifier);
        QVERIFY2(QFile::exists(d.nextFile), "Ctrl+E in a text field did not export");
        // The field keeps its own editing keys: Ctrl+A selects its text.
        QTest::keyClick(points, Qt::Key_A, Qt::ControlModifier);
        QCOMPARE(points->selectedText(), points->text());
        w.document().markSaved();
    }

    void theLayoutSurvivesASmallWindowAndResets()
    {
        // Squeezed to 800 x 600 and grown back, the editors keep a usable width; a closed dock comes
        // back with View > Reset layout.
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1600, 1000);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* robot = w.findChild<QDockWidget*>("Robot dock");
        w.resize(800, 600);
        QApplication::processEvents();
        QVERIFY2(robot->width() >= 260, qPrintable(QString::number(robot->width())));
        w.resize(1600, 1000);
        QApplication::processEvents();
        QVERIFY(robot->width() >= 260);
        robot->close();
        QVERIFY(!robot->isVisible());
        w.action("resetLayout")->trigger();
        QApplication::processEvents();
        QVERIFY(robot->isVisible());
        QVERIFY(w.findChild<QDockWidget*>("IK and trajectory dock")->isVisible());  // the arm's, the active robot
        QVERIFY(!w.findChild<QDockWidget*>("Leg lengths dock")->isVisible());      // not another robot's
    }

    void everyRobotIsUsableAt1280x720()
    {
        // A laptop's screen: with each robot active the canvas keeps a working area, the editor
        // docks a usable width and the plot docks a readable height, and the status line shows.
        // VARIPLAN_TEST_PICTURES=DIR keeps a picture of each (to look at).
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1280, 720);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QCOMPARE(w.size(), QSize(1280, 720));
        w.action("resetLayout")->trigger();  // the default layout at this size (not one an earlier test saved)
        for (const auto& robot : w.robots()) {
            w.document().edit("robot", [&](Project& p) { p.activate(robot->kind()); });
            QApplication::processEvents();
            const QString name = QString::fromStdString(robot->kind());
            if (const QByteArray dir = qgetenv("VARIPLAN_TEST_PICTURES"); !dir.isEmpty())
                w.grab().save(QString::fromLocal8Bit(dir) + "/window-1280x720-" + name + ".png");
            QVERIFY2(w.canvas()->isVisible() && w.canvas()->width() >= 400 && w.canvas()->height() >= 250,
                     qPrintable(QString("%1: canvas %2 x %3").arg(name).arg(w.canvas()->width()).arg(w.canvas()->height())));
            int docks = 0;
            for (QDockWidget* dock : w.findChildren<QDockWidget*>()) {
                if (!dock->isVisible() || dock->isFloating()) continue;
                ++docks;
                const Qt::DockWidgetArea area = w.dockWidgetArea(dock);
                if (area == Qt::LeftDockWidgetArea || area == Qt::RightDockWidgetArea) {
                    QVERIFY2(dock->width() >= 240, qPrintable(QString("%1: %2 is %3 px wide").arg(name, dock->objectName()).arg(dock->width())));
                    // Numbers shown whole where they are short ("-700", not "700" beside "= -0.7 m").
                    for (QLineEdit* edit : dock->findChildren<QLineEdit*>())
                        if (edit->isVisible() && edit->text().size() <= 7 && !edit->text().isEmpty())
                            QVERIFY2(edit->fontMetrics().horizontalAdvance(edit->text()) <= edit->contentsRect().width() - 4,
                                     qPrintable(QString("%1: %2 shows '%3' in %4 px").arg(name, edit->objectName(), edit->text()).arg(edit->width())));
                    // The editors fit the dock's width: nothing cut behind a horizontal scroll bar.
                    if (auto* scroll = qobject_cast<QScrollArea*>(dock->widget()))
                        QVERIFY2(scroll->widget()->width() <= scroll->viewport()->width() && !scroll->horizontalScrollBar()->isVisible(),
                                 qPrintable(QString("%1: %2's editors are %3 px wide in %4 px").arg(name, dock->objectName())
                                                .arg(scroll->widget()->width()).arg(scroll->viewport()->width())));
                } else
                    QVERIFY2(dock->height() >= 140, qPrintable(QString("%1: %2 is %3 px high").arg(name, dock->objectName()).arg(dock->height())));
            }
            QVERIFY2(docks >= 3, qPrintable(name));
            QVERIFY(w.statusBar()->isVisible());
        }
        // Narrower than the dozen plot tabs: they keep their whole titles, with scroll buttons.
        w.resize(1000, 680);
        QApplication::processEvents();
        int bars = 0;
        for (QTabBar* bar : w.findChildren<QTabBar*>()) {
            if (!bar->isVisible()) continue;
            ++bars;
            for (int t = 0; t < bar->count(); ++t)
                QVERIFY2(bar->tabRect(t).width() >= bar->fontMetrics().horizontalAdvance(bar->tabText(t)),
                         qPrintable(QString("tab '%1' cut to %2 px").arg(bar->tabText(t)).arg(bar->tabRect(t).width())));
        }
        QVERIFY(bars >= 1);
        w.document().markSaved();
    }

    void theFiveBarIsChosenEditedDraggedPlannedAndExportsWhatTheCliWrites()
    {
        // The fourth robot through the window alone: chosen in the robot chooser, its canvas and
        // editors shown, a field edited, a passage dragged on the canvas (one undo step), planned
        // with the AL and Ipopt, its margins plotted, and its plan CSV the CLI's, byte for byte.
        QTemporaryDir dir;
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* chooser = w.findChild<QComboBox*>("robotKind");
        const int index = chooser->findText("Planar five-bar", Qt::MatchStartsWith);
        QVERIFY(index >= 0);
        chooser->setCurrentIndex(index);
        emit chooser->activated(index);
        QVERIFY(w.document().project().isActive<FiveBarCase>());
        auto* canvas = w.findChild<widgets::FiveBarCanvas*>();
        QVERIFY(canvas && canvas->isVisible() && w.canvas() == canvas);
        QVERIFY(w.findChild<QComboBox*>("fiveBarWorkingMode")->isVisible() && !w.findChild<QCheckBox*>("pkmFriction")->isVisible());
        QVERIFY(canvas->shadedFraction(1) == 0.0 && canvas->shadedFraction(2) == 0.0);  // the built-in box is clear of both
        // A wider type-2 margin shades the part of the box it forbids; undone, the box is clear again.
        auto* type2 = w.form("fiveBarPlanning")->editor("five-bar.planning.type2_margin");
        type2->setFocus();
        type2->selectAll();
        QTest::keyClicks(type2, "0.3");
        QTest::keyClick(type2, Qt::Key_Return);
        QVERIFY2(canvas->shadedFraction(2) > 0.01, qPrintable(QString::number(canvas->shadedFraction(2))));
        w.action("undo")->trigger();
        QCOMPARE(canvas->shadedFraction(2), 0.0);
        // The end-effector mass, typed in kg.
        auto* mass = w.form("fiveBarRobot")->editor("five-bar.robot.end_effector_mass");
        mass->setFocus();
        mass->selectAll();
        QTest::keyClicks(mass, "0.8");
        QTest::keyClick(mass, Qt::Key_Return);
        QCOMPARE(w.document().project().robotCase<FiveBarCase>().bar.endEffectorMass, 0.8);
        // A length that leaves the task out of reach is marked and blocks planning.
        auto* distal = w.form("fiveBarRobot")->editor("five-bar.robot.distal_length");
        distal->setFocus();
        distal->selectAll();
        QTest::keyClicks(distal, "90");
        QTest::keyClick(distal, Qt::Key_Return);
        QVERIFY(!w.action("planAl")->isEnabled());
        // It names the field by its label (the JSON key stood in the line), cut with "..." where it is
        // cut (it was clipped mid-word), and its tooltip has the whole line with the lengths.
        auto* validation = w.findChild<QLabel*>("validationStatus");
        QVERIFY2(validation->text().startsWith("Cannot run: passage 1 position is out of leg 1's reach") &&
                     !validation->text().contains("five-bar.") && validation->text().endsWith(QChar(0x2026)),
                 qPrintable(validation->text()));
        QVERIFY2(validation->toolTip().endsWith("l1 + l2 = 0.29 m (l1, l2: the proximal and distal lengths) (five-bar.planning.passages[0].position)"),
                 qPrintable(validation->toolTip()));
        w.action("undo")->trigger();
        QVERIFY(w.action("planAl")->isEnabled());
        // The passage dragged 20 mm down on the canvas: one undo step.
        const int steps = w.document().undoStack()->index();
        const QPointF from = canvas->toScreen({0.0, 0.28}), to = canvas->toScreen({0.0, 0.26});
        QTest::mousePress(canvas, Qt::LeftButton, {}, from.toPoint());
        for (int k = 1; k <= 5; ++k) {
            const QPointF at = from + (to - from) * k / 5.0;
            QMouseEvent move(QEvent::MouseMove, at, canvas->mapToGlobal(at), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(canvas, &move);
        }
        QTest::mouseRelease(canvas, Qt::LeftButton, {}, to.toPoint());
        QCOMPARE(w.document().undoStack()->index(), steps + 1);
        QVERIFY(std::abs(w.document().project().robotCase<FiveBarCase>().settings.passages[0].position[1] - 0.26) < 2e-3);
        QVERIFY(runAndWait(w, "compare"));
        const auto al = w.lastPlan(PlannerKind::AugmentedLagrangian), ipopt = w.lastPlan(PlannerKind::Ipopt);
        QVERIFY(al && ipopt && al->succeeded() && ipopt->succeeded() && al->robot == FiveBarCase::kKind);
        QVERIFY(std::abs(al->result.objective - ipopt->result.objective) < 1e-4 * ipopt->result.objective);
        // Its plots: torques labelled as joint torques, its margins above their bounds.
        QVERIFY(w.plots().panel("Torques")->plot()->yAxis->label().contains("joint torque"));
        auto* margins = w.plots().panel("Manipulability");
        QCOMPARE(margins->pointCount(0), static_cast<int>(ipopt->samples.size()));
        for (int k = 0; k < margins->pointCount(2); ++k) QVERIFY(margins->value(2, k) >= 0.1 - 1e-6);
        w.showAt(10);
        QCOMPARE(canvas->pose(), QPointF(w.shownRun()->samples[10].p[0], w.shownRun()->samples[10].p[1]));  // the AL's, as the canvas shows
        const QString project = dir.filePath("five-bar.json"), plan = dir.filePath("gui-plan.csv");
        d.nextFile = project;
        w.action("saveAs")->trigger();
        QVERIFY(w.exportPlanCsv(plan));
        QProcess cli;
        cli.start(VARIPLAN_CLI, {"plan", project, "--solver", "al", "--out", dir.filePath("cli-plan.csv")});  // the AL, as the window shows
        QVERIFY(cli.waitForFinished(60000) && cli.exitCode() == 0);
        QCOMPARE(readFileText(plan.toStdString()), readFileText(dir.filePath("cli-plan.csv").toStdString()));
        QVERIFY(readFileText(plan.toStdString()).rfind("k,t,h,x,y", 0) == 0);
        w.document().markSaved();
    }

    void theArmIsTimedAlongItsPathAndExportsWhatTheCliWrites()
    {
        // A user picks "along the path" for the arm, solves the IK and plans: the end effector stays
        // on the path, the path-speed plot shows s-dot under the velocity limit curve, and the plan
        // CSV is the CLI's, byte for byte.
        QTemporaryDir dir;
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1400, 900);
        w.show();
        auto* timing = w.findChild<QComboBox*>("armTiming");
        auto* objective = w.findChild<QComboBox*>("armPathObjective");
        auto* fast = w.findChild<QCheckBox*>("armReachabilityOnly");
        QVERIFY(timing && timing->isVisible() && objective && fast);
        QVERIFY(!objective->isEnabled() && !fast->isEnabled());  // through passages: the path timing's choices are greyed out
        timing->setCurrentIndex(1);
        emit timing->activated(1);
        QVERIFY(w.document().project().robotCase<SerialArmCase>().planning.timing == ArmTiming::AlongPath);
        QVERIFY(objective->isEnabled() && !fast->isEnabled());  // the fast mode is time-optimal only
        // The joint-space plan's N and passages do nothing along the path: greyed out.
        auto* intervals = w.findChild<QLineEdit*>("serial-arm-planning.intervals");
        QVERIFY(intervals && !intervals->isEnabled());
        objective->setCurrentIndex(1);
        emit objective->activated(1);
        QVERIFY(fast->isEnabled());
        // Greyed out while it has the focus, the switch does not hand it to a text field (which
        // would take Ctrl+Z for its own undo): Ctrl+Z still undoes the document.
        QApplication::setActiveWindow(&w);
        fast->setFocus();
        objective->setCurrentIndex(0);
        emit objective->activated(0);
        QVERIFY(w.document().project().robotCase<SerialArmCase>().planning.pathObjective == PathObjective::TimeEnergy && !fast->isEnabled());
        QVERIFY(!qobject_cast<QLineEdit*>(QApplication::focusWidget()));
        QTest::keyClick(&w, Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(w.document().project().robotCase<SerialArmCase>().planning.pathObjective == PathObjective::TimeOptimal);
        QTest::keyClick(&w, Qt::Key_Y, Qt::ControlModifier);
        QVERIFY(w.document().project().robotCase<SerialArmCase>().planning.pathObjective == PathObjective::TimeEnergy);
        QVERIFY(runAndWait(w, "solveIk"));
        QVERIFY(runAndWait(w, "planAl"));
        const auto run = w.lastPlan(PlannerKind::AugmentedLagrangian);
        QVERIFY(run && run->succeeded() && run->alongPath());
        QVERIFY2(run->pathOffset < 1e-5, qPrintable(QString::number(run->pathOffset)));
        QCOMPARE(run->samples.size(), w.document().project().robotCase<SerialArmCase>().scenario.pathSpec.count);
        auto* speed = w.plots().panel("Timing");
        QCOMPARE(speed->pointCount(0), static_cast<int>(run->samples.size()));
        QVERIFY(speed->plot()->xAxis->label().contains("path length"));
        for (int i : {100, 500})
            QVERIFY(speed->value(0, i) <= speed->value(1, i) * (1 + 1e-9));  // under the velocity limit curve
        QVERIFY(w.statusSummary().contains("T ="));
        QVERIFY(speed->plot()->graph(0)->name().contains("barrier"));  // the legend names what timed it
        const QString project = dir.filePath("along.json"), plan = dir.filePath("gui-plan.csv");
        d.nextFile = project;
        w.action("saveAs")->trigger();
        QVERIFY(w.exportPlanCsv(plan));
        QProcess cli;
        cli.start(VARIPLAN_CLI, {"plan", project, "--out", dir.filePath("cli-plan.csv")});
        QVERIFY(cli.waitForFinished(60000) && cli.exitCode() == 0);
        QCOMPARE(readFileText(plan.toStdString()), readFileText(dir.filePath("cli-plan.csv").toStdString()));
        // Compare (F7) along the path: the barrier method against Ipopt on the same problem.
        QVERIFY(runAndWait(w, "compare"));
        const auto barrier = w.lastPlan(PlannerKind::AugmentedLagrangian), reference = w.lastPlan(PlannerKind::Ipopt);
        QVERIFY(barrier && reference && barrier->alongPath() && reference->alongPath());
        QVERIFY(std::abs(barrier->result.objective - reference->result.objective) < 1e-6 * reference->result.objective);
        // The choice is kept in the project file.
        QVERIFY(loadProject(project.toStdString()).robotCase<SerialArmCase>().planning.timing == ArmTiming::AlongPath);
        // F9 along the path: the dialog offers the torque limit first among the sensitivities; the
        // Pareto front over iota, then the sensitivity to the torque limit, its axis saying so; a
        // higher limit is never slower.
        QVERIFY(runDefaultStudies(w));
        auto* sensitivity = w.plots().panel("Sensitivity");
        QVERIFY2(sensitivity->plot()->xAxis->label().contains("torque limit"), qPrintable(sensitivity->plot()->xAxis->label()));
        QCOMPARE(sensitivity->pointCount(1), 6);
        for (int i = 1; i < 6; ++i) QVERIFY(sensitivity->value(1, i) <= sensitivity->value(1, i - 1));
        QCOMPARE(w.plots().panel("Pareto front")->pointCount(0), 8);
        QVERIFY(w.statusSummary().contains("torque limit"));
        // TOPP-RA alone: the legends and the status line say so.
        w.document().edit("fast", [](Project& p) {
            p.robotCase<SerialArmCase>().planning.pathObjective = PathObjective::TimeOptimal;
            p.robotCase<SerialArmCase>().planning.reachabilityOnly = true;
        });
        QVERIFY(runAndWait(w, "planAl"));
        QVERIFY2(w.statusSummary().startsWith("TOPP-RA"), qPrintable(w.statusSummary()));
        QVERIFY(speed->plot()->graph(0)->name().contains("TOPP-RA"));
        // An edit that brings another path solves its IK again at once; a plan asked for while it
        // solves waits for it and times the new path, not the old one.
        w.document().edit("Path", [](Project& p) { p.robotCase<SerialArmCase>().scenario.pathSpec.type = "square"; });
        QVERIFY(w.runs().isRunning() && w.runs().kind() == RunController::Kind::Ik);
        w.action("planAl")->trigger();
        QVERIFY2(w.statusSummary().contains("the plan starts when it is in"), qPrintable(w.statusSummary()));
        QVERIFY(waitForRuns(w));
        QVERIFY(w.lastIk() && ikMatchesProject(*w.lastIk(), w.document().project()) && w.shownRun() && !w.planIsStale());
        QVERIFY2(w.statusSummary().startsWith("TOPP-RA"), qPrintable(w.statusSummary()));
        w.document().markSaved();
    }
};

QTEST_MAIN(TestGuiPlanning)
#include "test_gui_planning.moc"
