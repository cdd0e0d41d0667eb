// What the second user's session left (2026-12-24), mended as a user meets it: the arm on screen
// always shows the IK of its inputs (after an Open on another robot, after its IK method or a
// solver field changed), a plan asked for while that IK solves waits for it, a plan of another
// robot is not cancelled for it; text that is no number greys out the runs; exported plots keep
// their legends whole; the force plot says whose forces it shows; Compare draws all three planners;
// (session 24) a replay played to its end says so, and a save that names the project keeps the redo.

#include "FiveBarCanvas.h"
#include "GuiTestSupport.h"
#include "GoughStewartCanvas.h"
#include "FieldForm.h"
#include "MainWindow.h"
#include "PlotBoard.h"
#include "PlotPanel.h"
#include "WindowDriver.h"
#include "qcustomplot.h"
#include "robots/FiveBarCase.h"
#include "robots/GoughStewartCase.h"
#include "robots/PlanarPkmCase.h"
#include "robots/SerialArmCase.h"
#include "run/ProjectRuns.h"

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include "LinkTableModel.h"
#include <QTableView>
#include <QApplication>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QSlider>
#include <QSpinBox>
#include <QTabBar>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

using namespace variplan;
using namespace variplan::gui;

namespace {
void activate(MainWindow& w, const char* kind)
{
    w.document().edit("robot", [kind](Project& p) { p.activate(kind); });
}

bool ikIsOfTheProject(MainWindow& w)
{
    return w.lastIk() && ikMatchesProject(*w.lastIk(), w.document().project());
}

bool ikRuns(MainWindow& w) { return w.runs().isRunning() && w.runs().kind() == RunController::Kind::Ik; }

/// Whether any of the image's pixels in column x is not white (something drawn on that edge).
bool columnHasInk(const QImage& image, int x)
{
    for (int y = 0; y < image.height(); ++y)
        if (QColor(image.pixel(x, y)).lightness() < 250) return true;
    return false;
}
}  // namespace

class TestGuiThirdSession : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aSwitchToTheArmAfterAnOpenShowsItsIkAndAPlanWaitsForIt()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath("pkm.variplan.json");
        ScriptedDialogs d;
        {
            MainWindow w(&d);
            useSmallPkm(w);
            QVERIFY(w.saveProjectAs(file));
        }
        MainWindow w(&d);
        w.show();
        QVERIFY(w.openProject(file));  // the PKM on screen: no IK solved
        QVERIFY(waitForRuns(w));
        QVERIFY(!w.lastIk());
        activate(w, SerialArmCase::kKind);
        // Its IK at once (it took F5), its plots filling.
        QVERIFY(ikRuns(w));
        // F6 pressed at once: the plan waits for the IK, then plans along it.
        w.action("plan")->trigger();
        QVERIFY2(w.statusSummary().contains("the plan starts when it is in"), qPrintable(w.statusSummary()));
        QVERIFY(waitForRuns(w, 60000));
        QVERIFY(ikIsOfTheProject(w));
        QVERIFY(w.plots().panel("Error and iterations")->pointCount(0) > 0);
        QVERIFY2(w.shownRun() && w.shownRun()->robot == SerialArmCase::kKind && w.shownRun()->succeeded(), qPrintable(w.statusSummary()));
        // A switch away and back: the same IK, nothing solved again.
        const auto ik = w.lastIk();
        activate(w, PlanarPkmCase::kKind);
        activate(w, SerialArmCase::kKind);
        QVERIFY(!w.runs().isRunning());
        QCOMPARE(w.lastIk(), ik);
        // A robot switched to during a plan of another: the plan is not cancelled for the IK, the IK follows it.
        MainWindow fresh(&d);
        fresh.show();
        QVERIFY(fresh.openProject(file));
        QVERIFY(waitForRuns(fresh));
        fresh.action("plan")->trigger();
        QVERIFY(fresh.runs().isRunning() && fresh.runs().kind() == RunController::Kind::Plan);
        activate(fresh, SerialArmCase::kKind);
        QCOMPARE(fresh.runs().kind(), RunController::Kind::Plan);
        QVERIFY(waitForRuns(fresh, 60000));
        QVERIFY(ikIsOfTheProject(fresh));
        activate(fresh, PlanarPkmCase::kKind);
        QVERIFY2(fresh.shownRun() && fresh.shownRun()->succeeded(), "the PKM's plan ran to its end");
    }

    void anEditOfTheIksMethodOrAFieldSolvesItAgain()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        QVERIFY(runAndWait(w, "solveIk"));
        QVERIFY(ikIsOfTheProject(w));
        const auto before = w.lastIk();
        // The method (a choice): the IK on screen was the last method's, unmarked.
        auto* method = w.findChild<QComboBox*>("ikMethod");
        QVERIFY(method);
        const int other = 1 - method->currentIndex();
        method->setCurrentIndex(other);
        emit method->activated(other);
        QVERIFY(ikRuns(w));
        QVERIFY(waitForRuns(w));
        QVERIFY(ikIsOfTheProject(w) && w.lastIk() != before);
        // A solver field typed and entered.
        const auto second = w.lastIk();
        const char* key = other == 1 ? "serial-arm.solver.newton.tolerance" : "serial-arm.solver.adaptive_gain.max_error";
        QLineEdit* field = w.form("ik")->editor(key);
        QVERIFY(field);
        field->setFocus();
        field->selectAll();
        QTest::keyClicks(field, "0.002");
        QTest::keyClick(field, Qt::Key_Return);
        QVERIFY(ikRuns(w));
        QVERIFY(waitForRuns(w));
        QVERIFY(ikIsOfTheProject(w) && w.lastIk() != second);
        // Undo (the field's edit): the inputs before it again, solved again.
        w.action("undo")->trigger();
        QVERIFY(waitForRuns(w));
        QVERIFY(ikIsOfTheProject(w));
        // A field the IK does not read (a planning one): nothing solved again.
        const auto third = w.lastIk();
        w.document().edit("N", [](Project& p) { p.robotCase<SerialArmCase>().planning.intervals = 12; });
        QVERIFY(!w.runs().isRunning());
        QCOMPARE(w.lastIk(), third);
    }

    void aRunThatSupersedesTheIkOrAQueuedPlanLeavesNoStaleState()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        QVERIFY(runAndWait(w, "solveIk"));
        auto* method = w.findChild<QComboBox*>("ikMethod");
        const auto pick = [&](int i) {
            method->setCurrentIndex(i);
            emit method->activated(i);
        };
        const int first = method->currentIndex();
        // A speed-up measured while the edit's IK solves supersedes it: the IK is solved after it.
        pick(1 - first);
        QVERIFY(ikRuns(w));
        w.action("speedUp")->trigger();
        QVERIFY(waitForRuns(w, 120000));
        QVERIFY2(ikIsOfTheProject(w), qPrintable(w.statusSummary()));
        // A plan queued behind the IK goes with Esc, and with File > New.
        pick(first);
        QVERIFY(ikRuns(w));
        w.action("plan")->trigger();
        w.action("cancel")->trigger();
        QVERIFY(waitForRuns(w));
        QVERIFY(!w.shownRun());
        pick(1 - first);
        QVERIFY(ikRuns(w));
        w.action("plan")->trigger();
        d.unsavedAnswer = Dialogs::Unsaved::Discard;
        w.action("new")->trigger();
        QVERIFY(waitForRuns(w, 60000));
        QVERIFY2(!w.shownRun(), "the last project's plan did not run on the new one");
        QVERIFY(ikIsOfTheProject(w));
    }

    void textThatIsNoNumberGreysOutTheRuns()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        QVERIFY(w.action("plan")->isEnabled());
        QLineEdit* mass = w.form("pkmRobot")->editor("planar-pkm.robot.leg_mass");
        QVERIFY(mass);
        const QString before = mass->text();
        mass->setFocus();
        mass->selectAll();
        QTest::keyClicks(mass, "abc");
        QTest::keyClick(mass, Qt::Key_Return);
        // As for "-5": greyed out, the field named beside the status line.
        for (const char* run : {"plan", "planAl", "planInteriorPoint", "planIpopt", "compare", "study"})
            QVERIFY2(!w.action(run)->isEnabled(), run);
        auto* validation = w.findChild<QLabel*>("validationStatus");
        QVERIFY(validation);
        QVERIFY2(validation->text().contains("'abc' is not a number"), qPrintable(validation->text()));
        // A number again: the runs come back, the line goes.
        mass->selectAll();
        QTest::keyClicks(mass, before);
        QTest::keyClick(mass, Qt::Key_Return);
        QVERIFY(w.action("plan")->isEnabled());
        QCOMPARE(validation->text(), QString());
    }

    void theForcePlotSaysWhoseForcesAndCompareDrawsAllThree()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        auto* forces = w.plots().panel("Torques");
        auto* dock = w.findChild<QDockWidget*>("Torques dock");
        QVERIFY(dock);
        QCOMPARE(dock->windowTitle(), QString("Torques"));  // the arm's joints
        useSmallPkm(w);
        QCOMPARE(dock->windowTitle(), QString("Slider forces"));
        QCOMPARE(forces->shownTitle(), QString("Slider forces"));
        QVERIFY(runAndWait(w, "compare"));
        // The AL solid, the interior point dash-dotted, Ipopt dashed: a series of each on the forces,
        // power and timing plots (the interior point, the default planner, was missing).
        for (const char* name : {"Torques", "Power and energy", "Timing"}) {
            QCustomPlot* plot = w.plots().panel(name)->plot();
            QStringList solvers;
            for (int i = 0; i < plot->graphCount(); ++i)
                if (plot->graph(i)->dataCount() > 0) solvers << plot->graph(i)->name();
            for (const char* solver : {"(AL", "(interior point", "(Ipopt"})
                QVERIFY2(solvers.filter(solver).size() > 0, qPrintable(QString(name) + ": " + solvers.join(", ")));
        }
        QCustomPlot* sliders = w.plots().panel("Torques")->plot();
        for (int i = 0; i < sliders->graphCount(); ++i) {
            const QString n = sliders->graph(i)->name();
            const Qt::PenStyle style = sliders->graph(i)->pen().style();
            if (n.contains("(interior point")) QCOMPARE(style, Qt::DashDotLine);
            if (n.contains("(Ipopt")) QCOMPARE(style, Qt::DashLine);
            if (n.contains("(AL")) QCOMPARE(style, Qt::SolidLine);
        }
        activate(w, GoughStewartCase::kKind);
        QCOMPARE(dock->windowTitle(), QString("Leg forces"));
        activate(w, SerialArmCase::kKind);
        QCOMPARE(forces->shownTitle(), QString("Torques"));
    }

    void theForceLimitsSpanTheLongestComparedMotion()
    {
        // A user's Compare where the AL stopped short (one outer iteration, its T below the others'):
        // the limit lines ended at the AL's T, under the other solvers' curves.
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        useSmallPkm(w);
        w.document().edit("one outer", [](Project& p) { p.planner.al.maxOuterIterations = 1; });
        QVERIFY(runAndWait(w, "compare"));
        QCustomPlot* forces = w.plots().panel("Torques")->plot();
        double longest = 0.0, shortest = 1e9;
        for (int i = 0; i < forces->graphCount(); ++i)
            if (forces->graph(i)->dataCount() > 0 && !forces->graph(i)->name().startsWith("limit")) {
                const double end = (forces->graph(i)->data()->end() - 1)->key;
                longest = std::max(longest, end);
                shortest = std::min(shortest, end);
            }
        QVERIFY2(longest > shortest, "the case must give motions of different lengths");
        int limits = 0;
        for (int i = 0; i < forces->graphCount(); ++i)
            if (forces->graph(i)->name().startsWith("limit")) {
                ++limits;
                const double end = (forces->graph(i)->data()->end() - 1)->key;
                QVERIFY2(end >= longest, qPrintable(QString("%1 ends at %2 s, the longest motion at %3 s").arg(forces->graph(i)->name()).arg(end).arg(longest)));
            }
        QCOMPARE(limits, 4);  // two sliders, upper and lower each
    }

    void theArmsPathTimingComparesItsTwoSolversOnce()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        w.document().edit("timing", [](Project& p) {
            p.robotCase<SerialArmCase>().planning.timing = ArmTiming::AlongPath;
            p.robotCase<SerialArmCase>().planning.intervals = 20;
        });
        // The buttons name what they run (Plan said "interior point, the default" over a barrier plan,
        // Compare "AL, interior point, Ipopt" over two columns).
        QCOMPARE(w.action("plan")->text(), QString("&Plan (barrier, along the path)"));
        QCOMPARE(w.action("compare")->text(), QString("&Compare the planners (barrier, Ipopt)"));
        QVERIFY2(w.action("planAl")->text().endsWith(": along the path, barrier"), qPrintable(w.action("planAl")->text()));
        QVERIFY2(!w.action("planIpopt")->text().contains("along the path"), qPrintable(w.action("planIpopt")->text()));
        QVERIFY(runAndWait(w, "solveIk"));
        QVERIFY(runAndWait(w, "compare"));
        // The barrier method takes the AL's and the interior point's place: one column, one curve,
        // named as it is (the table showed "AL" and "interior point" with the same 61 iterations).
        auto* table = w.findChild<QTableWidget*>("comparisonTable");
        QVERIFY(table);
        QCOMPARE(table->columnCount(), 2);
        QCOMPARE(table->horizontalHeaderItem(0)->text(), QString("barrier"));
        QCOMPARE(table->horizontalHeaderItem(1)->text(), QString("Ipopt"));
        QVERIFY2(w.statusSummary().contains("objective barrier") && !w.statusSummary().contains("interior point"), qPrintable(w.statusSummary()));
        QCustomPlot* forces = w.plots().panel("Torques")->plot();
        for (int i = 0; i < forces->graphCount(); ++i) QVERIFY2(!forces->graph(i)->name().contains("interior point"), qPrintable(forces->graph(i)->name()));
        // A plan of three solvers again: three columns.
        useSmallPkm(w);
        QCOMPARE(w.action("plan")->text(), QString("&Plan (interior point, the default)"));
        QCOMPARE(w.action("compare")->text(), QString("&Compare the planners (AL, interior point, Ipopt)"));
        QCOMPARE(w.action("planAl")->text(), QString("Plan with the &augmented Lagrangian (AL)"));
        QVERIFY(runAndWait(w, "compare"));
        QCOMPARE(table->columnCount(), 3);
        QCOMPARE(table->horizontalHeaderItem(0)->text(), QString("AL"));
        QVERIFY2(!w.statusSummary().contains("-0.000"), qPrintable(w.statusSummary()));
    }

    void aPlanRefusedForAPartialIkSaysWhy()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        w.document().edit("budget", [](Project& p) {
            ArmScenario& s = p.robotCase<SerialArmCase>().scenario;
            s.method = IkMethod::AdaptiveGain;
            s.adaptiveGain.initialGain = 1e-9;  // a gain too small to get there within the budget
            s.adaptiveGain.maxIterations = 20;
        });
        QVERIFY(runAndWait(w, "solveIk"));
        // Every point "solved" (at the iteration cap), hundreds far from the path: the line says so.
        QVERIFY2(w.lastIk() && w.lastIk()->result.countOffThePath() > 0, qPrintable(w.statusSummary()));
        QVERIFY2(w.statusSummary().contains("off the path"), qPrintable(w.statusSummary()));
        w.action("plan")->trigger();
        QVERIFY(!w.runs().isRunning());
        // Not planned along a path the IK did not follow, and why, with the IK's own line.
        QVERIFY2(w.statusSummary().startsWith("Not planned: ") && w.statusSummary().contains("stopped off the path") &&
                     w.statusSummary().contains("(IK "),
                 qPrintable(w.statusSummary()));
    }

    void aCountTakesWholeNumbersAndReadyGoesWithTheNextIssue()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        QLineEdit* n = w.form("pkmPlanning")->editor("planar-pkm.planning.intervals");
        QVERIFY(n);
        n->setFocus();
        n->selectAll();
        QTest::keyClicks(n, "2.5");
        QTest::keyClick(n, Qt::Key_Return);
        // Refused, not rounded to 3 unsaid.
        QCOMPARE(w.document().project().robotCase<PlanarPkmCase>().settings.intervals, 10);
        QVERIFY(!w.action("plan")->isEnabled());
        auto* validation = w.findChild<QLabel*>("validationStatus");
        QVERIFY2(validation->text().contains("'2.5' is not a whole number"), qPrintable(validation->text()));
        n->selectAll();
        QTest::keyClicks(n, "10");
        QTest::keyClick(n, Qt::Key_Return);
        QVERIFY(w.action("plan")->isEnabled());
        // F6 on a field typed but not entered: refused with the field named; a number again: "Ready".
        n->selectAll();
        QTest::keyClicks(n, "x");
        w.action("plan")->trigger();
        QVERIFY2(w.statusSummary().startsWith("Cannot run: "), qPrintable(w.statusSummary()));
        n->selectAll();
        QTest::keyClicks(n, "12");
        QTest::keyClick(n, Qt::Key_Return);
        QCOMPARE(w.statusSummary(), QString("Ready: every field holds a number"));
        // A value out of range next: "Ready" goes, the issue is named on the right.
        n->selectAll();
        QTest::keyClicks(n, "0");
        QTest::keyClick(n, Qt::Key_Return);
        QVERIFY2(!w.statusSummary().startsWith("Ready"), qPrintable(w.statusSummary()));
        QVERIFY(!validation->text().isEmpty());
    }

    void textThatIsNoNumberBehindADocksTabStillStopsTheRun()
    {
        // A review's worry: "abc" typed into a field whose dock then goes behind another's tab is not
        // checked. It is (Qt moves such a dock off the window, still visible to the checks); a closed
        // dock's field loses its focus, and the next edit puts the document's value back in it.
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        useSmallPkm(w);
        QLineEdit* mass = w.form("pkmRobot")->editor("planar-pkm.robot.leg_mass");
        QVERIFY(mass && mass->isVisible());
        typeInto(mass, "abc", false);
        QDockWidget* own = nullptr;
        for (QWidget* p = mass; p && !own; p = p->parentWidget()) own = qobject_cast<QDockWidget*>(p);
        QVERIFY(own);
        QDockWidget* other = nullptr;
        for (QDockWidget* dock : w.findChildren<QDockWidget*>())
            if (dock != own && dock->isVisible() && w.dockWidgetArea(dock) == w.dockWidgetArea(own)) other = dock;
        QVERIFY(other);
        w.tabifyDockWidget(own, other);
        QApplication::processEvents();
        // The other dock's tab clicked, as a user brings it to the front.
        bool clicked = false;
        for (QTabBar* bar : w.findChildren<QTabBar*>())
            for (int i = 0; i < bar->count() && !clicked; ++i)
                if (bar->tabText(i) == other->windowTitle() && bar->isVisible()) {
                    QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(i).center());
                    clicked = true;
                }
        QVERIFY(clicked);
        QTRY_VERIFY(mass->visibleRegion().isEmpty());  // (Qt moves a dock behind a tab off the window)
        w.action("plan")->trigger();
        QVERIFY2(w.statusSummary().startsWith("Cannot run: ") && w.statusSummary().contains("'abc' is not a number"),
                 qPrintable(w.statusSummary()));
        QVERIFY(!w.runs().isRunning());
        // Another robot's editors are no concern of the PKM's run: the five-bar plans.
        w.document().edit("five-bar", [](Project& p) {
            p.activate(FiveBarCase::kKind);
            p.active().setIntervals(10);
        });
        QVERIFY(runAndWait(w, "plan"));
        QVERIFY2(w.statusSummary().startsWith("interior point optimal"), qPrintable(w.statusSummary()));
        w.document().markSaved();
    }

    void anUndoStepIsNamedShortly()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        auto* method = w.findChild<QComboBox*>("ikMethod");
        QVERIFY(method);
        const int other = 1 - method->currentIndex();
        method->setCurrentIndex(other);
        emit method->activated(other);
        QVERIFY(waitForRuns(w));
        QCOMPARE(w.action("undo")->text(), QString("&Undo Method"));
    }

    void theHexapodsComparedForcesHaveALegendThatFits()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1400, 900);
        w.show();
        w.document().edit("hexapod", [](Project& p) {
            p.activate(GoughStewartCase::kKind);
            p.robotCase<GoughStewartCase>().settings.intervals = 6;
        });
        QVERIFY(runAndWait(w, "compare"));
        // Six legs: the plan's six entries, the limits, one entry per overlaid solver (19 did not fit).
        QCustomPlot* forces = w.plots().panel("Torques")->plot();
        QStringList entries;
        for (int i = 0; i < forces->legend->itemCount(); ++i)
            if (auto* item = qobject_cast<QCPPlottableLegendItem*>(forces->legend->item(i))) entries << item->plottable()->name();
        QVERIFY2(entries.size() <= 9, qPrintable(entries.join(", ")));
        QVERIFY2(entries.contains("F1..F6 (interior point)") && entries.contains("F1..F6 (Ipopt)"), qPrintable(entries.join(", ")));
    }

    void theHexapodsViewsShowThePlannedPath()
    {
        // A user saw no planned path: it was drawn thin in the legs' blue, under the platform.
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        w.document().edit("hexapod", [](Project& p) {
            p.activate(GoughStewartCase::kKind);
            p.robotCase<GoughStewartCase>().settings.intervals = 6;
        });
        auto* canvas = w.findChild<widgets::GoughStewartCanvas*>();
        QVERIFY(canvas && canvas->isVisible());
        const auto pathPixels = [&] {
            const QImage image = canvas->grab().toImage();
            const QColor c = widgets::GoughStewartCanvas::kPlannedPathColour;
            int n = 0;
            for (int y = 0; y < image.height(); ++y)
                for (int x = 0; x < image.width(); ++x) {
                    const QColor p = image.pixelColor(x, y);
                    n += std::abs(p.red() - c.red()) + std::abs(p.green() - c.green()) + std::abs(p.blue() - c.blue()) < 40;
                }
            return n;
        };
        QCOMPARE(pathPixels(), 0);
        QVERIFY(runAndWait(w, "plan"));
        const int shown = pathPixels();
        QVERIFY2(shown > 100, qPrintable(QString::number(shown)));
        QVERIFY2(canvas->grab().toImage().width() > 0 && w.statusSummary().startsWith("interior point optimal"), qPrintable(w.statusSummary()));
        // Stale: grey and dashed, as the planar canvases draw it.
        w.document().edit("mass", [](Project& p) { p.robotCase<GoughStewartCase>().hexapod.platformMass = 25.0; });
        QCOMPARE(pathPixels(), 0);
        w.document().markSaved();
    }

    void statusLinesSayWhoseRunAndDoNotOutliveASave()
    {
        QTemporaryDir dir;
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        QVERIFY(w.saveProjectAs(dir.filePath("p.variplan.json")));
        QVERIFY2(w.statusSummary().startsWith("Saved "), qPrintable(w.statusSummary()));
        w.document().edit("N", [](Project& p) { p.robotCase<PlanarPkmCase>().settings.intervals = 12; });
        QVERIFY2(!w.statusSummary().startsWith("Saved "), qPrintable(w.statusSummary()));  // of the project before the edit
        // A plan going on under another robot: its progress line names its robot.
        w.document().edit("hexapod", [](Project& p) {
            p.activate(GoughStewartCase::kKind);
            p.robotCase<GoughStewartCase>().settings.intervals = 60;
        });
        w.action("plan")->trigger();
        activate(w, PlanarPkmCase::kKind);
        QElapsedTimer t;
        t.start();
        bool named = false;
        while (w.runs().isRunning() && !named && t.elapsed() < 120000) {
            QTest::qWait(5);
            named = w.statusSummary().contains("the Gough-Stewart platform (not on screen), interior point: iteration");
        }
        QVERIFY2(named, qPrintable(w.statusSummary()));
        w.action("cancel")->trigger();
        QVERIFY(waitForRuns(w));
    }

    void thePlayerScrubsWhatItPlays()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        QVERIFY(runAndWait(w, "solveIk"));
        QVERIFY(runAndWait(w, "plan"));
        auto* scrub = w.findChild<QSlider*>("scrub");
        auto* readOut = w.findChild<QLabel*>("playerReadOut");
        QVERIFY(scrub && readOut);
        const int samples = static_cast<int>(w.shownRun()->samples.size());
        QCOMPARE(scrub->maximum(), samples - 1);
        QVERIFY2(readOut->text().startsWith("sample 0"), qPrintable(readOut->text()));
        // Another path: the plan goes stale and is not played; the slider reaches every IK point.
        w.document().edit("Path", [](Project& p) { p.robotCase<SerialArmCase>().scenario.pathSpec.type = "square"; });
        QVERIFY(waitForRuns(w));
        QVERIFY(w.planIsStale());
        QCOMPARE(scrub->maximum(), static_cast<int>(w.lastIk()->result.size()) - 1);
        scrub->setValue(scrub->maximum());
        QVERIFY2(readOut->text().startsWith(QString("point %1").arg(scrub->maximum())), qPrintable(readOut->text()));
        // Planned again: the plan's samples, its read-out at once (it showed the IK's point 0).
        QVERIFY(runAndWait(w, "plan"));
        QCOMPARE(scrub->maximum(), static_cast<int>(w.shownRun()->samples.size()) - 1);
        QVERIFY2(readOut->text().startsWith("sample "), qPrintable(readOut->text()));
    }

    void exportedPlotsKeepTheirLegendsWhole()
    {
        QTemporaryDir dir;
        ScriptedDialogs d;
        MainWindow w(&d);
        w.resize(1400, 900);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        useSmallPkm(w);
        QVERIFY(runAndWait(w, "compare"));
        QTest::qWait(50);
        const QStringList files = w.exportPlots(dir.filePath("plots"));
        QVERIFY(files.contains(dir.filePath("plots/slider-forces.png")));  // named as its title reads
        QVERIFY(!files.contains(dir.filePath("plots/pareto-front.png")));  // empty before a study: no file of its hint alone
        int outside = 0;
        for (const QString& f : files) {
            if (!f.endsWith(".png")) continue;
            const QImage image(f);
            QVERIFY2(!image.isNull(), qPrintable(f));
            // Nothing on the right edge: a legend column beside the axes had its box cut there.
            QVERIFY2(!columnHasInk(image, image.width() - 1), qPrintable(f));
        }
        for (widgets::PlotPanel* p : w.plots().panels()) outside += p->legendOutside();
        QVERIFY2(outside > 0, "a legend beside the axes (the case that was cut)");
    }

    void textThatIsNoNumberInATableIsRefusedAloud()
    {
        // A new user typed "abc" into the hexapod's target x: the cell went back to 150 without a word
        // (the fields say "is not a number"). Each table says so, naming its row and column.
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        const auto typeIntoCell = [](QTableView* table, int row, int column, const QString& text) {
            const QModelIndex index = table->model()->index(row, column);
            table->setCurrentIndex(index);
            table->edit(index);
            auto* editor = table->viewport()->findChild<QLineEdit*>();  // the cell's editor the delegate made
            QVERIFY(editor);
            editor->selectAll();
            QTest::keyClicks(editor, text);
            QTest::keyClick(editor, Qt::Key_Return);
            QTest::qWait(20);  // (the view commits the editor's text queued)
        };
        QVERIFY(waitForRuns(w));  // the IK of the start (its line would come after)
        QAbstractItemModel* links = w.findChild<QTableView*>("linkTable")->model();
        const QString length = links->data(links->index(0, widgets::LinkTableModel::Length)).toString();
        const Project before = w.document().project();
        typeIntoCell(w.findChild<QTableView*>("linkTable"), 0, widgets::LinkTableModel::Length, "abc");
        QVERIFY2(w.statusSummary().startsWith("link 1, ") && w.statusSummary().contains(": 'abc' is not a number; it stays " + length),
                 qPrintable(w.statusSummary()));
        QCOMPARE(links->data(links->index(0, widgets::LinkTableModel::Length)).toString(), length);
        QCOMPARE(w.document().project().robotCase<SerialArmCase>().scenario.arm.links[0].length,
                 before.robotCase<SerialArmCase>().scenario.arm.links[0].length);
        activate(w, GoughStewartCase::kKind);
        QVERIFY(waitForRuns(w));
        auto* poses = w.findChild<QTableView*>("poseTable");
        QVERIFY(poses && poses->isVisible());
        const QString x = poses->model()->data(poses->model()->index(1, 0)).toString();
        typeIntoCell(poses, 1, 0, "abc");
        QCOMPARE(w.statusSummary(), QString("target, x [mm]: 'abc' is not a number; it stays %1").arg(x));
        QCOMPARE(poses->model()->data(poses->model()->index(1, 0)).toString(), x);
        w.document().edit("passage", [](Project& p) {
            p.activate(PlanarPkmCase::kKind);
            p.robotCase<PlanarPkmCase>().settings.passages = {PassagePoint(Eigen::Vector2d(0.1, -1.2))};
        });
        QVERIFY(waitForRuns(w));
        auto* passages = w.findChild<QTableView*>("passageTable");
        QVERIFY(passages && passages->isVisible());
        typeIntoCell(passages, 0, 0, "1,5");
        QVERIFY2(w.statusSummary().startsWith("passage 1, ") && w.statusSummary().contains(": '1,5' is not a number; it stays "),
                 qPrintable(w.statusSummary()));
        w.document().markSaved();
    }

    void aStalePlanLeavesTheRobotAtTheStart()
    {
        // A new user dragged the five-bar's start after a plan: the mechanism stayed drawn at the
        // stale plan's pose, the old start. A stale plan is not played; undo makes it current again.
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        w.document().edit("five-bar", [](Project& p) {
            p.activate(FiveBarCase::kKind);
            p.robotCase<FiveBarCase>().settings.intervals = 10;
        });
        QVERIFY(runAndWait(w, "plan"));
        auto* canvas = w.findChild<widgets::FiveBarCanvas*>();
        QVERIFY(canvas && canvas->isVisible());
        w.showAt(static_cast<int>(w.shownRun()->samples.size()) - 1);
        const QPointF end = canvas->pose();
        QVERIFY(std::isfinite(end.x()));
        w.document().edit("Move start", [](Project& p) { p.robotCase<FiveBarCase>().settings.start[0] += 0.02; });
        QVERIFY(w.planIsStale());
        QVERIFY2(std::isnan(canvas->pose().x()), "the robot drawn at the start");  // (NaN: the canvas draws it at its start)
        QCOMPARE(canvas->start().x(), w.document().project().robotCase<FiveBarCase>().settings.start[0]);
        w.action("undo")->trigger();
        QVERIFY(!w.planIsStale());
        QVERIFY(std::isfinite(canvas->pose().x()));  // played again (from its first sample)
        w.showAt(static_cast<int>(w.shownRun()->samples.size()) - 1);
        QCOMPARE(canvas->pose(), end);
        w.document().markSaved();
    }

    void noLegendInsideTheAxesCoversACurve()
    {
        // A new user saw the legend over the power and work curves after a Compare (PKM, t = 0.93 to
        // 1.12 s): placed for the plot's size when its data came, it stayed there when the plot was
        // made smaller. Checked on what is drawn, at each size, for every plot of the Compare.
        ScriptedDialogs d;
        MainWindow w(&d);
        showLarge(w);
        useSmallPkm(w);
        QVERIFY(waitForRuns(w));
        // The plots floated and made large (the legends find free corners), then the Compare; then
        // each made small and large again, as a user drags its edges.
        const auto dockOf = [](widgets::PlotPanel* panel) {
            QDockWidget* dock = nullptr;
            for (QWidget* p = panel; p && !dock; p = p->parentWidget()) dock = qobject_cast<QDockWidget*>(p);
            return dock;
        };
        for (widgets::PlotPanel* panel : w.plots().panels())
            if (QDockWidget* dock = dockOf(panel)) {
                dock->setFloating(true);
                dock->resize(1100, 800);
            }
        QVERIFY(runAndWait(w, "compare"));
        int inside = 0;
        for (widgets::PlotPanel* panel : w.plots().panels()) {
            QCustomPlot* plot = panel->plot();
            QDockWidget* dock = dockOf(panel);
            if (!dock || !plot->legend->visible()) continue;
            for (QSize size : {QSize(1100, 800), QSize(560, 330), QSize(1100, 800)}) {
                dock->resize(size);
                dock->raise();
                QTest::qWait(40);
                if (!plot->isVisible()) continue;
                inside += !panel->legendOutside();
                // What the legend covers of the curves as drawn ("" when nothing); the legend is placed
                // again after the resize's layout, so this is asked until it holds.
                const auto covered = [&]() -> QString {
                    if (panel->legendOutside()) return {};
                    const QRectF box = QRectF(plot->legend->outerRect()).adjusted(2, 2, -2, -2);
                    for (int g = 0; g < plot->graphCount(); ++g) {
                        const QCPGraph* graph = plot->graph(g);
                        if (!graph->visible()) continue;
                        QPointF before(qQNaN(), qQNaN());
                        for (int k = 0; k < graph->dataCount(); ++k) {
                            const auto p = graph->data()->at(k);
                            const QPointF at(graph->keyAxis()->coordToPixel(p->key), graph->valueAxis()->coordToPixel(p->value));
                            if (!std::isfinite(at.x()) || !std::isfinite(at.y())) {
                                before = QPointF(qQNaN(), qQNaN());
                                continue;
                            }
                            const bool line = graph->lineStyle() != QCPGraph::lsNone && std::isfinite(before.x());
                            for (int t = line ? 1 : 10; t <= 10; ++t)
                                if (box.contains(line ? before + (at - before) * (t / 10.0) : at))
                                    return QString("%1 at %2 x %3: the legend covers %4 at (%5, %6)")
                                        .arg(panel->title())
                                        .arg(size.width())
                                        .arg(size.height())
                                        .arg(graph->name())
                                        .arg(p->key)
                                        .arg(p->value);
                            before = at;
                        }
                    }
                    return {};
                };
                QTRY_VERIFY2(covered().isEmpty(), qPrintable(covered()));
            }
        }
        QVERIFY2(inside > 0, "a legend inside the axes at some size (the case that covered curves)");
        for (widgets::PlotPanel* panel : w.plots().panels())
            if (QDockWidget* dock = dockOf(panel)) dock->setFloating(false);  // (the window's layout is kept in its settings)
        w.document().markSaved();
    }

    // Session 24: a replay that played to its end said "20 of 20" as if it went on.
    void aReplayThatPlayedToItsEndSaysSo()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        QVERIFY(runAndWait(w, "solveIk"));
        w.findChild<QSpinBox*>("replayPace")->setValue(1000);
        w.action("replay")->trigger();
        QVERIFY(w.action("cancel")->isEnabled());  // playing
        QTRY_VERIFY_WITH_TIMEOUT(!w.action("cancel")->isEnabled(), 20000);
        QVERIFY2(w.statusSummary().startsWith("Replay done: all ") && w.statusSummary().contains("recorded batches shown"),
                 qPrintable(w.statusSummary()));
    }

    // Session 24: Save As of an untitled project named it by an undo step, which dropped the steps
    // undone before (their redo went); the name now goes into the whole history.
    void aSaveThatNamesTheProjectKeepsTheRedo()
    {
        QTemporaryDir dir;
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        QVERIFY(waitForRuns(w));
        const std::string untitled = w.document().project().name;
        auto typeInto = [&](const char* key, const char* text) {
            QLineEdit* field = w.form("ik")->editor(key);
            QVERIFY(field);
            field->setFocus();
            field->selectAll();
            QTest::keyClicks(field, text);
            QTest::keyClick(field, Qt::Key_Return);
            QVERIFY(waitForRuns(w));
        };
        const char* key = "serial-arm.solver.newton.tolerance";
        typeInto(key, "0.002");
        typeInto(key, "0.003");
        w.action("undo")->trigger();
        QVERIFY(waitForRuns(w));
        QCOMPARE(w.form("ik")->editor(key)->text(), QString("0.002"));
        QVERIFY(w.action("redo")->isEnabled());
        d.nextFile = dir.filePath("bracket.json");
        w.action("saveAs")->trigger();
        QCOMPARE(w.document().project().name, std::string("bracket"));
        QVERIFY2(w.statusSummary().startsWith("Saved"), qPrintable(w.statusSummary()));
        QVERIFY(!w.document().isModified());
        // The undone step is still there to redo, and neither it nor an undo takes the name back.
        QVERIFY(w.action("redo")->isEnabled());
        QCOMPARE(w.action("undo")->text(), QString("&Undo Edit Newton: tolerance"));
        w.action("redo")->trigger();
        QVERIFY(waitForRuns(w));
        QCOMPARE(w.form("ik")->editor(key)->text(), QString("0.003"));
        QCOMPARE(w.document().project().name, std::string("bracket"));
        w.action("undo")->trigger();
        w.action("undo")->trigger();
        QVERIFY(waitForRuns(w));
        QCOMPARE(w.document().project().name, std::string("bracket"));
        QVERIFY(untitled != "bracket");
    }

    // Session 24: a path drawn over seed000-circle kept the scenario's name, and the speed-up plot
    // drew the paper's circle alone as the reference of a path the paper never measured.
    void theSpeedUpsReferenceIsThePapersRowForTheShapeOnScreen()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        QVERIFY(runAndWait(w, "solveIk"));
        auto references = [&] {
            QStringList names;
            QCustomPlot* plot = w.plots().panel("Speed-up")->plot();
            for (int i = 0; i < plot->graphCount(); ++i)
                if (plot->graph(i)->name().startsWith("seed 000 Table III")) names << plot->graph(i)->name();
            return names;
        };
        QVERIFY(runAndWait(w, "speedUp", 120000));
        QCOMPARE(references(), QStringList{"seed 000 Table III, circle"});
        w.document().edit("Draw a path", [](Project& p) {
            PathSpec& s = p.robotCase<SerialArmCase>().scenario.pathSpec;
            s.type = "polyline";
            s.vertices = {{0.2, 0.4}, {0.4, 0.45}, {0.35, 0.6}};
        });
        QVERIFY(waitForRuns(w));
        QVERIFY(w.document().project().robotCase<SerialArmCase>().scenario.name.find("circle") != std::string::npos);
        QVERIFY(runAndWait(w, "speedUp", 120000));
        QCOMPARE(references().size(), 3);
    }

    // Session 24's user compared three plans that had all failed (the PKM carrying 40 kg): the
    // table showed their last iterates' figures with nothing to say so, and the status line gave
    // "gaps -88.259 %, -12.195 %" between them. The table's first row says how each ended, a
    // column that did not succeed in dark red, and no gap is given where one side failed.
    void aCompareOfFailedPlansSaysSo()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        QVERIFY(runAndWait(w, "compare"));
        auto* table = w.findChild<QTableWidget*>("comparisonTable");
        QVERIFY(table && table->item(0, 0));
        QCOMPARE(table->verticalHeaderItem(0)->text(), QString("status"));
        for (int c = 0; c < 3; ++c) QCOMPARE(table->item(0, c)->text(), QString("optimal"));
        const QColor ok = table->item(1, 0)->foreground().color();
        w.document().edit("mass", [](Project& p) { p.robotCase<PlanarPkmCase>().pkm.endEffectorMass = 40.0; });
        QVERIFY(runAndWait(w, "compare"));
        QVERIFY(table->item(0, 2));
        for (int c = 0; c < 3; ++c) {
            QVERIFY2(table->item(0, c)->text().endsWith("(last iterate)"), qPrintable(table->item(0, c)->text()));
            QVERIFY(!table->item(0, c)->toolTip().isEmpty());  // the solver's own words
            QVERIFY(table->item(1, c)->foreground().color() != ok);
        }
        QCOMPARE(table->item(0, 2)->text(), QString("infeasible (last iterate)"));
        QVERIFY2(w.statusSummary().contains("gaps none: ") && !w.statusSummary().contains(" %,"), qPrintable(w.statusSummary()));
        // Its export asks first, then marks the file and says what it wrote.
        QTemporaryDir dir;
        d.nextFile = dir.filePath("failed.csv");
        d.askAnswer = false;
        w.action("exportPlan")->trigger();
        QVERIFY(!QFile::exists(d.nextFile));
        QVERIFY2(d.questions.last().startsWith("The plan did not succeed: "), qPrintable(d.questions.last()));
        d.askAnswer = true;
        w.action("exportPlan")->trigger();
        QFile f(d.nextFile);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QVERIFY2(f.readLine().startsWith("# failed: "), "the first line says the solve failed");
        QVERIFY2(w.statusSummary().contains("failed solve"), qPrintable(w.statusSummary()));
    }
};

QTEST_MAIN(TestGuiThirdSession)
#include "test_gui_third_session.moc"
