#include "MainWindow.h"

#include "ArmCanvas.h"
#include "WorkerColours.h"
#include "FieldForm.h"
#include "HexapodCanvas.h"
#include "PkmCanvas.h"
#include "QtPoints.h"
#include "io/FileIo.h"
#include "io/JointCsv.h"
#include "model/Kinematics.h"
#include "robots/GoughStewartCase.h"
#include "robots/PlanarPkmCase.h"
#include "robots/SerialArmCase.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QProgressBar>
#include <QScrollArea>
#include <QSettings>
#include <QStackedWidget>
#include <QStatusBar>
#include <QTableView>
#include <QToolBar>
#include <QVBoxLayout>
#include <cmath>
#include <qcustomplot.h>

namespace variplan::gui {

MainWindow::MainWindow(Dialogs* dialogs, const QString& autosaveDir, QWidget* parent)
    : QMainWindow(parent), ownDialogs_(dialogs ? nullptr : new Dialogs), dialogs_(dialogs ? dialogs : ownDialogs_.get())
{
    setObjectName("mainWindow");
    setWindowTitle("VariPlan");
    armCanvas_ = new widgets::ArmCanvas;
    pkmCanvas_ = new widgets::PkmCanvas;
    canvasStack_ = new QStackedWidget;
    canvasStack_->addWidget(armCanvas_);
    canvasStack_->addWidget(pkmCanvas_);
    hexapodCanvas_ = new widgets::HexapodCanvas;
    canvasStack_->addWidget(hexapodCanvas_);
    auto* central = new QWidget;
    auto* v = new QVBoxLayout(central);
    v->setContentsMargins(0, 0, 0, 0);
    v->addWidget(canvasStack_, 1);
    player_ = new MotionPlayer(doc_, {armCanvas_, pkmCanvas_, hexapodCanvas_}, [this] { return planStale_ ? nullptr : shownRun(); },
                               [this] { return ik_; });
    replay_ = new BatchReplay(armCanvas_, this);
    player_->addToRow(new QLabel(tr("replay")));
    player_->addToRow(replay_->paceBox());
    v->addWidget(player_);
    setCentralWidget(central);

    editors_ = new ProjectEditors(doc_, this);
    files_ = new ProjectFiles(doc_, *dialogs_, this);
    connect(files_, &ProjectFiles::status, this, [this](const QString& m) { summary_->setText(m); });
    connect(files_, &ProjectFiles::opened, this, &MainWindow::onProjectOpened);
    connect(files_, &ProjectFiles::saved, this, &MainWindow::refreshFromDocument);
    buildActions();
    buildDocks();

    progress_ = new QProgressBar;
    progress_->setMaximumWidth(220);
    elapsed_ = new QLabel;
    // A fixed size: a label whose text changes on every tick would otherwise lay the whole window
    // out again each time (measured: ~0.5 ms of the GUI thread per tick during a run).
    elapsed_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    elapsed_->setFixedSize(elapsed_->fontMetrics().horizontalAdvance(QStringLiteral("000000.00 s")) + 8, elapsed_->sizeHint().height());
    summary_ = new QLabel(tr("Ready"));
    summary_->setObjectName("runSummary");
    validation_ = new QLabel;
    validation_->setStyleSheet("color: #b00020;");
    validation_->setObjectName("validationStatus");
    statusBar()->addWidget(summary_, 1);
    statusBar()->addPermanentWidget(validation_);
    statusBar()->addPermanentWidget(elapsed_);
    statusBar()->addPermanentWidget(progress_);

    connect(&doc_, &ProjectDocument::changed, this, &MainWindow::refreshFromDocument);
    // Autosave after every step (the stack's index has moved by then, so "modified" is current).
    // (Not while a drag goes on: its moves merge into one step, saved when the drag ends.)
    connect(doc_.undoStack(), &QUndoStack::indexChanged, this, [this] {
        if (autosave_ && dragId_ == 0 && doc_.isModified()) autosave_->save(projectJsonText(doc_.project()));
    });
    connect(doc_.undoStack(), &QUndoStack::cleanChanged, this, [this] {
        setWindowModified(doc_.isModified());
    });

    // Canvas edits -> document.
    connect(armCanvas_, &widgets::ArmCanvas::waypointsEdited, this, [this](const QVector<QPointF>& w, bool dragging) {
        if (dragging && dragId_ == 0) dragId_ = doc_.beginDrag();
        const int id = dragId_;
        if (!dragging) dragId_ = 0;
        doc_.edit(tr("Edit waypoints"), [&w](Project& p) {
            p.robotCase<SerialArmCase>().scenario.pathSpec.type = "polyline";
            p.robotCase<SerialArmCase>().scenario.pathSpec.vertices.clear();
            for (const QPointF& q : w) p.robotCase<SerialArmCase>().scenario.pathSpec.vertices.emplace_back(q.x(), q.y());
        }, id);
        if (dragging) liveResolve();
        else solveIk();
    });
    connect(armCanvas_, &widgets::ArmCanvas::freeHandDrawn, this, [this](const QVector<QPointF>& stroke) {
        doc_.edit(tr("Draw free-hand"), [&stroke](Project& p) {
            p.robotCase<SerialArmCase>().scenario.pathSpec.type = "polyline";
            p.robotCase<SerialArmCase>().scenario.pathSpec.closed = false;
            p.robotCase<SerialArmCase>().scenario.pathSpec.vertices.clear();
            // Keep every stroke sample 2 mm or more from the last kept one; resampling does the rest.
            for (const QPointF& q : stroke)
                if (p.robotCase<SerialArmCase>().scenario.pathSpec.vertices.empty() || (p.robotCase<SerialArmCase>().scenario.pathSpec.vertices.back() - Point2(q.x(), q.y())).norm() >= 2e-3)
                    p.robotCase<SerialArmCase>().scenario.pathSpec.vertices.emplace_back(q.x(), q.y());
        });
        solveIk();
    });
    connect(armCanvas_, &widgets::ArmCanvas::passagesEdited, this, [this](const QVector<int>& idx, bool dragging) {
        if (dragging && dragId_ == 0) dragId_ = doc_.beginDrag();
        const int id = dragId_;
        if (!dragging) dragId_ = 0;
        doc_.edit(tr("Move passage point"), [&idx](Project& p) {
            p.robotCase<SerialArmCase>().planning.passageIndices.assign(idx.begin(), idx.end());
        }, id);
    });
    connect(armCanvas_, &widgets::ArmCanvas::pathPointPicked, this, [this](int i) { player_->setPosition(i); player_->showAt(i); });
    connect(pkmCanvas_, &widgets::PkmCanvas::pointEdited, this,
            [this](widgets::PkmCanvas::Handle h, int index, QPointF w, bool dragging) {
                if (dragging && dragId_ == 0) dragId_ = doc_.beginDrag();
                const int id = dragId_;
                if (!dragging) dragId_ = 0;
                doc_.edit(tr("Move PKM point"), [&](Project& p) {
                    Eigen::VectorXd x = Eigen::Vector2d(w.x(), w.y());
                    if (h == widgets::PkmCanvas::Handle::Start) p.robotCase<PlanarPkmCase>().settings.start = x;
                    else if (h == widgets::PkmCanvas::Handle::Target) p.robotCase<PlanarPkmCase>().settings.target = x;
                    else p.robotCase<PlanarPkmCase>().settings.passages[static_cast<std::size_t>(index)].position = x;
                }, id);
            });

    // Runs -> plots and canvas.
    connect(&runs_, &RunController::started, this, [this](RunController::Kind kind, const QString& what) {
        runClock_.start();
        summary_->setText(what + "...");
        // An IK run counts its points from the first batch on; the others show a busy bar (its
        // animation repaints continuously, so not while the IK workers need every core).
        if (kind == RunController::Kind::Ik) {
            progress_->setRange(0, std::max<int>(1, static_cast<int>(armCanvas_->pathPoints().size())));
            progress_->setValue(0);
        } else {
            progress_->setRange(0, 0);
        }
        actions_["cancel"]->setEnabled(true);
    });
    connect(&runs_, &RunController::ikPoints, this, [this](const LiveIkBatch& b) {
        QVector<QRgb>& colours = armCanvas_->pointColours();
        if (colours.size() != static_cast<qsizetype>(b.total)) colours = QVector<QRgb>(static_cast<qsizetype>(b.total), 0);
        if (!plots_.ikRunMatches(static_cast<int>(b.total), b.dof)) plots_.beginIk(static_cast<int>(b.total), b.dof, doc_.project().robotCase<SerialArmCase>().scenario.trajectory.resolvedThreads());
        plots_.addIkBatch(b);
        for (std::size_t k = 0; k < b.indices.size(); ++k)
            {
            const PointRecord& r = b.record(k);
            colours[b.indices[k]] = r.status == IkStatus::Unreachable ? kUnreachableColour : workerColour(r.worker);
        }
        armCanvas_->pointsRecoloured(b.indices, 0, b.indices.size());
        replay_->record(b);
        progress_->setRange(0, static_cast<int>(b.total));
        progress_->setValue(static_cast<int>(b.solved));
        elapsed_->setText(tr("%1 s").arg(runClock_.elapsed() / 1000.0, 0, 'f', 2));
    });
    connect(&runs_, &RunController::ikFinished, this, &MainWindow::onIkFinished);
    connect(&runs_, &RunController::planProgress, this, [this](const std::vector<PlanProgress>& r) {
        plots_.addPlanProgress(r);
        const PlanProgress& last = r.back();
        const QString who = last.solver == PlanProgress::Solver::Ipopt ? tr("Ipopt")
                            : last.coarseIntervals > 0 ? tr("AL, continuation at N = %1").arg(last.coarseIntervals)
                                                       : tr("AL");
        summary_->setText(tr("%1: iteration %2, objective %3, violation %4")
                              .arg(who).arg(last.inner)
                              .arg(last.objective, 0, 'g', 8).arg(std::max(last.equalityViolation, last.inequalityViolation), 0, 'e', 1));
        elapsed_->setText(tr("%1 s").arg(runClock_.elapsed() / 1000.0, 0, 'f', 2));
    });
    connect(&runs_, &RunController::planFinished, this, &MainWindow::onPlanFinished);
    connect(&runs_, &RunController::speedUpCells, this, [this](const std::vector<SpeedUpCell>& c) { plots_.addSpeedUpCells(c); });
    connect(&runs_, &RunController::studySamples, this, [this](const std::vector<StudySample>& s) { plots_.addStudySamples(s); });
    connect(&runs_, &RunController::finished, this, [this](RunController::Kind kind, bool cancelled, const QString& error) {
        progress_->setRange(0, 1);
        progress_->setValue(1);
        actions_["cancel"]->setEnabled(false);
        elapsed_->setText(tr("%1 s").arg(runClock_.elapsed() / 1000.0, 0, 'f', 2));
        if (!error.isEmpty()) summary_->setText(tr("Run failed: %1").arg(error));
        else if (cancelled && kind != RunController::Kind::Ik && kind != RunController::Kind::Plan)
            summary_->setText(tr("Cancelled: partial results shown"));
        else if (kind == RunController::Kind::SpeedUp) summary_->setText(tr("Speed-up measured (every repeat plotted)"));
        else if (kind == RunController::Kind::Study)
            summary_->setText(tr("Studies done: the Pareto front over ι, the sensitivity to the %1")
                                  .arg(RunController::studiesOf(doc_.project()).back().axis));
    });

    if (!autosaveDir.isEmpty()) autosave_ = std::make_unique<Autosave>(autosaveDir);
    connect(replay_, &BatchReplay::status, this, [this](const QString& m) { summary_->setText(m); });

    QSettings settings;
    restoreGeometry(settings.value("window/geometry").toByteArray());
    restoreState(settings.value("window/state").toByteArray());
    refreshFromDocument();
}

MainWindow::~MainWindow()
{
    // The editors go first, while the document they edit still exists (the widgets they feed are
    // torn down after this body, and a field losing focus then would send a last edit).
    delete editors_;
    editors_ = nullptr;
    runs_.cancel();
    runs_.waitForIdle();
}

widgets::FieldForm* MainWindow::form(const QString& name) const { return editors_->form(name); }
QTableView* MainWindow::linkTable() const { return editors_->linkTable(); }
QComboBox* MainWindow::pathChooser() const { return editors_->pathChooser(); }
QAction* MainWindow::action(const QString& name) const { return actions_.value(name); }
QString MainWindow::statusSummary() const { return summary_->text(); }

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
        if (files_->maybeSave()) { doc_.reset(Project::defaults(), {}); ik_.reset(); al_.reset(); ipopt_.reset(); solveIk(); }
    });
    add(file, "open", tr("&Open..."), QKeySequence::Open, [this] { files_->askAndOpen(); });
    files_->attachRecentMenu(file->addMenu(tr("Open &Recent")));
    add(file, "save", tr("&Save"), QKeySequence::Save, [this] { files_->save(); });
    add(file, "saveAs", tr("Save &As..."), QKeySequence::SaveAs, [this] { files_->askAndSaveAs(); });
    file->addSeparator();
    add(file, "importCsv", tr("&Import path CSV..."), QKeySequence(), [this] {
        const QString f = files_->askOpenFile(tr("Import path (x,y per line, m)"), "CSV (*.csv);;All files (*)");
        if (f.isEmpty()) return;
        doc_.edit(tr("Import path CSV"), [&f](Project& p) {
            p.robotCase<SerialArmCase>().scenario.pathSpec.type = "csv";
            p.robotCase<SerialArmCase>().scenario.pathSpec.file = QFileInfo(f).absoluteFilePath().toStdString();
        });
        solveIk();
    });
    add(file, "exportJoints", tr("Export &joints CSV..."), QKeySequence(tr("Ctrl+E")), [this] {
        const QString f = files_->askSaveFile(tr("Export joints CSV"), "CSV (*.csv)");
        if (!f.isEmpty()) exportJointsCsv(f);
    });
    add(file, "exportPlan", tr("Export &plan CSV..."), QKeySequence(tr("Ctrl+Shift+E")), [this] {
        const QString f = files_->askSaveFile(tr("Export plan CSV"), "CSV (*.csv)");
        if (!f.isEmpty()) exportPlanCsv(f);
    });
    add(file, "exportPlots", tr("Export plots PNG/PDF..."), QKeySequence(), [this] {
        const QString d = files_->askDirectory(tr("Export every plot as PNG and PDF"));
        if (!d.isEmpty()) summary_->setText(tr("%1 plot files written to %2").arg(exportPlots(d).size()).arg(d));
    });
    file->addSeparator();
    add(file, "quit", tr("&Quit"), QKeySequence::Quit, [this] { close(); });

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = doc_.undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    undo->setObjectName("undo");
    QAction* redo = doc_.undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    redo->setObjectName("redo");
    edit->addAction(undo);
    edit->addAction(redo);
    actions_["undo"] = undo;
    actions_["redo"] = redo;

    QMenu* run = menuBar()->addMenu(tr("&Run"));
    add(run, "solveIk", tr("&Solve IK"), QKeySequence(tr("F5")), [this] { solveIk(); });
    add(run, "planAl", tr("&Plan time-energy (AL)"), QKeySequence(tr("F6")), [this] { plan(PlannerKind::AugmentedLagrangian); });
    add(run, "planIpopt", tr("Plan with &Ipopt"), QKeySequence(tr("Shift+F6")), [this] { plan(PlannerKind::Ipopt); });
    add(run, "compare", tr("&Compare AL with Ipopt"), QKeySequence(tr("F7")), [this] { compare(); });
    // Re-plans after an edit start from the last AL plan of the same robot and N (issue 8's warm
    // start: a neighbouring solution is worth far more than the kinematic start; docs/benchmarks.md "Parameter studies").
    QAction* warm = run->addAction(tr("&Warm-start AL re-plans from the last plan"));
    warm->setObjectName("warmStartReplans");
    warm->setCheckable(true);
    warm->setChecked(QSettings().value("planner/warmStartReplans", true).toBool());
    connect(warm, &QAction::toggled, this, [](bool on) { QSettings().setValue("planner/warmStartReplans", on); });
    actions_["warmStartReplans"] = warm;
    add(run, "speedUp", tr("&Measure speed-up"), QKeySequence(tr("F8")), [this] {
        plots_.beginSpeedUp(QString::fromStdString(doc_.project().robotCase<SerialArmCase>().scenario.name));
        runs_.startSpeedUp(doc_.project(), std::max(4, QThread::idealThreadCount()), 5);
    });
    add(run, "study", tr("Run s&tudy (ι and a sensitivity)"), QKeySequence(tr("F9")), [this] {
        plots_.beginStudy(RunController::studiesOf(doc_.project()).back().axis);
        // The arm's IK on screen when it is of this path and arm; otherwise the study solves its own.
        const Project& p = doc_.project();
        const bool armIk = p.isActive<SerialArmCase>() && ik_ && ikMatchesProject(*ik_, p);
        runs_.startStudy(p, armIk ? ik_ : nullptr);
    });
    add(run, "replay", tr("&Replay last IK batches"), QKeySequence(tr("Ctrl+R")), [this] { replay_->start(ik_); });
    QAction* cancel = add(run, "cancel", tr("Ca&ncel"), QKeySequence(Qt::Key_Escape), [this] { runs_.cancel(); replay_->stop(); });
    cancel->setEnabled(false);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    add(help, "about", tr("&About VariPlan"), QKeySequence(), [this] {
        dialogs_->showText(this, tr("About VariPlan"),
                           tr("VariPlan %1: trajectory planning workbench.\nHeadless core (Eigen, Ipopt, Qt Core), Qt6 window, QCustomPlot plots.")
                               .arg(QCoreApplication::applicationVersion()));
    });
    add(help, "references", tr("The seeds' &references"), QKeySequence(), [this] {
        dialogs_->showText(this, tr("References"),
                           tr("Seed 000: variational inverse kinematics of a redundant planar arm along 1000-point paths by "
                              "steepest descent with an adaptive gain K, points shared among parallel workers (Tables I-III).\n\n"
                              "Seed 001: minimum time-energy, singularity-free trajectory planning of a 2-DOF planar parallel "
                              "kinematic machine by a decoupled augmented Lagrangian with an L-BFGS inner loop (Tables 1-2).\n\n"
                              "Texts: shared/seeds/; digests: shared/spec/."));
    });

    QToolBar* tb = addToolBar(tr("Main"));
    tb->setObjectName("mainToolBar");
    for (const char* n : {"new", "open", "save", "solveIk", "planAl", "compare", "speedUp", "study", "cancel"}) tb->addAction(actions_[n]);
    tb->addAction(undo);
    tb->addAction(redo);
}

void MainWindow::buildDocks()
{
    for (const ProjectEditors::Panel& panel : editors_->panels()) {
        auto* d = new QDockWidget(panel.title, this);
        d->setObjectName(panel.title + " dock");
        auto* scroll = new QScrollArea;
        scroll->setWidgetResizable(true);
        scroll->setWidget(panel.widget);
        d->setWidget(scroll);
        addDockWidget(panel.left ? Qt::LeftDockWidgetArea : Qt::RightDockWidgetArea, d);
    }
    connect(editors_, &ProjectEditors::pathChanged, this, &MainWindow::solveIk);
    connect(editors_, &ProjectEditors::toolChosen, armCanvas_, &widgets::ArmCanvas::setTool);
    connect(editors_, &ProjectEditors::colouringChanged, this, &MainWindow::colourPoints);

    // Plots, one dock each, tabbed at the bottom.
    QDockWidget* first = nullptr;
    QMenu* view = menuBar()->addMenu(tr("&View"));
    for (QDockWidget* d : findChildren<QDockWidget*>()) view->addAction(d->toggleViewAction());
    view->addSeparator();
    for (widgets::PlotPanel* p : plots_.panels()) {
        auto* d = new QDockWidget(p->title(), this);
        d->setObjectName(p->title() + " dock");
        d->setWidget(p);
        addDockWidget(Qt::BottomDockWidgetArea, d);
        if (first) tabifyDockWidget(first, d);
        else first = d;
        view->addAction(d->toggleViewAction());
    }
    if (first) first->raise();
}

void MainWindow::refreshFromDocument()
{
    const Project& p = doc_.project();
    const bool arm = p.isActive<SerialArmCase>();
    const int canvas = arm ? 0 : p.isActive<PlanarPkmCase>() ? 1 : 2;
    if (canvasStack_->currentIndex() != canvas) {
        canvasStack_->setCurrentIndex(canvas);
        armCanvas_->fitAll();
        pkmCanvas_->fitAll();
    }
    editors_->show(p);
    setWindowTitle(QStringLiteral("%1[*] - VariPlan").arg(doc_.fileName().isEmpty() ? tr("untitled") : QFileInfo(doc_.fileName()).fileName()));
    refreshValidation();

    // Canvas: the path as the project describes it now.
    if (arm) {
        try {
            const Path path = p.robotCase<SerialArmCase>().scenario.buildPath();
            armCanvas_->setPath(toQt(path.points), path.closed);
        } catch (const std::exception&) {
            armCanvas_->setPath({}, false);
        }
        armCanvas_->setWaypoints(p.robotCase<SerialArmCase>().scenario.pathSpec.type == "polyline" ? toQt(p.robotCase<SerialArmCase>().scenario.pathSpec.vertices) : QVector<QPointF>());
        armCanvas_->setWorkspace(p.robotCase<SerialArmCase>().scenario.arm.innerRadius(), p.robotCase<SerialArmCase>().scenario.arm.reach());
        QVector<int> passages;
        if (!p.robotCase<SerialArmCase>().planning.passageIndices.empty()) passages = QVector<int>(p.robotCase<SerialArmCase>().planning.passageIndices.begin(), p.robotCase<SerialArmCase>().planning.passageIndices.end());
        else if (const auto run = shownRun()) {
            passages = QVector<int>(run->passagePathIndices.begin(), run->passagePathIndices.end());
        }
        armCanvas_->setPassages(passages);
    } else if (p.isActive<GoughStewartCase>()) {
        ValidationReport r;
        p.robotCase<GoughStewartCase>().hexapod.collectIssues(r);
        if (r.ok()) hexapodCanvas_->setHexapod(p.robotCase<GoughStewartCase>().hexapod);
        const TimeEnergySettings& s = p.robotCase<GoughStewartCase>().settings;
        std::vector<Vector6d> passages;
        for (const PassagePoint& pp : s.passages)
            if (pp.position.size() == 6) passages.push_back(pp.position);
        if (s.start.size() == 6 && s.target.size() == 6) hexapodCanvas_->setPoses(s.start, s.target, passages);
    } else {
        ValidationReport r;
        p.robotCase<PlanarPkmCase>().pkm.collectIssues(r);
        if (r.ok()) pkmCanvas_->setPkm(p.robotCase<PlanarPkmCase>().pkm, p.robotCase<PlanarPkmCase>().settings.type1Margin, p.robotCase<PlanarPkmCase>().settings.type2Margin, p.robotCase<PlanarPkmCase>().settings.type2Condition);
        QVector<QPointF> passages;
        for (const PassagePoint& pp : p.robotCase<PlanarPkmCase>().settings.passages) passages << QPointF(pp.position[0], pp.position[1]);
        pkmCanvas_->setPoints(QPointF(p.robotCase<PlanarPkmCase>().settings.start[0], p.robotCase<PlanarPkmCase>().settings.start[1]),
                              QPointF(p.robotCase<PlanarPkmCase>().settings.target[0], p.robotCase<PlanarPkmCase>().settings.target[1]), passages);
    }
    // A plan computed for another set-up is never silently kept: it is marked stale.
    if ((al_ || ipopt_) && !planStale_) setPlanStale(true);
}

void MainWindow::setPlanStale(bool stale)
{
    planStale_ = stale;
    plots_.setPlanStale(stale);
    armCanvas_->setStale(stale);
    pkmCanvas_->setStale(stale);
    hexapodCanvas_->setStale(stale);
}

void MainWindow::refreshValidation()
{
    const ValidationReport r = validateProject(doc_.project());
    editors_->showIssues(r);
    const bool ok = r.ok(), arm = doc_.project().isActive<SerialArmCase>();
    for (const char* n : {"planAl", "planIpopt", "compare", "study"}) actions_[n]->setEnabled(ok);
    for (const char* n : {"solveIk", "speedUp"}) actions_[n]->setEnabled(ok && arm);
    validation_->setText(ok ? QString() : tr("Cannot run: %1").arg(QString::fromStdString(r.issues().front().message)));
}

void MainWindow::solveIk()
{
    if (!doc_.project().isActive<SerialArmCase>() || !validateProject(doc_.project()).ok()) return;
    // The path is built on the run thread (10^5 points take a few ms); the plots and the point
    // colours are reset here for the path the canvas shows and resized by the first batch if
    // the run's path differs.
    const Project& p = doc_.project();
    armCanvas_->clearPointColours();
    replay_->clear();
    plots_.beginIk(static_cast<int>(armCanvas_->pathPoints().size()), p.robotCase<SerialArmCase>().scenario.arm.dof(), p.robotCase<SerialArmCase>().scenario.trajectory.resolvedThreads());
    runs_.startIk(p);
}

void MainWindow::onIkFinished(std::shared_ptr<const IkRun> run)
{
    ik_ = run;
    plots_.showIk(*run, doc_.project().robotCase<SerialArmCase>().scenario.arm, run->result.cancelled, true);
    colourPoints();
    player_->setCount(static_cast<int>(run->result.size()));
    player_->showAt(player_->position());
    summary_->setText(QString::fromStdString(ikStatusLine(*run)));
}

void MainWindow::colourPoints()
{
    if (!ik_) return;
    const TrajectoryResult& r = ik_->result;
    QVector<QRgb> colours(static_cast<qsizetype>(r.size()), 0);
    const double worst = std::max(1e-12, r.worstError());
    for (std::size_t i = 0; i < r.size(); ++i) {
        const PointRecord& rec = r.points[i];
        QRgb c = 0;
        if (rec.status == IkStatus::NotSolved) c = 0;
        else if (rec.status == IkStatus::Unreachable) c = kUnreachableColour;
        else if (editors_->colourBy() == ProjectEditors::ColourBy::Worker) c = workerColour(rec.worker);
        else if (editors_->colourBy() == ProjectEditors::ColourBy::Error) {
            const double t = std::clamp(std::log10(std::max(rec.error, 1e-15) / worst) / 6.0 + 1.0, 0.0, 1.0);
            c = QColor::fromHsvF(0.33 * (1 - t), 0.9, 0.85).rgb();
        } else c = rec.status == IkStatus::Converged ? qRgb(40, 160, 60) : qRgb(240, 160, 0);
        colours[static_cast<qsizetype>(i)] = c;
    }
    armCanvas_->setPointColours(colours);
}

void MainWindow::liveResolve()
{
    // While a waypoint is dragged: the Newton solver in this thread on every move (about a
    // millisecond for 1000 points), the latest move wins; the full solve follows on release.
    Project p = doc_.project();
    if (!validateProject(p).ok()) return;
    p.robotCase<SerialArmCase>().scenario.method = IkMethod::Newton;
    p.robotCase<SerialArmCase>().scenario.trajectory.serial = true;
    p.robotCase<SerialArmCase>().scenario.warmStartAuto = true;
    try {
        ik_ = std::make_shared<IkRun>(runIk(p));
    } catch (const std::exception&) {
        return;
    }
    colourPoints();
    plots_.showIk(*ik_, p.robotCase<SerialArmCase>().scenario.arm, false, false);
    player_->showAt(std::min(player_->position(), static_cast<int>(ik_->result.size()) - 1));
    armCanvas_->repaint();
}

bool MainWindow::armIkReady()
{
    const Project& p = doc_.project();
    if (!p.isActive<SerialArmCase>()) return true;
    if (!ik_ || ik_->result.solvedCount() != ik_->result.size()) {
        summary_->setText(tr("Solve the IK of the whole path first (the arm is planned along it)"));
        return false;
    }
    // An IK kept from before an undo, a redo or an edit of the arm belongs to another set-up.
    std::string why;
    if (!ikMatchesProject(*ik_, p, &why)) {
        summary_->setText(tr("The IK on screen is not of this path and arm (%1): solve it again (F5)").arg(QString::fromStdString(why)));
        return false;
    }
    return true;
}

void MainWindow::plan(PlannerKind solver)
{
    const Project& p = doc_.project();
    if (!validateProject(p).ok()) return;
    if (!armIkReady()) return;
    plots_.beginPlan(false);
    std::shared_ptr<const Eigen::VectorXd> warm;
    if (solver == PlannerKind::AugmentedLagrangian && actions_["warmStartReplans"]->isChecked() && al_ && al_->robot == p.activeKind() &&
        al_->succeeded())
        warm = std::make_shared<const Eigen::VectorXd>(al_->result.z);  // used only when N (the size) is the same
    runs_.startPlan(p, solver, hasIkPath(p) ? ik_ : nullptr, warm);
}

void MainWindow::compare()
{
    const Project& p = doc_.project();
    if (!validateProject(p).ok()) return;
    if (!armIkReady()) return;
    plots_.beginPlan(false);
    runs_.startCompare(p, hasIkPath(p) ? ik_ : nullptr);
}

void MainWindow::onPlanFinished(std::shared_ptr<const PlanRun> run)
{
    (run->solver == PlannerKind::Ipopt ? ipopt_ : al_) = run;
    plots_.showPlan(*run, doc_.project());
    updatePlanDrawing();
    player_->setCount(static_cast<int>(run->samples.size()));
    player_->setPosition(0);
    QString text = QString::fromStdString(planStatusLine(*run));
    if (al_ && ipopt_ && runs_.kind() == RunController::Kind::Compare && run->solver == PlannerKind::Ipopt)
        text += tr("; AL objective %1 vs Ipopt %2 (gap %3 %)")
                    .arg(al_->result.objective, 0, 'g', 9).arg(ipopt_->result.objective, 0, 'g', 9)
                    .arg(100.0 * (al_->result.objective - ipopt_->result.objective) / std::abs(ipopt_->result.objective), 0, 'f', 3);
    summary_->setText(text);
    refreshFromDocument();  // the passages the planner placed, on the canvas
    setPlanStale(false);
}

std::shared_ptr<const PlanRun> MainWindow::shownRun() const
{
    // A plan of another robot (the project switched robots since) is never drawn on this one.
    const std::string robot = doc_.project().activeKind();
    if (al_ && al_->robot == robot) return al_;
    if (ipopt_ && ipopt_->robot == robot) return ipopt_;
    return nullptr;
}

void MainWindow::updatePlanDrawing()
{
    const auto run = shownRun();
    if (!run) return;
    if (run->robot == GoughStewartCase::kKind) {
        std::vector<Vector6d> poses;
        for (const PlannedSample& s : run->samples) poses.push_back(s.p);
        hexapodCanvas_->setPlannedPath(poses);
        return;
    }
    QVector<QPointF> samples;
    for (const PlannedSample& s : run->samples) {
        if (run->robot == SerialArmCase::kKind) {
            const Point2 x = forwardKinematics(doc_.project().robotCase<SerialArmCase>().scenario.arm, s.p);
            samples << QPointF(x.x(), x.y());
        } else samples << QPointF(s.p[0], s.p[1]);
    }
    (run->robot == SerialArmCase::kKind ? static_cast<void>(armCanvas_->setPlannedPath(samples))
                                           : static_cast<void>(pkmCanvas_->setPlannedPath(samples)));
}

void MainWindow::showAt(int index) { player_->showAt(index); }
void MainWindow::showAtTime(double t) { player_->showAtTime(t); }

bool MainWindow::openProject(const QString& file) { return files_->open(file); }
bool MainWindow::saveProjectAs(const QString& file) { return files_->saveAs(file); }

void MainWindow::onProjectOpened()
{
    // Results of the previous project are gone with it; an arm path is solved at once.
    ik_.reset();
    al_.reset();
    ipopt_.reset();
    planStale_ = false;
    if (doc_.project().isActive<SerialArmCase>()) solveIk();
}

bool MainWindow::exportJointsCsv(const QString& file)
{
    return ik_ && files_->writeExport(file, tr("joints CSV"), [this] { return jointCsvText(ik_->path, ik_->result); });
}

bool MainWindow::exportPlanCsv(const QString& file)
{
    const auto run = shownRun();
    return run && files_->writeExport(file, tr("plan CSV"), [this, run] { return planCsvText(doc_.project(), *run); });
}

QStringList MainWindow::exportPlots(const QString& dir)
{
    QStringList files;
    QDir().mkpath(dir);
    for (widgets::PlotPanel* p : plots_.panels()) {
        const QString base = QDir(dir).filePath(p->title().toLower().replace(' ', '-'));
        if (p->exportPng(base + ".png")) files << base + ".png";
        if (p->exportPdf(base + ".pdf")) files << base + ".pdf";
    }
    return files;
}

void MainWindow::offerRecovery()
{
    if (autosave_) files_->offerRecovery(*autosave_);
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!files_->maybeSave()) {
        event->ignore();
        return;
    }
    runs_.cancel();
    runs_.waitForIdle();
    QSettings s;
    s.setValue("window/geometry", saveGeometry());
    s.setValue("window/state", saveState());
    if (autosave_) autosave_->end();
    event->accept();
}

}  // namespace variplan::gui
