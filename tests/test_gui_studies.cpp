// Studies in the window (issue 22): Run > Run study asks which of the active robot's parameters to
// sweep, its values and the solver; the points are those the core computes; a study belongs to its
// robot and its inputs (another robot's is never drawn, an edit marks it stale, an undo makes it
// current again) and a saved project reopens with its studies.

#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "PlotPanel.h"
#include "StudyController.h"
#include "StudyDialog.h"
#include "WindowDriver.h"
#include "robots/FiveBarCase.h"
#include "robots/PlanarPkmCase.h"
#include "studies/PlanningStudies.h"
#include "studies/SavedStudies.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QJsonArray>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTemporaryDir>
#include <qcustomplot.h>
#include <QtTest>

using namespace variplan;
using namespace variplan::gui;

namespace {
widgets::PlotPanel* sensitivity(MainWindow& w) { return w.plots().panel("Sensitivity"); }
widgets::PlotPanel* pareto(MainWindow& w) { return w.plots().panel("Pareto front"); }

StudySettings legMassStudy()
{
    StudySettings s;
    s.parameter = "leg-mass";
    s.values = {3.0, 5.07, 8.0};
    s.solver = PlannerKind::InteriorPoint;
    return s;
}
}  // namespace

class TestGuiStudies : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void theDialogOffersTheRobotsParametersAndRefusesValuesItCannotRead()
    {
        const Project p = loadProject("pkm-line");
        const std::vector<StudyParameterSpec> parameters = p.active().studyParameters();
        StudySettings offered;
        offered.parameter = "ee-mass";
        offered.values = {10.0, 30.0};
        StudyDialog dialog(parameters, offered);
        auto* parameter = dialog.findChild<QComboBox*>("studyParameter");
        auto* values = dialog.findChild<QLineEdit*>("studyValues");
        auto* solver = dialog.findChild<QComboBox*>("studySolver");
        auto* warm = dialog.findChild<QCheckBox*>("studyWarmStart");
        auto* run = dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
        QVERIFY(parameter && values && solver && warm && run);
        // The planar PKM's four: the time weight, then its masses, each named with its unit.
        QCOMPARE(parameter->count(), 4);
        QVERIFY(parameter->itemText(0).contains("time weight"));
        QStringList items;
        for (int i = 0; i < parameter->count(); ++i) items << parameter->itemText(i);
        QVERIFY2(items.join("|").contains("leg mass (each) [kg]") && items.join("|").contains("slider mass (each) [kg]"), qPrintable(items.join("|")));
        // What was offered: its parameter with its values, Ipopt, 2 plans.
        QCOMPARE(parameter->currentData().toString(), QString("ee-mass"));
        QCOMPARE(values->text(), QString("10, 30"));
        QVERIFY2(dialog.note().contains("2 plans with Ipopt"), qPrintable(dialog.note()));
        QVERIFY(!warm->isEnabled());  // a warm start is the AL's
        // Another parameter starts from its own sweep; typing a bad entry says which and keeps Run off.
        parameter->setCurrentIndex(parameter->findData("leg-mass"));
        QCOMPARE(values->text(), QString("2, 3.5, 5.07, 7, 10"));
        values->setFocus();
        values->selectAll();
        QTest::keyClicks(values, "3, 4x, 5");
        QVERIFY2(dialog.note().contains("'4x' is not a number"), qPrintable(dialog.note()));
        QVERIFY(!run->isEnabled());
        QVERIFY(!dialog.valid());
        values->selectAll();
        QTest::keyClicks(values, "3,5");
        QVERIFY(run->isEnabled());
        // Back to ee-mass and again: each parameter keeps what was typed for it.
        parameter->setCurrentIndex(parameter->findData("ee-mass"));
        QCOMPARE(values->text(), QString("10, 30"));
        parameter->setCurrentIndex(parameter->findData("leg-mass"));
        QCOMPARE(values->text(), QString("3,5"));
        solver->setCurrentIndex(solver->findData("al"));
        QVERIFY(warm->isEnabled());
        QTest::mouseClick(warm, Qt::LeftButton, {}, QPoint(4, warm->height() / 2));
        const StudySettings chosen = dialog.settings();
        QCOMPARE(QString::fromStdString(chosen.parameter), QString("leg-mass"));
        QCOMPARE(chosen.values, (std::vector<double>{3.0, 5.0}));
        QVERIFY(chosen.solver == PlannerKind::AugmentedLagrangian);
        QVERIFY(!chosen.warmStart);
    }

    void f9RunsTheStudyTheDialogChoseWithTheCoresNumbers()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        d.studyAnswer = legMassStudy();
        w.action("study")->trigger();
        QVERIFY(waitForRuns(w));
        // The dialog was offered the PKM's parameters, the time weight first.
        QCOMPARE(static_cast<int>(d.offeredParameters.size()), 4);
        QCOMPARE(QString::fromStdString(d.offeredStudy.parameter), QString("iota"));
        auto* plot = sensitivity(w);
        QCOMPARE(plot->plot()->xAxis->label(), QString("leg mass (each) [kg]"));
        QVERIFY2(plot->plot()->graph(0)->name().contains("interior point"), qPrintable(plot->plot()->graph(0)->name()));
        QVERIFY2(w.statusSummary().contains("leg mass") && w.statusSummary().contains("3 of 3 plans succeeded"), qPrintable(w.statusSummary()));
        // The core's study of the same project: the same points, bit for bit.
        StudyOptions o;
        o.solver = PlannerKind::InteriorPoint;
        const std::vector<StudyPoint> core = runProjectStudy(w.document().project(), StudyParameter::LegMass, legMassStudy().values, o);
        QCOMPARE(plot->pointCount(0), 3);
        for (int i = 0; i < 3; ++i) {
            QCOMPARE(plot->key(0, i), core[static_cast<std::size_t>(i)].parameter);
            QCOMPARE(plot->value(0, i), core[static_cast<std::size_t>(i)].work);
            QCOMPARE(plot->value(1, i), core[static_cast<std::size_t>(i)].travelTime);
        }
        QVERIFY(plot->note().isEmpty());
        // F9 again offers what was last run for this robot; cancelled, nothing runs.
        d.studyAnswer.reset();
        w.action("study")->trigger();
        QCOMPARE(QString::fromStdString(d.offeredStudy.parameter), QString("leg-mass"));
        QVERIFY(!w.runs().isRunning());
        // A time-weight sweep goes to the Pareto front and leaves the sensitivity as it was.
        StudySettings iota;
        iota.values = {0.5, 1.0, 2.0};
        QVERIFY(w.runStudy(iota) && waitForRuns(w));
        QCOMPARE(pareto(w)->pointCount(0), 3);
        QCOMPARE(plot->pointCount(0), 3);
        // The read-out under the cursor names the front's point there (sorted by T, the front's
        // key, though the study ran in the order of its weights).
        QCustomPlot* front = pareto(w)->plot();
        front->replot();
        for (int k = 0; k < 3; ++k) {
            const double t = pareto(w)->key(0, k), work = pareto(w)->value(0, k);
            const QString text = pareto(w)->crossHairAt(QPointF(front->xAxis->coordToPixel(t), front->yAxis->coordToPixel(work)));
            // "time weight ι swept (Ipopt): 207.76 at 1.1037": the point's work, to the axis' resolution.
            const QString series = text.section('\n', 1);
            const double read = series.section(": ", 1).section(' ', 0, 0).toDouble();
            QVERIFY2(std::abs(read - work) <= 1e-3 * std::abs(work), qPrintable(series + " / " + QString::number(work)));
            // ... and the weight that made it: the k-th shortest T is the largest weight's.
            const QString weight = QString("(ι = %1)").arg(iota.values[static_cast<std::size_t>(2 - k)], 0, 'g', 6);
            QVERIFY2(series.contains(weight), qPrintable(series + " / " + weight));
        }
        // Off the points, no weight is named.
        const QString between = pareto(w)->crossHairAt(QPointF(front->xAxis->coordToPixel(0.5 * (pareto(w)->key(0, 0) + pareto(w)->key(0, 1))),
                                                               front->yAxis->coordToPixel(pareto(w)->value(0, 0)) - 40));
        QVERIFY2(!between.contains("ι ="), qPrintable(between));
        QVERIFY(pareto(w)->plot()->graph(0)->name().contains("Ipopt"));
    }

    void aStudyBelongsToItsRobotAndGoesStaleWithAnEdit()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        QVERIFY(w.runStudy(legMassStudy()) && waitForRuns(w));
        QCOMPARE(sensitivity(w)->pointCount(0), 3);
        // Another robot: none of the PKM's points on its plots.
        w.document().edit("five-bar", [](Project& p) { p.activate(FiveBarCase::kKind); });
        QCOMPARE(sensitivity(w)->plot()->graphCount(), 0);
        QCOMPARE(pareto(w)->plot()->graphCount(), 0);
        QVERIFY(sensitivity(w)->plot()->xAxis->label() != "leg mass (each) [kg]");
        // Back: the PKM's study, current.
        w.action("undo")->trigger();
        QCOMPARE(sensitivity(w)->pointCount(0), 3);
        QVERIFY(sensitivity(w)->note().isEmpty());
        // An edit marks it stale, an undo makes it current again.
        w.document().edit("iota", [](Project& p) { p.robotCase<PlanarPkmCase>().settings.weights.iota = 2.0; });
        QVERIFY2(sensitivity(w)->note().contains("stale"), qPrintable(sensitivity(w)->note()));
        w.action("undo")->trigger();
        QVERIFY(sensitivity(w)->note().isEmpty());
        // An edit of the very parameter it sweeps leaves it current: every point sets that anyway.
        w.document().edit("leg mass", [](Project& p) { p.active().setStudyParameter("leg-mass", 7.5); });
        QVERIFY2(sensitivity(w)->note().isEmpty(), qPrintable(sensitivity(w)->note()));
        w.action("undo")->trigger();
        // A value the robot refuses: the dialog's check says which before Run, and the study
        // does not start (none of its valid values is half-run either).
        StudySettings negative = legMassStudy();
        negative.values = {-1.0, 3.0};
        d.studyAnswer = negative;
        w.action("study")->trigger();
        // Named as the dialog names it (an eleventh user read "ee-mass", a word the dialog never shows).
        QVERIFY2(d.studyCheck.contains("value -1 of leg mass (each) [kg]") && d.studyCheck.contains("leg_mass"), qPrintable(d.studyCheck));
        QVERIFY(!w.runs().isRunning());
        QVERIFY2(w.statusSummary().contains("Study not run: value -1 of leg mass (each) [kg]"), qPrintable(w.statusSummary()));
        {
            StudyDialog dialog(w.document().project().active().studyParameters(), negative, nullptr,
                               [&](const StudySettings& s) { return QString::fromStdString(studyValueIssue(w.document().project(), s)); });
            QVERIFY2(dialog.note().contains("value -1 of leg-mass"), qPrintable(dialog.note()));
            QVERIFY(!dialog.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->isEnabled());
        }
        // A parameter the robot does not have is refused and said.
        StudySettings torque;
        torque.parameter = "torque-limit";
        torque.values = {10.0};
        QVERIFY(!w.runStudy(torque));
        QVERIFY2(w.statusSummary().contains("torque-limit"), qPrintable(w.statusSummary()));
    }

    void aCancelledStudyKeepsItsPointsMarkedPartial()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        StudySettings many;
        many.values.clear();
        for (int i = 1; i <= 400; ++i) many.values.push_back(0.05 * i);
        // The elapsed time is the study's own from its start, not the plan's before it.
        QVERIFY(runAndWait(w, "planAl"));
        auto* elapsed = w.findChild<QLabel*>("elapsed");
        QVERIFY(elapsed);
        QVERIFY(w.runStudy(many));
        QCOMPARE(elapsed->text(), QString("0.00 s"));
        QElapsedTimer t;
        t.start();
        while ((pareto(w)->pointCount(0) == 0 || t.elapsed() < 600) && t.elapsed() < 60000) QTest::qWait(5);
        QVERIFY2(elapsed->text().chopped(2).toDouble() >= 0.25, qPrintable(elapsed->text()));
        w.action("cancel")->trigger();
        QVERIFY(waitForRuns(w));
        const int shown = pareto(w)->pointCount(0);
        QVERIFY(shown > 0 && shown < 400);
        QVERIFY2(pareto(w)->note().contains("partial: cancelled"), qPrintable(pareto(w)->note()));
        QVERIFY2(w.statusSummary().contains("cancelled after"), qPrintable(w.statusSummary()));
    }

    void aSavedProjectReopensWithItsStudiesAndTheirStaleState()
    {
        QTemporaryDir dir;
        const QString file = dir.filePath("studied.json"), staleFile = dir.filePath("stale.json");
        QVector<double> work;
        {
            ScriptedDialogs d;
            MainWindow w(&d);
            w.show();
            useSmallPkm(w);
            QVERIFY(w.runStudy(legMassStudy()) && waitForRuns(w));
            StudySettings iota;
            iota.values = {0.5, 2.0};
            QVERIFY(w.runStudy(iota) && waitForRuns(w));
            for (int i = 0; i < 3; ++i) work << sensitivity(w)->value(0, i);
            QVERIFY(w.saveProjectAs(file));
            // Neither study sweeps the end effector's mass: both stale (an edit of ι would leave the
            // Pareto front current, since it sets ι at every point).
            w.document().edit("mass", [](Project& p) { p.robotCase<PlanarPkmCase>().pkm.endEffectorMass = 25.0; });
            QVERIFY(w.saveProjectAs(staleFile));
        }
        {
            // The file keeps both, with the inputs they were run on.
            const std::vector<SavedStudy> saved = savedStudies(loadProject(file.toStdString()));
            QCOMPARE(static_cast<int>(saved.size()), 2);
            ScriptedDialogs d;
            MainWindow w(&d);
            w.show();
            QVERIFY(w.openProject(file));
            QCOMPARE(sensitivity(w)->pointCount(0), 3);
            QCOMPARE(pareto(w)->pointCount(0), 2);
            for (int i = 0; i < 3; ++i) QCOMPARE(sensitivity(w)->value(0, i), work[i]);
            QCOMPARE(sensitivity(w)->plot()->xAxis->label(), QString("leg mass (each) [kg]"));
            QVERIFY(sensitivity(w)->note().isEmpty() && pareto(w)->note().isEmpty());
            QVERIFY(!w.runs().isRunning());  // shown without solving
        }
        {
            ScriptedDialogs d;
            MainWindow w(&d);
            w.show();
            QVERIFY(w.openProject(staleFile));
            QVERIFY2(sensitivity(w)->note().contains("stale"), qPrintable(sensitivity(w)->note()));
            QVERIFY(pareto(w)->note().contains("stale"));
            for (int i = 0; i < 3; ++i) QCOMPARE(sensitivity(w)->value(0, i), work[i]);
        }
        {
            // A broken section is named and the project still opens.
            Project p = loadProject(file.toStdString());
            QJsonArray studies = p.results.value("studies").toArray();
            QJsonObject first = studies[0].toObject();
            first.insert("solver", "newton");
            studies[0] = first;
            p.results["studies"] = studies;
            const QString broken = dir.filePath("broken.json");
            saveProjectFile(p, broken.toStdString());
            ScriptedDialogs d;
            MainWindow w(&d);
            w.show();
            QVERIFY(w.openProject(broken));
            QVERIFY2(w.statusSummary().contains("results.studies[0].solver"), qPrintable(w.statusSummary()));
            QCOMPARE(sensitivity(w)->plot()->graphCount(), 0);
            QVERIFY(w.document().project().activeKind() == PlanarPkmCase::kKind);
        }
    }

    void aStudysCancelledPlansAreNotCountedAsFailed()
    {
        // Cancelled after 13 of 15: "2 of 13 plans failed (not drawn): cancelled at 5, 15" counted the
        // two plans the Cancel stopped as failures.
        PlotBoard board;  // alone: it used to leave a connection into itself behind (a later test crashed)
        StudyRun run;
        run.axis = "payload mass [kg]";
        run.cancelled = true;
        const auto point = [](double v, PlanStatus s, const char* message = "") {
            StudyPoint pt;
            pt.parameter = v;
            pt.status = s;
            pt.message = message;
            pt.travelTime = 1.0 + v * 1e-3;
            pt.work = 2.0;
            return pt;
        };
        run.points = {point(1, PlanStatus::Optimal), point(2, PlanStatus::Optimal), point(5, PlanStatus::Cancelled),
                      point(15, PlanStatus::Cancelled), point(400, PlanStatus::Infeasible, "converged to a point of local infeasibility"),
                      point(500, PlanStatus::Failed, "no step"), point(600, PlanStatus::Failed, "no step")};
        board.showStudy(false, &run, QString());
        const QString note = board.panel("Sensitivity")->note();
        QVERIFY2(note.contains("3 of 7 plans failed (not drawn)"), qPrintable(note));
        QVERIFY2(note.contains(QString::fromStdString(toString(PlanStatus::Infeasible)) + " at 400 (converged to a point of local infeasibility)"), qPrintable(note));
        QVERIFY2(note.contains(QString::fromStdString(toString(PlanStatus::Failed)) + " at 500, 600 (at 500: no step)"), qPrintable(note));
        QVERIFY2(note.contains("2 cancelled while solving (not drawn): at 5, 15"), qPrintable(note));
        QVERIFY2(!note.contains(QString::fromStdString(toString(PlanStatus::Cancelled)) + " at"), qPrintable(note));
    }

    void aStudysFailuresAreNamedAndItsCsvIsTheClis()
    {
        // A seventh session: "6 of 16 plans failed (not drawn)", and no way to tell which or to
        // write the study out (the CLI writes it with --out). The note names the values and how they
        // ended; File > Export study CSV writes the CLI's file, asking first when it is stale.
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        w.document().edit("robot", [](Project& p) { p.activate(PlanarPkmCase::kKind); });
        StudySettings mass;
        mass.parameter = "ee-mass";
        mass.values = {1.0, 40.0};
        mass.solver = PlannerKind::InteriorPoint;
        QVERIFY(w.runStudy(mass) && waitForRuns(w));
        StudyOptions o;
        o.solver = PlannerKind::InteriorPoint;
        const std::vector<StudyPoint> points = runProjectStudy(w.document().project(), StudyParameter::EndEffectorMass, mass.values, o);
        QVERIFY(points[0].status == PlanStatus::Optimal && !(points[1].status == PlanStatus::Optimal || points[1].status == PlanStatus::Acceptable));
        const QString named = QString("1 of 2 plans failed (not drawn): %1 at 40").arg(QString::fromStdString(toString(points[1].status)));
        QVERIFY2(sensitivity(w)->note().contains(named), qPrintable(sensitivity(w)->note()));
        // And why, in the plan's own words (a user saw "infeasible at 5, 1e+30" and could not tell why).
        QVERIFY(!points[1].message.empty());
        // (The value named once: "infeasible at 40 (converged ...)", not "... at 40 (at 40: converged ...)".)
        QVERIFY2(sensitivity(w)->note().contains(named + " (" + QString::fromStdString(points[1].message) + ")"), qPrintable(sensitivity(w)->note()));
        // Too long for one line over the plot: the title and the count on their lines (the centred
        // line lost both ends), the rest cut, whole in the tooltip.
        const QStringList drawn = sensitivity(w)->drawnTitle().split('\n');
        QCOMPARE(drawn.size(), 2);
        QCOMPARE(drawn[0], QString("Sensitivity"));
        QVERIFY2(drawn[1].startsWith("1 of 2 plans failed") && drawn[1].endsWith(QChar(0x2026)), qPrintable(drawn[1]));
        QCOMPARE(sensitivity(w)->plot()->toolTip(), sensitivity(w)->note());
        const std::string core = studyCsvText("ee-mass", points);
        QTemporaryDir dir;
        d.nextFile = dir.filePath("mass.csv");
        w.action("exportStudy")->trigger();
        QFile f(d.nextFile);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll().toStdString(), core);
        QVERIFY(f.remove());
        QVERIFY2(d.errors.isEmpty(), qPrintable(d.errors.join("; ")));
        // Stale: asked; declined, nothing written; accepted, marked in its first line.
        w.document().edit("iota", [](Project& p) { p.robotCase<PlanarPkmCase>().settings.weights.iota = 2.0; });
        d.askAnswer = false;
        w.action("exportStudy")->trigger();
        QVERIFY(!QFile::exists(d.nextFile));
        QVERIFY2(d.questions.last().contains("is stale"), qPrintable(d.questions.last()));
        QVERIFY(w.exportStudyCsv(d.nextFile, false) == false && !QFile::exists(d.nextFile));
        d.askAnswer = true;
        QVERIFY(w.exportStudyCsv(d.nextFile, false));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readLine(), QByteArray("# stale: run on an earlier set-up\n"));
        QCOMPARE(f.readAll().toStdString(), core);
        // A robot without a study says so.
        w.document().edit("robot", [](Project& p) { p.activate(FiveBarCase::kKind); });
        w.action("exportStudy")->trigger();
        QVERIFY2(!d.errors.isEmpty() && d.errors.last().startsWith("There is no study of"), qPrintable(d.errors.join("; ")));
        w.document().markSaved();
    }
};

QTEST_MAIN(TestGuiStudies)
#include "test_gui_studies.moc"
