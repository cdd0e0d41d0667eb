// What a new user's session found (2026-12-24), as a user meets it: a plan is unsaved work (Open and
// Quit ask before losing it), a robot's plans are all of the inputs a save writes them with (none is
// refused when the file opens again), and the status bar's read-outs belong to what is on screen and
// to the run that gave them (the interior point's progress named so, no cursor position once the mouse
// left the canvas, no full progress bar for a robot that has not run or a run that was cancelled).

#include "ArmCanvas.h"
#include "PlotBoard.h"
#include "PlotPanel.h"
#include "CanvasView.h"
#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "RunStatusBar.h"
#include "StatusSummary.h"
#include "WindowDriver.h"
#include "robots/PlanarPkmCase.h"
#include "robots/FiveBarCase.h"
#include "robots/GoughStewartCase.h"
#include "robots/SerialArmCase.h"

#include <QAction>
#include <QLabel>
#include <QMouseEvent>
#include <QProgressBar>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

using namespace variplan;
using namespace variplan::gui;

class TestGuiSession : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aNewPlanIsUnsavedWorkUntilTheProjectIsSaved()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath("p.json");
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        d.nextFile = file;
        QVERIFY(w.saveProjectAs(file));
        QVERIFY(!w.document().isModified() && !w.isWindowModified());
        QVERIFY(runAndWait(w, "planIpopt"));
        QVERIFY2(w.document().isModified() && w.isWindowModified(), "the file lacks the plan: the title says so");
        // File > Open asks; cancelled, the plan stays (it was dropped without a word).
        d.unsavedAnswer = Dialogs::Unsaved::Cancel;
        w.action("open")->trigger();
        QVERIFY(w.lastPlan(PlannerKind::Ipopt));
        QCOMPARE(w.document().fileName(), file);
        // Quitting asks too; cancelled, the window stays.
        QVERIFY(!w.close());
        QVERIFY(w.isVisible());
        // Saved, nothing is left to lose.
        QVERIFY(w.saveProjectAs(file));
        QVERIFY(!w.document().isModified() && !w.isWindowModified());
        d.unsavedAnswer = Dialogs::Unsaved::Discard;
    }

    void aRobotsPlansAreAllOfTheInputsTheyAreSavedWith()
    {
        // An AL plan at N = 10, then Ipopt's at N = 12: the AL's was of other inputs and goes (a save
        // wrote it beside Ipopt's as if of N = 12, and the reopened file refused it).
        QTemporaryDir dir;
        const QString file = dir.filePath("two.json");
        {
            ScriptedDialogs d;
            MainWindow w(&d);
            w.show();
            useSmallPkm(w);
            QVERIFY(runAndWait(w, "planAl"));
            QVERIFY(w.lastPlan(PlannerKind::AugmentedLagrangian));
            w.document().edit("N", [](Project& p) { p.robotCase<PlanarPkmCase>().settings.intervals = 12; });
            QVERIFY(runAndWait(w, "planIpopt"));
            QVERIFY2(!w.lastPlan(PlannerKind::AugmentedLagrangian), "a plan of N = 10 is not one of N = 12");
            QVERIFY(w.lastPlan(PlannerKind::Ipopt) && !w.planIsStale());
            QVERIFY(w.saveProjectAs(file));
        }
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        QVERIFY(w.openProject(file));
        QVERIFY2(w.statusSummary().contains("Restored from the project without solving") && !w.statusSummary().contains("not restored"),
                 qPrintable(w.statusSummary()));
        QVERIFY(w.lastPlan(PlannerKind::Ipopt) && !w.lastPlan(PlannerKind::AugmentedLagrangian) && !w.planIsStale());
    }

    void theStatusBarsReadOutsBelongToWhatIsShown()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* view = qobject_cast<widgets::CanvasView*>(w.canvas());
        QVERIFY(view);
        auto* cursor = w.findChild<QLabel*>("cursorPosition");
        const QPointF screen = view->toScreen({0.1, -0.2});
        QMouseEvent move(QEvent::MouseMove, screen, view->mapToGlobal(screen), Qt::NoButton, Qt::NoButton, Qt::NoModifier);
        QApplication::sendEvent(view, &move);
        QCOMPARE(cursor->text(), QString("x 100.0 mm, y -200.0 mm"));
        QEvent leave(QEvent::Leave);
        QApplication::sendEvent(view, &leave);
        QVERIFY2(cursor->text().isEmpty(), qPrintable(cursor->text()));
        // A plan fills the bar; another robot, which has not run, shows an empty one.
        QVERIFY(runAndWait(w, "planIpopt"));
        auto* bar = w.statusBar()->findChild<QProgressBar*>();
        QVERIFY(bar && bar->value() == bar->maximum());
        w.document().edit("five-bar", [](Project& p) { p.activate(FiveBarCase::kKind); });
        QVERIFY2(bar->value() < bar->minimum() && bar->text().isEmpty(), qPrintable(bar->text()));
    }

    void aPlanThatFinishesUnderAnotherRobotSaysWhereItWent()
    {
        // Switched to the five-bar while the PKM plans: the five-bar's view stays its own (no plan of
        // the PKM's on it), the status line says the PKM was planned (it kept the run's last progress
        // line); back on the PKM, its plan is there.
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        w.action("planIpopt")->trigger();
        QVERIFY(w.runs().isRunning());
        w.document().edit("five-bar", [](Project& p) { p.activate(FiveBarCase::kKind); });  // before the run's end is delivered
        QTRY_VERIFY_WITH_TIMEOUT(!w.runs().isRunning(), 60000);
        QVERIFY2(w.statusSummary().contains("planned (Ipopt optimal") && w.statusSummary().endsWith("shown when it is the robot on screen"),
                 qPrintable(w.statusSummary()));
        QVERIFY(!w.shownRun());
        auto* bar = w.statusBar()->findChild<QProgressBar*>();
        QVERIFY2(bar->value() < bar->minimum(), "the five-bar has not run: its bar is empty");
        w.document().edit("pkm", [](Project& p) { p.activate(PlanarPkmCase::kKind); });
        QVERIFY(w.shownRun() && w.shownRun()->solver == PlannerKind::Ipopt);
        QVERIFY2(w.statusSummary().startsWith("Ipopt optimal: T = "), qPrintable(w.statusSummary()));
    }

    void theReadOutAndTheArmsColoursBelongToTheProjectOnScreen()
    {
        // The arm's IK read-out stayed under another robot's plan, and its points kept the colours of
        // the last project's IK after File > Open of another.
        QTemporaryDir dir;
        const QString file = dir.filePath("pkm.json");
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        QVERIFY(runAndWait(w, "planIpopt"));
        QVERIFY(w.saveProjectAs(file));
        w.document().edit("arm", [](Project& p) { p.activate(SerialArmCase::kKind); });
        QVERIFY(runAndWait(w, "solveIk"));
        auto* readOut = w.findChild<QLabel*>("playerReadOut");
        w.showAt(3);
        QVERIFY2(readOut->text().startsWith("point 3"), qPrintable(readOut->text()));
        auto* arm = qobject_cast<widgets::ArmCanvas*>(w.canvas());
        QVERIFY(arm && std::any_of(arm->pointColours().begin(), arm->pointColours().end(), [](QRgb c) { return c != 0; }));
        w.document().edit("pkm", [](Project& p) { p.activate(PlanarPkmCase::kKind); });
        QVERIFY2(readOut->text().startsWith("sample 0, t = 0.000 s"), qPrintable(readOut->text()));
        QVERIFY(w.openProject(file));  // opens on the PKM
        w.document().edit("arm", [](Project& p) { p.activate(SerialArmCase::kKind); });
        QVERIFY2(std::all_of(arm->pointColours().begin(), arm->pointColours().end(), [](QRgb c) { return c == 0; }),
                 "the arm's points are unsolved in this project");
    }

    void aPlanOfTheProjectBeforeAnOpenIsNotTheOpenedOnes()
    {
        // File > Open while a plan runs: the plan is of the project that went; the opened one has
        // no plan from it and nothing unsaved.
        QTemporaryDir dir;
        const QString file = dir.filePath("other.json");
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        w.document().edit("iota", [](Project& p) { p.robotCase<PlanarPkmCase>().settings.weights.iota = 2.0; });
        QVERIFY(w.saveProjectAs(file));
        w.document().edit("iota", [](Project& p) { p.robotCase<PlanarPkmCase>().settings.weights.iota = 1.0; });
        w.action("planIpopt")->trigger();
        QVERIFY(w.runs().isRunning());
        QVERIFY(w.openProject(file));
        QTRY_VERIFY_WITH_TIMEOUT(!w.runs().isRunning(), 60000);
        QApplication::processEvents();
        QVERIFY(!w.shownRun() && !w.lastPlan(PlannerKind::Ipopt));
        QVERIFY2(!w.document().isModified() && !w.isWindowModified(), "the opened file is as it is on disk");
    }

    void aRunUsesTheValueOnScreenAndRefusesTextThatIsNoNumber()
    {
        // Typed in a field, not entered (no Return, focus still there), then F6: the plan is of the
        // value typed (it was planned with the one the document still had, N = 10 under a field saying 12).
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* intervals = w.form("pkmPlanning")->editor("planar-pkm.planning.intervals");
        intervals->setFocus();
        intervals->selectAll();
        QTest::keyClicks(intervals, "12");
        QVERIFY(runAndWait(w, "plan"));
        QCOMPARE(w.document().project().robotCase<PlanarPkmCase>().settings.intervals, 12);
        QVERIFY(w.shownRun() && !w.planIsStale());
        QCOMPARE(static_cast<int>(w.shownRun()->result.z.size()), static_cast<int>(w.document().project().robotCase<PlanarPkmCase>().settings.intervals) * 7 + 4);
        // Text that is no number: the run does not start, the status line names the field.
        auto* mass = w.form("pkmRobot")->editor("planar-pkm.robot.leg_mass");
        QVERIFY(mass);
        const QString before = mass->text();
        mass->setFocus();
        mass->selectAll();
        QTest::keyClicks(mass, "abc");
        const auto planned = w.shownRun();
        w.action("plan")->trigger();
        QVERIFY2(w.statusSummary().startsWith("Cannot run: ") && w.statusSummary().contains("'abc' is not a number"), qPrintable(w.statusSummary()));
        QVERIFY(!w.runs().isRunning() && w.shownRun() == planned);
        QVERIFY(w.form("pkmRobot")->isMarked("planar-pkm.robot.leg_mass"));
        // The field's own undo brings the number back: the mark goes with the text.
        mass->undo();
        QCOMPARE(mass->text(), before);
        QVERIFY(!w.form("pkmRobot")->isMarked("planar-pkm.robot.leg_mass"));
        // Text that is no number in one field (left, not entered) and a number typed in another: the run
        // is refused before either is entered (entering the number first refreshed the other field
        // with the document's value, and the run started unwarned).
        mass->setFocus();
        mass->selectAll();
        QTest::keyClicks(mass, "x1");
        auto* payload = w.form("pkmRobot")->editor("planar-pkm.robot.end_effector_mass");  // met before the leg mass
        QVERIFY(payload);
        payload->setFocus();
        payload->selectAll();
        QTest::keyClicks(payload, "25");
        const double payloadBefore = w.document().project().robotCase<PlanarPkmCase>().pkm.endEffectorMass;
        // Leaving the field marked its text: the runs are greyed out with the field named, as for a
        // value out of range; F6 starts nothing.
        QVERIFY(!w.action("plan")->isEnabled() && !w.action("compare")->isEnabled());
        auto* validation = w.findChild<QLabel*>("validationStatus");
        QVERIFY2(validation && validation->text().contains("'x1' is not a number"), qPrintable(validation->text()));
        QTest::keyClick(payload, Qt::Key_F6);
        QVERIFY(!w.runs().isRunning());
        QCOMPARE(w.document().project().robotCase<PlanarPkmCase>().pkm.endEffectorMass, payloadBefore);
        // Typed and not left (the field keeps the focus, nothing marked yet): F6 checks every field
        // before it enters any, refuses, and the text stays as typed.
        mass->setFocus();
        mass->selectAll();
        QTest::keyClicks(mass, before);
        QTest::keyClick(mass, Qt::Key_Return);
        QVERIFY(w.action("plan")->isEnabled());
        mass->selectAll();
        QTest::keyClicks(mass, "y2");
        w.action("plan")->trigger();
        QVERIFY2(w.statusSummary().contains("'y2' is not a number"), qPrintable(w.statusSummary()));
        QVERIFY(!w.runs().isRunning());
        QCOMPARE(mass->text(), QString("y2"));
    }

    void theProgressLineNamesTheSolverAndACancelledRunFillsNoBar()
    {
        QStatusBar status;
        RunController runs;
        RunStatusBar bar(&status, runs, nullptr);
        PlanProgress p;
        p.solver = PlanProgress::Solver::InteriorPoint;
        p.kind = PlanProgress::Kind::InteriorPoint;
        p.inner = 7;
        p.objective = 1.5;
        emit runs.planProgress({p});
        QVERIFY2(bar.summary()->text().startsWith("interior point: iteration 7, objective 1.5"), qPrintable(bar.summary()->text()));
        p.solver = PlanProgress::Solver::Ipopt;
        emit runs.planProgress({p});
        QVERIFY(bar.summary()->text().startsWith("Ipopt: iteration 7"));
        p.solver = PlanProgress::Solver::AugmentedLagrangian;
        p.coarseIntervals = 10;
        emit runs.planProgress({p});
        QVERIFY(bar.summary()->text().startsWith("AL, continuation at N = 10: iteration 7"));
        auto* progress = status.findChild<QProgressBar*>();
        emit runs.finished(RunController::Kind::Plan, true, QString());
        QVERIFY2(progress->value() < progress->minimum() && progress->text().isEmpty(), qPrintable(progress->text()));  // not "0 %"
        emit runs.finished(RunController::Kind::Plan, false, QString());
        QCOMPARE(progress->value(), progress->maximum());
    }

    void aCancelledPlanSaysSoOnEveryPlotItDrew()
    {
        // The AL on the hexapod at N = 30 runs for seconds; cancelled early (as a rule in its
        // continuation's N = 10 level), the window draws the last iterate and every plot it drew says so,
        // the robot's own and the convergence too, stale or not (the stale mark's refresh after
        // showing the plan wiped the note, so the plots read as a finished plan).
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        w.document().edit("hexapod", [](Project& p) { p.activate(GoughStewartCase::kKind); });
        QVERIFY(waitForRuns(w));
        w.action("planAl")->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(w.plots().panel("Convergence")->pointCount(0) > 3, 20000);
        w.action("cancel")->trigger();
        QVERIFY(waitForRuns(w, 20000));
        const auto plan = w.lastPlan(PlannerKind::AugmentedLagrangian);
        QVERIFY(plan && plan->result.status == PlanStatus::Cancelled);
        QVERIFY2(w.statusSummary().contains("cancelled"), qPrintable(w.statusSummary()));
        const QStringList panels = QStringList{"Torques", "Power and energy", "Timing", "Convergence"} + w.activeRobot().planPlots();
        const auto notesSay = [&](const QString& text) {
            for (const QString& name : panels) {
                const QString note = w.plots().panel(name)->note();
                if (!note.contains(text)) return name + ": \"" + note + "\"";
            }
            return QString();
        };
        QVERIFY2(notesSay("partial: cancelled (last iterate)").isEmpty(), qPrintable(notesSay("partial: cancelled (last iterate)")));
        // An edit: stale and partial both; undone: partial again.
        w.document().edit("iota", [](Project& p) { p.robotCase<GoughStewartCase>().settings.weights.iota = 2.0; });
        QVERIFY(w.planIsStale());
        QVERIFY2(notesSay("stale").isEmpty() && notesSay("partial: cancelled").isEmpty(), qPrintable(notesSay("partial")));
        w.action("undo")->trigger();
        QVERIFY(!w.planIsStale());
        QVERIFY2(notesSay("partial: cancelled (last iterate)").isEmpty(), qPrintable(notesSay("partial")));
        QVERIFY(!w.plots().panel("Torques")->note().contains("stale"));
        // Its export asks, and marks the file cancelled, as the CLI names it NAME.cancelled.csv (it was
        // "# failed: cancelled (cancelled during ...)").
        QTemporaryDir dir;
        d.nextFile = dir.filePath("cancelled.csv");
        d.askAnswer = true;
        w.action("exportPlan")->trigger();
        // (The message says when it stopped, "cancelled during outer iteration 2", or just "cancelled"
        // when it stopped between the AL's levels.)
        QVERIFY2(d.questions.last().startsWith("The plan did not succeed: cancelled") && d.questions.last().endsWith("marked as cancelled?") &&
                     d.questions.last().count("cancelled") == 2,
                 qPrintable(d.questions.last()));
        QFile f(d.nextFile);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QString first = QString::fromUtf8(f.readLine());
        QVERIFY2(first.startsWith("# cancelled") && first.count("cancelled") == 1 && first.trimmed().endsWith("; the last iterate, not a plan"),
                 qPrintable(first));
        QVERIFY2(w.statusSummary().contains("plan CSV of a cancelled solve"), qPrintable(w.statusSummary()));
    }

    void aCancelledRunLeavesAFinishedPlanInPlace()
    {
        // A finished plan, then a Compare cancelled in its AL, of the same inputs and of edited ones:
        // the finished plan stays on the plots, the canvas and the exports (stale-marked after the
        // edit), its convergence drawn again, and the line says so (the cancelled run's last iterate
        // replaced it, and "partial results shown" said nothing of the loss).
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        w.document().edit("hexapod", [](Project& p) { p.activate(GoughStewartCase::kKind); });
        // N = 30: the AL's half a second (seconds under the sanitizers) leaves room to cancel in; a
        // Compare starts cold (Plan would warm-start from the finished plan and be done at once).
        w.document().edit("N", [](Project& p) { p.robotCase<GoughStewartCase>().settings.intervals = 30; });
        QVERIFY(waitForRuns(w));
        w.action("planAl")->trigger();
        QVERIFY(waitForRuns(w, 60000));
        const auto finished = w.lastPlan(PlannerKind::AugmentedLagrangian);
        QVERIFY(finished && finished->result.usable());
        const int points = w.plots().panel("Convergence")->pointCount(0);
        QVERIFY(points > 3);
        for (const bool edited : {false, true}) {
            if (edited) w.document().edit("iota", [](Project& p) { p.robotCase<GoughStewartCase>().settings.weights.iota = 2.0; });
            w.action("compare")->trigger();
            QTRY_VERIFY_WITH_TIMEOUT(w.plots().panel("Convergence")->pointCount(0) > 1, 20000);
            w.action("cancel")->trigger();
            QVERIFY(waitForRuns(w, 20000));
            const auto shown = w.lastPlan(PlannerKind::AugmentedLagrangian);
            QVERIFY2(shown == finished, shown ? shown->result.message.c_str() : "no AL plan");
            QVERIFY2(w.statusSummary().contains("Cancelled: AL's finished plan is kept"), qPrintable(w.statusSummary()));
            QCOMPARE(w.plots().panel("Convergence")->pointCount(0), points);
            const QString note = w.plots().panel("Torques")->note();
            QVERIFY2(!note.contains("partial") && note.contains("stale") == edited, qPrintable(note));
            QCOMPARE(w.planIsStale(), edited);
        }
    }
};

QTEST_MAIN(TestGuiSession)
#include "test_gui_session.moc"
