// What a ninth new user's session found (2026-12-25, a helper driving the window under Xvfb), and
// the items earlier sessions left, as a user meets them: a field shows the number a user would type,
// not its ten-digit conversion; a field's symbol stays with its word where the label wraps; an arm
// with a refused link length is drawn with the links its reach disc is drawn for; the hexapod's
// legend wraps where it does not fit; every plan's steps show on the Timing plot after a Compare;
// the arm's plan is drawn through the links on screen; the Solver options say what F6 runs; the
// Convergence plot shows the axes of what ran; a refused cell's line goes with the next edit; a
// recovered project keeps its file and its last plan.

#include "ArmCanvas.h"
#include "GoughStewartCanvas.h"
#include "GuiTestSupport.h"
#include "PlotBoard.h"
#include "PlotPanel.h"
#include "qcustomplot.h"
#include "LinkTableModel.h"
#include "MainWindow.h"
#include "WindowDriver.h"
#include "project/Project.h"
#include "robots/GoughStewartCase.h"
#include "robots/PlanarPkmCase.h"
#include "robots/SerialArmCase.h"

#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QRegularExpression>
#include <QTableView>
#include <QDir>
#include <QTemporaryDir>
#include <QTextLayout>
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <numbers>

using namespace variplan;
using namespace variplan::gui;

class TestGuiFourthSession : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aFieldShowsTheNumberAUserWouldType()
    {
        // 1 mrad in degrees showed as 0.05729577951: seven digits where no short text gives the value,
        // the shortest exact text where one does.
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        w.document().edit("arm", [](Project& p) { p.activate(SerialArmCase::kKind); });
        QVERIFY(waitForRuns(w));
        auto* tolerance = w.findChild<QLineEdit*>("serial-arm-planning.passage_tolerance");
        QVERIFY(tolerance);
        w.document().edit("tolerance", [](Project& p) { p.robotCase<SerialArmCase>().planning.passageTolerance = 1e-3; });
        QCOMPARE(tolerance->text(), QString("0.05729578"));
        typeInto(tolerance, "0.5");
        QCOMPARE(w.document().project().robotCase<SerialArmCase>().planning.passageTolerance, 0.5 * std::numbers::pi / 180.0);
        QCOMPARE(tolerance->text(), QString("0.5"));
        // A value the user typed with many digits comes back as typed; a round one without an
        // exponent (the shortest text of 700 is "7e+02").
        typeInto(tolerance, "1.23456789");
        QCOMPARE(tolerance->text(), QString("1.23456789"));
        for (const char* round : {"700", "10", "100", "0.5", "1500", "1.234567891", "12345678.9"}) {
            typeInto(tolerance, round);
            QCOMPARE(tolerance->text(), QString(round));
        }
        auto* hMax = w.findChild<QLineEdit*>("serial-arm-planning.h_max");
        QVERIFY(hMax);
        QCOMPARE(hMax->text(), QString("700"));  // ms, as the project's 0.7 s
        // Shown, not committed: leaving the field keeps the exact value (no edit of 1 mrad into
        // 0.05729578 deg).
        w.document().edit("tolerance", [](Project& p) { p.robotCase<SerialArmCase>().planning.passageTolerance = 1e-3; });
        const int steps = w.document().undoStack()->index();
        tolerance->setFocus();
        tolerance->clearFocus();
        QCOMPARE(w.document().project().robotCase<SerialArmCase>().planning.passageTolerance, 1e-3);
        QCOMPARE(w.document().undoStack()->index(), steps);
    }

    void aFieldsSymbolStaysWithItsWordWhereTheLabelWraps()
    {
        // "Platform half-width r" wrapped its r alone onto a second line in the narrow dock.
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        useSmallPkm(w);
        auto* field = w.findChild<QLineEdit*>("planar-pkm.robot.r");
        QVERIFY(field);
        QFormLayout* form = nullptr;
        for (QFormLayout* f : w.findChildren<QFormLayout*>())
            if (f->labelForField(field->parentWidget())) form = f;
        QVERIFY(form);
        auto* label = qobject_cast<QLabel*>(form->labelForField(field->parentWidget()));
        QVERIFY(label && label->wordWrap());
        // Laid out at any width that breaks the label, the symbol goes with "half-width".
        const QFontMetrics metrics(label->font());
        for (int width = metrics.horizontalAdvance("Platform half-"); width < metrics.horizontalAdvance(label->text()); width += 4) {
            QTextLayout layout(label->text(), label->font());
            layout.beginLayout();
            QStringList lines;
            for (QTextLine line = layout.createLine(); line.isValid(); line = layout.createLine()) {
                line.setLineWidth(width);
                lines << label->text().mid(line.textStart(), line.textLength()).trimmed();
            }
            layout.endLayout();
            QVERIFY2(lines.last().size() > 1, qPrintable(QString("at %1 px: %2").arg(width).arg(lines.join(" | "))));
        }
        QCOMPARE(label->text().replace(QChar(0x00A0), ' '), QString("Platform half-width r"));
    }

    void anArmWithARefusedLinkIsDrawnWithTheLinksOfItsReachDisc()
    {
        // Link 1 typed 150 m (refused: at most 100 m, so no IK runs): the arm stayed drawn with its
        // 0.5 m link inside the reach disc of the new length.
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        w.document().edit("arm", [](Project& p) { p.activate(SerialArmCase::kKind); });
        QVERIFY(runAndWait(w, "solveIk"));
        QVERIFY(w.lastIk());
        auto* canvas = w.findChild<widgets::ArmCanvas*>();
        emit canvas->pathPointPicked(100);  // what a click near path point 100 sends: the arm drawn there
        QVERIFY(canvas->robot().size() >= 3);
        const QVector<QPointF> before = canvas->robot();
        const double oldLength = w.document().project().robotCase<SerialArmCase>().scenario.arm.links[0].length;
        QAbstractItemModel* links = w.findChild<QTableView*>("linkTable")->model();
        QVERIFY(links->setData(links->index(0, widgets::LinkTableModel::Length), "150000", Qt::EditRole));
        QVERIFY(!w.action("plan")->isEnabled());
        QCOMPARE(w.document().project().robotCase<SerialArmCase>().scenario.arm.links[0].length, 150.0);
        const QVector<QPointF> after = canvas->robot();
        QCOMPARE(after.size(), before.size());
        // The same joint angles: the first link 300 times as long, the others moved with it.
        const QPointF first = after[1] - after[0], firstBefore = before[1] - before[0];
        QVERIFY2(std::hypot(first.x() - firstBefore.x() * 150.0 / oldLength, first.y() - firstBefore.y() * 150.0 / oldLength) < 1e-9,
                 qPrintable(QString("link 1 drawn (%1, %2)").arg(first.x()).arg(first.y())));
        for (int k = 2; k < after.size(); ++k) {
            const QPointF link = after[k] - after[k - 1], linkBefore = before[k] - before[k - 1];
            QVERIFY(std::hypot(link.x() - linkBefore.x(), link.y() - linkBefore.y()) < 1e-9);
        }
        // Undone, the arm is drawn with its own link again.
        w.document().undoStack()->undo();
        QVERIFY(waitForRuns(w));
        QCOMPARE(canvas->robot().size(), before.size());
        const QPointF undone = canvas->robot()[1] - canvas->robot()[0];
        QVERIFY(std::abs(std::hypot(undone.x(), undone.y()) - oldLength) < 1e-12);
    }

    void theHexapodsLegendWrapsWhereItDoesNotFit()
    {
        // At a narrow width the one-line legend cut the stale note ("(plan stale: the set-up ch")
        // and the singularity measures ("det J^-1 ratio" without its value).
        widgets::GoughStewartCanvas canvas;
        const Vector6d start = GoughStewartCase().settings.start, target = GoughStewartCase().settings.target;
        canvas.setPoses(start, target, {});
        canvas.setPlannedPath({start, target});
        canvas.setStale(true);
        canvas.resize(1200, 500);
        canvas.show();
        QVERIFY(QTest::qWaitForWindowExposed(&canvas));
        canvas.grab();
        QCOMPARE(canvas.legendLines().size(), qsizetype(1));  // wide: one line, as before
        const QRectF wideView = canvas.viewRect(widgets::GoughStewartCanvas::View::Side);
        canvas.resize(380, 500);
        canvas.grab();
        const QStringList lines = canvas.legendLines();
        QVERIFY2(lines.size() >= 3, qPrintable(lines.join(" | ")));
        const QFontMetricsF metrics(canvas.font());
        const QString all = lines.join("   ");
        for (const QString& whole : {QString("(plan stale: the set-up changed)"), QString("planned path grey, dashed")})
            QVERIFY2(all.contains(whole), qPrintable(lines.join(" | ")));
        QVERIFY2(all.contains(QRegularExpression("det J⁻¹ ratio \\d\\.\\d{3}, cond \\d+\\.\\d")), qPrintable(lines.join(" | ")));
        for (const QString& line : lines) QVERIFY2(metrics.horizontalAdvance(line) <= canvas.width() - 12, qPrintable(line));
        // The views keep above the legend's lines.
        const QRectF side = canvas.viewRect(widgets::GoughStewartCanvas::View::Side);
        QVERIFY(side.bottom() <= canvas.height() - lines.size() * metrics.lineSpacing());
        QVERIFY(side.height() < wideView.height());
    }

    void everyPlansStepsShowOnTheTimingPlotAfterACompare()
    {
        // After a Compare the shown plan's h_k (3-pixel squares) hid under the others' white-filled
        // triangles and diamonds where the plans agree: nowhere to be seen.
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        useSmallPkm(w);
        QVERIFY(runAndWait(w, "compare"));
        auto* timing = w.plots().panel("Timing");
        QCustomPlot* plot = timing->plot();
        QVERIFY(plot->graphCount() >= 5);  // the plan, its bounds (2), two more plans
        const QImage image = plot->toPixmap(plot->width(), plot->height(), 1.0).toImage();
        QCPGraph* shown = plot->graph(0);
        const QRgb disc = shown->scatterStyle().brush().color().rgb();
        int seen = 0, markers = 0;
        for (auto it = shown->data()->constBegin(); it != shown->data()->constEnd(); ++it, ++markers) {
            const int x = qRound(shown->keyAxis()->coordToPixel(it->key)), y = qRound(shown->valueAxis()->coordToPixel(it->value));
            bool found = false;
            for (int dx = -2; dx <= 2 && !found; ++dx)
                for (int dy = -2; dy <= 2 && !found; ++dy)
                    found = image.valid(x + dx, y + dy) && (image.pixel(x + dx, y + dy) & 0xffffff) == (disc & 0xffffff);
            seen += found;
        }
        QCOMPARE(markers, 10);
        QVERIFY2(seen == markers, qPrintable(QString("%1 of %2 of the shown plan's steps visible").arg(seen).arg(markers)));
    }

    void theArmsPlanIsDrawnOnceItsBrokenLinkIsMended()
    {
        // A project saved with a link length of -1 m (the hexapod active), opened, the arm chosen and
        // the length mended: the plots showed the file's plan as current, the canvas no plan at all.
        QTemporaryDir dir;
        const QString file = dir.filePath("broken-link.json");
        QVector<QPointF> planned;
        {
            ScriptedDialogs d;
            MainWindow w(&d);
            QVERIFY(showLarge(w));
            w.document().edit("small", [](Project& p) {
                p.activate(SerialArmCase::kKind);
                auto& arm = p.robotCase<SerialArmCase>();
                arm.scenario.method = IkMethod::Newton;
                arm.scenario.trajectory.threads = 1;
                arm.scenario.pathSpec.count = 200;
                arm.planning.intervals = 10;
            });
            QVERIFY(runAndWait(w, "solveIk"));
            QVERIFY(runAndWait(w, "plan"));
            planned = w.findChild<widgets::ArmCanvas*>()->plannedPath();
            QCOMPARE(planned.size(), qsizetype(11));
            QAbstractItemModel* links = w.findChild<QTableView*>("linkTable")->model();
            QVERIFY(links->setData(links->index(1, widgets::LinkTableModel::Length), "-1000", Qt::EditRole));
            w.document().edit("robot", [](Project& p) { p.activate(GoughStewartCase::kKind); });
            d.nextFile = file;
            w.action("saveAs")->trigger();
            QVERIFY2(w.statusSummary().startsWith("Saved"), qPrintable(w.statusSummary()));
        }
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        QVERIFY(w.openProject(file));
        // Said on opening (it was said nowhere until the arm was chosen).
        QVERIFY2(w.statusSummary().contains("not checked until it is chosen: the serial arm: serial-arm.robot.links[1].length must be > 0"),
                 qPrintable(w.statusSummary()));
        w.document().edit("robot", [](Project& p) { p.activate(SerialArmCase::kKind); });
        QVERIFY(w.planIsStale());
        auto* canvas = w.findChild<widgets::ArmCanvas*>();
        QVERIFY(canvas->isStale());
        QAbstractItemModel* links = w.findChild<QTableView*>("linkTable")->model();
        QVERIFY(links->setData(links->index(1, widgets::LinkTableModel::Length), "500", Qt::EditRole));
        QVERIFY(!w.planIsStale());
        QVERIFY(!canvas->isStale());
        // The plan on the canvas is the one planned, through the arm it was planned for.
        QCOMPARE(canvas->plannedPath().size(), planned.size());
        for (qsizetype k = 0; k < planned.size(); ++k)
            QVERIFY(std::hypot(canvas->plannedPath()[k].x() - planned[k].x(), canvas->plannedPath()[k].y() - planned[k].y()) < 1e-12);
        w.document().markSaved();
    }

    void theSolverOptionsSayWhatF6RunsAlongThePath()
    {
        // Along the arm's path the toolbar said "Plan (barrier, along the path)" and F6 ran the
        // barrier method, while the Solver options said "Planner (F6): interior point".
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        w.document().edit("arm", [](Project& p) { p.activate(SerialArmCase::kKind); });
        auto* note = w.findChild<QLabel*>("plannerNote");
        QVERIFY(note);
        QVERIFY(note->text().isEmpty() && note->isHidden());
        auto* timing = w.findChild<QComboBox*>("armTiming");
        QVERIFY(timing);
        timing->setCurrentIndex(1);
        emit timing->activated(1);  // what a user's pick sends
        QVERIFY(w.document().project().robotCase<SerialArmCase>().planning.timing == ArmTiming::AlongPath);
        // Its undo step is named for the setting ("Undo Plan" read as undoing a run).
        QCOMPARE(w.document().undoStack()->undoText(), QString("Plan mode"));
        QVERIFY(!note->isHidden());
        QVERIFY2(note->text().startsWith("F6 runs barrier for the serial arm"), qPrintable(note->text()));
        QVERIFY(w.action("plan")->text().contains("barrier"));
        w.document().edit("Ipopt", [](Project& p) { p.planner.solver = PlannerKind::Ipopt; });
        QVERIFY(note->isHidden());  // Ipopt is Ipopt along the path too
        w.document().undoStack()->undo();
        w.document().undoStack()->undo();
        QVERIFY(note->isHidden());
    }

    void theConvergencePlotShowsTheAxesOfWhatRan()
    {
        // An interior point's plan alone drew an empty "AL inner iterations" axis, 0 .. 1 in steps
        // of 0.2, under its own; an AL plan alone an empty axis on top; counts read 2.5 and 7.5.
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        useSmallPkm(w);
        QCustomPlot* plot = w.plots().panel("Convergence")->plot();
        const auto wholeTicks = [plot](QCPAxis* axis) {
            plot->replot();
            const QVector<double> ticks = axis->tickVector();
            return !ticks.isEmpty() && std::all_of(ticks.begin(), ticks.end(), [](double t) { return t == std::round(t); });
        };
        QVERIFY(runAndWait(w, "planInteriorPoint"));
        QVERIFY(!plot->xAxis->visible());
        QVERIFY(plot->xAxis2->visible());
        QVERIFY(wholeTicks(plot->xAxis2));
        QVERIFY(runAndWait(w, "planAl"));
        QVERIFY(plot->xAxis->visible());
        QVERIFY(!plot->xAxis2->visible());
        QVERIFY(wholeTicks(plot->xAxis));
        QVERIFY(runAndWait(w, "compare"));
        QVERIFY(plot->xAxis->visible() && plot->xAxis2->visible());
        QVERIFY(wholeTicks(plot->xAxis) && wholeTicks(plot->xAxis2));
        // Zoomed in on a few iterations (a solve of ten), still whole numbers.
        plot->xAxis->setRange(0.0, 9.0);
        plot->xAxis2->setRange(0.0, 3.0);
        QVERIFY(wholeTicks(plot->xAxis) && wholeTicks(plot->xAxis2));
    }

    void aRefusedCellsLineGoesWithTheNextEdit()
    {
        // "link 2, length [mm]: 'abc' is not a number; it stays 500" stayed on the status line while
        // -5, 1e30 and a bad N were entered after it (the right of the bar said each of those).
        ScriptedDialogs d;
        MainWindow w(&d);
        QVERIFY(showLarge(w));
        w.document().edit("arm", [](Project& p) { p.activate(SerialArmCase::kKind); });
        QVERIFY(waitForRuns(w));
        QAbstractItemModel* links = w.findChild<QTableView*>("linkTable")->model();
        QVERIFY(!links->setData(links->index(1, widgets::LinkTableModel::Length), "abc", Qt::EditRole));
        QVERIFY2(w.statusSummary().contains("'abc' is not a number"), qPrintable(w.statusSummary()));
        QVERIFY(links->setData(links->index(1, widgets::LinkTableModel::Length), "-5", Qt::EditRole));
        QVERIFY2(!w.statusSummary().contains("'abc'"), qPrintable(w.statusSummary()));
        // Refused again, then an undo: the line goes too.
        QVERIFY(!links->setData(links->index(1, widgets::LinkTableModel::Length), "xyz", Qt::EditRole));
        QVERIFY(w.statusSummary().contains("'xyz' is not a number"));
        w.document().undoStack()->undo();
        QVERIFY(waitForRuns(w));
        QVERIFY2(!w.statusSummary().contains("'xyz'"), qPrintable(w.statusSummary()));
        w.document().markSaved();
    }

    void aRecoveredProjectKeepsItsFileAndItsLastPlan()
    {
        // Killed three minutes after its last edit, with a study and a plan made since: recovered as
        // "untitled*" from the autosave of that edit, its file forgotten, the plan and study lost.
        QTemporaryDir autosaves, files;
        const QString file = files.filePath("pkm.json");
        ScriptedDialogs d;
        {
            auto* crashed = new MainWindow(&d, autosaves.path());
            crashed->offerRecovery();
            useSmallPkm(*crashed);
            crashed->document().edit("eta", [](Project& p) { p.robotCase<PlanarPkmCase>().settings.weights.iota = 0.6; });
            QCOMPARE(QDir(autosaves.path()).entryList({"autosave-*"}).size(), 1);  // untitled: no file name beside it
            // Saved: nothing left to recover (a Save As then a crash brought the work back under the
            // name of the file before, which Save then overwrote).
            QVERIFY(crashed->saveProjectAs(file));
            QVERIFY2(QDir(autosaves.path()).entryList({"autosave-*"}).isEmpty(), qPrintable(QDir(autosaves.path()).entryList().join(", ")));
            crashed->document().edit("iota", [](Project& p) { p.robotCase<PlanarPkmCase>().settings.weights.iota = 0.7; });
            QVERIFY(runAndWait(*crashed, "plan"));  // after the last edit
            QVERIFY(crashed->lastPlan(PlannerKind::InteriorPoint));
            crashed->runs().waitForIdle();
            delete crashed;  // no clean exit: the autosave stays
        }
        d.recoverAnswer = true;
        MainWindow w(&d, autosaves.path());
        w.offerRecovery();
        QCOMPARE(w.document().project().robotCase<PlanarPkmCase>().settings.weights.iota, 0.7);
        QCOMPARE(w.document().fileName(), file);
        QVERIFY(w.windowTitle().startsWith("pkm.json"));
        QVERIFY(w.document().isModified());
        const auto plan = w.lastPlan(PlannerKind::InteriorPoint);
        QVERIFY2(plan && !w.planIsStale(), qPrintable(w.statusSummary()));
        QVERIFY2(w.statusSummary().contains("Restored from the project"), qPrintable(w.statusSummary()));
        w.close();
        QVERIFY2(QDir(autosaves.path()).entryList(QDir::Files).isEmpty(), qPrintable(QDir(autosaves.path()).entryList(QDir::Files).join(", ")));
    }
};

QTEST_MAIN(TestGuiFourthSession)
#include "test_gui_fourth_session.moc"
