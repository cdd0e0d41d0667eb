// MainWindow's menus and toolbar: every action the window offers, by object name (the tests and
// the help texts find them so), with its shortcut and what it does. Kept apart from MainWindow.cpp,
// which says how the window's state follows the document and the runs.

#include "MainWindow.h"

#include "HelpTexts.h"
#include "StudyController.h"
#include "UserGuide.h"
#include "WindowExports.h"
#include "io/ArmScenarioNaming.h"
#include "io/PathCsv.h"
#include "run/ProjectRuns.h"

#include <QAction>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QThread>
#include <QToolBar>

namespace variplan::gui {

void MainWindow::buildActions()
{
    auto add = [this](QMenu* menu, const QString& name, const QString& text, const QKeySequence& key, auto slot) {
        auto* a = new QAction(text, this);
        a->setObjectName(name);
        if (!key.isEmpty()) a->setShortcut(key);
        connect(a, &QAction::triggered, this, slot);
        menu->addAction(a);
        actions_[name] = a;
        return a;
    };
    QMenu* file = menuBar()->addMenu(tr("&File"));
    add(file, "new", tr("&New"), QKeySequence::New, [this] {
        if (!files_->maybeSave()) return;
        doc_.reset(Project::defaults(), {});
        onProjectOpened();
    });
    add(file, "open", tr("&Open..."), QKeySequence::Open, [this] { files_->askAndOpen(); });
    files_->attachRecentMenu(file->addMenu(tr("Open &Recent")));
    add(file, "save", tr("&Save"), QKeySequence::Save, [this] { files_->save(); });
    // Spelled out: QKeySequence::SaveAs is empty where no desktop theme gives it.
    add(file, "saveAs", tr("Save &As..."), QKeySequence(tr("Ctrl+Shift+S")), [this] { files_->askAndSaveAs(); });
    file->addSeparator();
    add(file, "importCsv", tr("&Import path CSV..."), QKeySequence(), [this] {
        if (!hasIkPath(doc_.project())) return;
        const QString f = files_->askOpenFile(tr("Import path (x,y per line, m)"), "CSV (*.csv);;All files (*)");
        if (f.isEmpty()) return;
        // Read and checked first: a malformed file is refused with its line, the path unchanged.
        try {
            (void)loadPathCsv(f.toStdString());
        } catch (const std::exception& e) {
            dialogs_->showError(this, tr("Import path CSV"), QString::fromUtf8(e.what()));
            return;
        }
        doc_.edit(tr("Import path CSV"), [&f](Project& p) {
            PathSpec& s = p.active().ikScenario()->pathSpec;
            s.type = "csv";
            s.file = QFileInfo(f).absoluteFilePath().toStdString();
            nameAfterItsPath(*p.active().ikScenario(), &p.name);
        });
        ikFollower_.keepCurrent(true);  // (the edit has started it, unless a run of another kind goes on)
    });
    add(file, "exportJoints", tr("Export &joints CSV..."), QKeySequence(tr("Ctrl+E")), [this] { exports_->askAndExportJoints(); });
    add(file, "exportPlan", tr("Export &plan CSV..."), QKeySequence(tr("Ctrl+Shift+E")), [this] { exports_->askAndExportPlan(); });
    add(file, "exportStudy", tr("Export &study CSV..."), QKeySequence(), [this] { exports_->askAndExportStudies(); });
    add(file, "exportPlots", tr("Export plots PNG/PDF..."), QKeySequence(), [this] { exports_->askAndExportPlots(); });
    add(file, "exportAnimation", tr("Export &animation..."), QKeySequence(), [this] { exports_->askAndExportAnimation(); });
    // The menu says whether videos can be made: ffmpeg is looked for each time it opens (installed
    // while the window runs, it is found).
    connect(file, &QMenu::aboutToShow, this, [this] { exports_->refreshAnimationAction(actions_.value("exportAnimation")); });
    exports_->refreshAnimationAction(actions_.value("exportAnimation"));
    file->addSeparator();
    add(file, "quit", tr("&Quit"), QKeySequence::Quit, [this] { close(); });

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = doc_.undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcuts(QKeySequence::Undo);
    undo->setObjectName("undo");
    QAction* redo = doc_.undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcuts(QKeySequence::Redo);
    redo->setObjectName("redo");
    edit->addAction(undo);
    edit->addAction(redo);
    actions_["undo"] = undo;
    actions_["redo"] = redo;
    // (Undo and redo bring back other inputs: refreshFromDocument re-solves the IK as after an edit.)

    QMenu* run = menuBar()->addMenu(tr("&Run"));
    add(run, "solveIk", tr("&Solve IK"), QKeySequence(tr("F5")), [this] {
        if (commitTypedValues()) solveIk();
    });
    // F6 plans with the project's planner (the interior point unless the project names another;
    // refreshValidation names it), the others with one solver each.
    add(run, "plan", tr("&Plan"), QKeySequence(tr("F6")), [this] { plan(doc_.project().planner.solver); });
    add(run, "planInteriorPoint", tr("Plan with the i&nterior point"), QKeySequence(tr("Ctrl+F6")),
        [this] { plan(PlannerKind::InteriorPoint); });
    add(run, "planAl", tr("Plan with the &augmented Lagrangian (AL)"), QKeySequence(), [this] { plan(PlannerKind::AugmentedLagrangian); });
    add(run, "planIpopt", tr("Plan with &Ipopt"), QKeySequence(tr("Shift+F6")), [this] { plan(PlannerKind::Ipopt); });
    add(run, "compare", tr("&Compare the planners (AL, interior point, Ipopt)"), QKeySequence(tr("F7")), [this] { compare(); });
    // Re-plans after an edit start from the last AL plan of the same robot and N (issue 8's warm
    // start: a neighbouring solution is worth far more than the kinematic start; docs/benchmarks.md "Parameter studies").
    QAction* warm = run->addAction(tr("&Warm-start AL re-plans from the last plan"));
    warm->setObjectName("warmStartReplans");
    warm->setCheckable(true);
    warm->setChecked(QSettings().value("planner/warmStartReplans", true).toBool());
    connect(warm, &QAction::toggled, this, [](bool on) { QSettings().setValue("planner/warmStartReplans", on); });
    actions_["warmStartReplans"] = warm;
    add(run, "speedUp", tr("&Measure speed-up"), QKeySequence(tr("F8")), [this] {
        if (!commitTypedValues() || !validateIkInputs(doc_.project()).ok()) return;  // a value just committed may be refused
        const ArmScenario* ik = doc_.project().active().ikScenario();
        if (!ik) return;
        // The paper's row for the shape on screen: by the path's type, not the scenario's name (a
        // path drawn over seed000-circle kept its name and got the paper's circle as reference).
        plots_.beginSpeedUp(QString::fromStdString(ik->pathSpec.type));
        speedUpInputs_ = speedUpFingerprint(doc_.project());
        runs_.startSpeedUp(doc_.project(), std::max(4, QThread::idealThreadCount()), 5);
    });
    add(run, "study", tr("Run s&tudy..."), QKeySequence(tr("F9")), [this] {
        if (commitTypedValues()) studies_->askAndRun(ikOnScreen());
    });
    // The robots' own actions (the arm's replay of its IK batches), shown while each is active.
    for (const auto& r : robots_)
        for (QAction* a : r->actions()) {
            a->setParent(this);
            a->setProperty("robotKind", QString::fromStdString(r->kind()));
            run->addAction(a);
            actions_[a->objectName()] = a;
        }
    // The IK path's actions, for a robot planned along one.
    ikPathActions_ = {actions_["importCsv"], actions_["exportJoints"], actions_["solveIk"], actions_["speedUp"]};
    QAction* cancel = add(run, "cancel", tr("Ca&ncel"), QKeySequence(Qt::Key_Escape), [this] {
        runs_.cancel();
        for (const auto& r : robots_) r->cancel();
    });
    cancel->setEnabled(false);

    QMenu* help = helpMenu_ = menuBar()->addMenu(tr("&Help"));
    add(help, "userGuide", tr("&User guide"), QKeySequence(Qt::Key_F1), [this] {
        // One guide window, raised when asked again; not modal, so it stays open beside the work.
        auto* guide = findChild<UserGuide*>();
        if (!guide) guide = new UserGuide(this);
        guide->show();
        guide->raise();
    });
    add(help, "about", tr("&About VariPlan"), QKeySequence(), [this] {
        dialogs_->showText(this, tr("About VariPlan"), aboutText());
    });
    add(help, "references", tr("&References"), QKeySequence(), [this] {
        dialogs_->showText(this, tr("References"), referencesText());
    });

    QToolBar* tb = addToolBar(tr("Main"));
    tb->setObjectName("mainToolBar");
    for (const char* n : {"new", "open", "save", "solveIk", "plan", "compare", "speedUp", "study", "cancel"}) tb->addAction(actions_[n]);
    tb->addAction(undo);
    tb->addAction(redo);
}

void MainWindow::refreshPlannerActionTexts()
{
    // The menus and the toolbar name what a click runs: along the arm's path the AL's and the interior
    // point's place is the barrier method's (the Plan button said "interior point, the default" over
    // a barrier plan, Compare "AL, interior point, Ipopt" over two columns).
    const RobotCase& robot = doc_.project().active();
    const auto name = [&robot](PlannerKind k) { return QString::fromStdString(robot.plannerName(k)); };
    const auto mapped = [&](PlannerKind k) { return name(k) != QString::fromStdString(displayName(k)); };
    const PlannerKind planner = doc_.project().planner.solver;
    actions_["plan"]->setText(mapped(planner) ? tr("&Plan (%1, along the path)").arg(name(planner))
                                              : tr("&Plan (%1%2)").arg(name(planner))
                                                    .arg(planner == PlannerSettings().solver ? tr(", the default") : tr(", the project's planner")));
    for (const auto& [action, kind] : {std::pair{"planInteriorPoint", PlannerKind::InteriorPoint}, std::pair{"planAl", PlannerKind::AugmentedLagrangian},
                                       std::pair{"planIpopt", PlannerKind::Ipopt}}) {
        QAction* a = actions_[action];
        if (!a->property("baseText").isValid()) a->setProperty("baseText", a->text());
        const QString base = a->property("baseText").toString();
        a->setText(mapped(kind) ? tr("%1: along the path, %2").arg(base, name(kind)) : base);
    }
    QStringList compared;
    for (PlannerKind k : {PlannerKind::AugmentedLagrangian, PlannerKind::InteriorPoint, PlannerKind::Ipopt})
        if (!compared.contains(name(k))) compared << name(k);
    actions_["compare"]->setText(tr("&Compare the planners (%1)").arg(compared.join(", ")));
}

}  // namespace variplan::gui
