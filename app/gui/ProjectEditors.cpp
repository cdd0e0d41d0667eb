#include "ProjectEditors.h"

#include "FieldForm.h"
#include "LinkTableModel.h"
#include "PassageTableModel.h"
#include "PoseTableModel.h"
#include "robots/GoughStewartCase.h"
#include "robots/PlanarPkmCase.h"
#include "robots/RobotRegistry.h"
#include "robots/SerialArmCase.h"

#include <QCheckBox>
#include <QComboBox>
#include <QLineEdit>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>
#include <tuple>

namespace variplan::gui {

ProjectEditors::ProjectEditors(ProjectDocument& document, QObject* parent) : QObject(parent), doc_(document)
{
    panels_ = {{tr("Project"), buildProjectPanel(), true},
               {tr("Robot"), buildRobotPanel(), true},
               {tr("IK and trajectory"), buildIkPanel(), false},
               {tr("Planning and weights"), buildPlanningPanel(), false},
               {tr("Solver options"), buildSolverPanel(), false}};
}

ProjectEditors::~ProjectEditors()
{
    // Editors lose focus while the window is torn down and would send a last edit: not any more.
    for (widgets::FieldForm* f : forms_) f->blockSignals(true);
    linkModel_->blockSignals(true);
    passageModel_->blockSignals(true);
    poseModel_->blockSignals(true);
}

widgets::FieldForm* ProjectEditors::makeForm(const QString& name, const std::vector<ProjectField>& fields)
{
    auto* f = new widgets::FieldForm;
    f->setObjectName(name);
    for (const ProjectField& pf : fields) f->addField(pf.spec);
    connect(f, &widgets::FieldForm::edited, this, [this, &fields](const QString& key, double si) {
        for (const ProjectField& pf : fields)
            if (pf.spec.key == key) doc_.edit(tr("Edit %1").arg(pf.spec.label), [&](Project& p) { pf.set(p, si); });
    });
    forms_[name] = f;
    formFields_[name] = &fields;
    return f;
}

QWidget* ProjectEditors::buildProjectPanel()
{
    auto* panel = new QWidget;
    auto* layout = new QVBoxLayout(panel);
    robotCombo_ = new QComboBox;
    robotCombo_->setObjectName("robotKind");
    robotCombo_->addItems({tr("Serial arm (seed 000)"), tr("Planar PKM (seed 001)"), tr("Gough-Stewart platform (seed 001, 6-DOF)")});
    pathCombo_ = new QComboBox;
    pathCombo_->setObjectName("pathChooser");
    pathCombo_->addItems({"square", "lozenge", "circle", "line", "drawn"});
    colourCombo_ = new QComboBox;
    colourCombo_->setObjectName("colourBy");
    colourCombo_->addItems({tr("colour by worker"), tr("colour by error"), tr("colour by status")});
    layout->addWidget(new QLabel(tr("Robot")));
    layout->addWidget(robotCombo_);
    layout->addWidget(new QLabel(tr("Path")));
    layout->addWidget(pathCombo_);
    auto* tools = new QHBoxLayout;
    using Tool = widgets::ArmCanvas::Tool;
    for (auto [name, text, tool] : {std::tuple{"toolSelect", "Select", Tool::Select},
                                    std::tuple{"toolWaypoints", "Click waypoints", Tool::AddWaypoints},
                                    std::tuple{"toolFreeHand", "Free-hand", Tool::FreeHand}}) {
        auto* b = new QToolButton;
        b->setObjectName(name);
        b->setText(tr(text));
        b->setCheckable(true);
        b->setAutoExclusive(true);
        b->setChecked(tool == Tool::Select);
        connect(b, &QToolButton::clicked, this, [this, t = tool] { emit toolChosen(t); });
        tools->addWidget(b);
    }
    layout->addLayout(tools);
    layout->addWidget(colourCombo_);
    layout->addWidget(new QLabel(tr("Wheel: zoom; right drag: pan; Delete: remove the selected waypoint;\n"
                                    "drag the diamonds to move passage points.")));
    layout->addStretch();
    connect(robotCombo_, &QComboBox::activated, this, [this](int i) {
        doc_.edit(tr("Switch robot"), [i](Project& p) {
            p.activate(registeredRobots()[static_cast<std::size_t>(i)].kind);  // the combo lists them in the registry's order
        });
    });
    connect(pathCombo_, &QComboBox::activated, this, [this](int i) {
        const std::string type = pathCombo_->itemText(i).toStdString();
        doc_.edit(tr("Choose path %1").arg(pathCombo_->itemText(i)), [&type](Project& p) {
            PathSpec& s = p.robotCase<SerialArmCase>().scenario.pathSpec;
            if (type == "drawn") {
                s.type = "polyline";
                if (s.vertices.size() < 2) s.vertices = {Point2(0.2, 0.6), Point2(0.5, 0.7), Point2(0.7, 0.4)};
                return;
            }
            s.type = type;
            s.centre = Point2(0.3, 0.5);
            s.size = type == "circle" ? 0.2 : 0.25;
            if (type == "line") { s.from = Point2(0.2, 0.8); s.to = Point2(0.8, 0.2); }
            if (s.count < 2) s.count = 1000;
        });
        emit pathChanged();
    });
    connect(colourCombo_, &QComboBox::activated, this, [this] { emit colouringChanged(); });
    return panel;
}

QWidget* ProjectEditors::buildRobotPanel()
{
    auto* panel = new QWidget;
    auto* layout = new QVBoxLayout(panel);
    linkModel_ = new widgets::LinkTableModel(this);
    linkTable_ = new QTableView;
    linkTable_->setObjectName("linkTable");
    linkTable_->setModel(linkModel_);
    linkTable_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    linkTable_->setMinimumHeight(130);
    using Column = widgets::LinkTableModel::Column;
    connect(linkModel_, &widgets::LinkTableModel::linkEdited, this, [this](int row, int column, double si) {
        doc_.edit(tr("Edit link %1 %2").arg(row + 1).arg(widgets::LinkTableModel::fieldName(column)), [=](Project& p) {
            ArmLink& l = p.robotCase<SerialArmCase>().scenario.arm.links[static_cast<std::size_t>(row)];
            switch (column) {
            case Column::Length: l.length = si; break;
            case Column::Mass: l.mass = si; break;
            case Column::Com: l.comDistance = si; break;
            case Column::Inertia: l.inertia = si; break;
            case Column::JointMin: l.jointMin = si; break;
            case Column::JointMax: l.jointMax = si; break;
            case Column::Initial: p.robotCase<SerialArmCase>().scenario.arm.initialConfiguration[row] = si; break;
            }
        });
        emit pathChanged();
    });
    auto* buttons = new QHBoxLayout;
    auto* addLink = new QToolButton;
    addLink->setText(tr("Add link"));
    addLink->setObjectName("addLink");
    auto* removeLink = new QToolButton;
    removeLink->setText(tr("Remove last link"));
    removeLink->setObjectName("removeLink");
    connect(addLink, &QToolButton::clicked, this, [this] {
        doc_.edit(tr("Add link"), [](Project& p) {
            p.robotCase<SerialArmCase>().scenario.arm.links.push_back(p.robotCase<SerialArmCase>().scenario.arm.links.back());
            Eigen::VectorXd& q = p.robotCase<SerialArmCase>().scenario.arm.initialConfiguration;
            q.conservativeResize(q.size() + 1);
            q[q.size() - 1] = 0.0;
        });
        emit pathChanged();
    });
    connect(removeLink, &QToolButton::clicked, this, [this] {
        if (doc_.project().robotCase<SerialArmCase>().scenario.arm.dof() <= 2) return;
        doc_.edit(tr("Remove link"), [](Project& p) {
            p.robotCase<SerialArmCase>().scenario.arm.links.pop_back();
            p.robotCase<SerialArmCase>().scenario.arm.initialConfiguration.conservativeResize(p.robotCase<SerialArmCase>().scenario.arm.dof());
        });
        emit pathChanged();
    });
    buttons->addWidget(addLink);
    buttons->addWidget(removeLink);
    buttons->addStretch();
    QBoxLayout* arm = robotSection(layout, SerialArmCase::kKind);
    arm->addWidget(new QLabel(tr("<b>Serial arm</b> (links: lengths and COM in mm, angles in degrees)")));
    arm->addWidget(linkTable_);
    arm->addLayout(buttons);
    arm->addWidget(makeForm("armRobot", armRobotFields()));
    QBoxLayout* pkm = robotSection(layout, PlanarPkmCase::kKind);
    pkm->addWidget(new QLabel(tr("<b>Planar PKM</b> (lengths in mm)")));
    pkm->addWidget(makeForm("pkmRobot", pkmRobotFields()));
    addSwitch(pkm, "pkmActuator", tr("Actuator model: ballscrew and motor inertia and damping (eq. 34-35)"),
              [](const Project& p) { return p.robotCase<PlanarPkmCase>().pkm.actuator.enabled; }, [](Project& p, bool on) { p.robotCase<PlanarPkmCase>().pkm.actuator.enabled = on; });
    pkm->addWidget(makeForm("pkmActuator", pkmActuatorFields()));
    addSwitch(pkm, "pkmFriction", tr("Slider friction: viscous and Coulomb (eq. 42-44)"),
              [](const Project& p) { return p.robotCase<PlanarPkmCase>().pkm.friction.enabled; }, [](Project& p, bool on) { p.robotCase<PlanarPkmCase>().pkm.friction.enabled = on; });
    pkm->addWidget(makeForm("pkmFriction", pkmFrictionFields()));
    QBoxLayout* hexapod = robotSection(layout, GoughStewartCase::kKind);
    hexapod->addWidget(new QLabel(tr("<b>Gough-Stewart platform</b> (lengths in mm; joint points in the scenario file)")));
    hexapod->addWidget(makeForm("hexapodRobot", hexapodRobotFields()));
    addSwitch(hexapod, "hexapodActuator", tr("Actuator model: ballscrew inertia and damping on each leg (eq. 34-39)"),
              [](const Project& p) { return p.robotCase<GoughStewartCase>().hexapod.actuator.enabled; },
              [](Project& p, bool on) { p.robotCase<GoughStewartCase>().hexapod.actuator.enabled = on; });
    addSwitch(hexapod, "hexapodFriction", tr("Leg friction: viscous and Coulomb (eq. 42-44)"),
              [](const Project& p) { return p.robotCase<GoughStewartCase>().hexapod.friction.enabled; },
              [](Project& p, bool on) { p.robotCase<GoughStewartCase>().hexapod.friction.enabled = on; });
    layout->addStretch();
    return panel;
}

QComboBox* ProjectEditors::addChoice(QBoxLayout* layout, const char* objectName, const QString& label, const QStringList& items,
                                     std::function<int(const Project&)> get, std::function<void(Project&, int)> set,
                                     bool changesPath)
{
    auto* combo = new QComboBox;
    combo->setObjectName(objectName);
    combo->addItems(items);
    layout->addWidget(new QLabel(label));
    layout->addWidget(combo);
    connect(combo, &QComboBox::activated, this, [this, label, set, changesPath](int i) {
        doc_.edit(label, [&](Project& p) { set(p, i); });
        if (changesPath) emit pathChanged();
    });
    choices_.emplace_back(combo, std::move(get));
    return combo;
}

QCheckBox* ProjectEditors::addSwitch(QBoxLayout* layout, const char* objectName, const QString& text,
                                     std::function<bool(const Project&)> get, std::function<void(Project&, bool)> set)
{
    auto* box = new QCheckBox(text);
    box->setObjectName(objectName);
    layout->addWidget(box);
    // clicked, not toggled: only the user's clicks are edits (show() sets the state too).
    connect(box, &QCheckBox::clicked, this, [this, text, set](bool on) { doc_.edit(text, [&](Project& p) { set(p, on); }); });
    switches_.emplace_back(box, std::move(get));
    return box;
}

QWidget* ProjectEditors::buildIkPanel()
{
    auto* panel = new QWidget;
    auto* layout = new QVBoxLayout(panel);
    addChoice(layout, "ikMethod", tr("Method (seed: the paper's steepest descent; newton: damped Gauss-Newton)"), {"seed", "newton"},
              [](const Project& p) { return p.robotCase<SerialArmCase>().scenario.method == IkMethod::Seed ? 0 : 1; },
              [](Project& p, int i) { p.robotCase<SerialArmCase>().scenario.method = i == 0 ? IkMethod::Seed : IkMethod::Newton; });
    addChoice(layout, "scheme", tr("Work sharing"), {"chunked", "seed-dynamic"},
              [](const Project& p) { return p.robotCase<SerialArmCase>().scenario.trajectory.scheme == TrajectoryScheme::Chunked ? 0 : 1; },
              [](Project& p, int i) { p.robotCase<SerialArmCase>().scenario.trajectory.scheme = i == 0 ? TrajectoryScheme::Chunked : TrajectoryScheme::SeedDynamic; });
    addChoice(layout, "seedObjective", tr("Seed: descent objective (List 1: the distance; eq. 5: the squared error)"),
              {"distance", "squared-error"},
              [](const Project& p) { return p.robotCase<SerialArmCase>().scenario.seed.objective == DescentObjective::Distance ? 0 : 1; },
              [](Project& p, int i) { p.robotCase<SerialArmCase>().scenario.seed.objective = i == 0 ? DescentObjective::Distance : DescentObjective::SquaredError; });
    addChoice(layout, "seedGainPolicy", tr("Seed: gain K at each new point"), {"reset to K0", "carry over"},
              [](const Project& p) { return p.robotCase<SerialArmCase>().scenario.seed.gainPolicy == GainPolicy::ResetPerPoint ? 0 : 1; },
              [](Project& p, int i) { p.robotCase<SerialArmCase>().scenario.seed.gainPolicy = i == 0 ? GainPolicy::ResetPerPoint : GainPolicy::CarryOver; });
    addChoice(layout, "seedOvershoot", tr("Seed: a step that increases the distance is"), {"kept (List 1)", "rejected and retried"},
              [](const Project& p) { return p.robotCase<SerialArmCase>().scenario.seed.overshootPolicy == OvershootPolicy::Keep ? 0 : 1; },
              [](Project& p, int i) { p.robotCase<SerialArmCase>().scenario.seed.overshootPolicy = i == 0 ? OvershootPolicy::Keep : OvershootPolicy::Reject; });
    static const QStringList criteria{"none", "joint-centre", "manipulability", "potential-energy"};
    addChoice(layout, "seedCriterion", tr("Seed: secondary criterion g inside the descent, E + λg (eq. 3-4)"), criteria,
              [](const Project& p) { return static_cast<int>(criteria.indexOf(QString::fromStdString(toString(p.robotCase<SerialArmCase>().scenario.seed.criterion)))); },
              [](Project& p, int i) { p.robotCase<SerialArmCase>().scenario.seed.criterion = secondaryCriterionFromString(criteria[i].toStdString()); }, true);
    addChoice(layout, "criterion", tr("Newton: secondary criterion in the null space"), criteria,
              [](const Project& p) { return static_cast<int>(criteria.indexOf(QString::fromStdString(toString(p.robotCase<SerialArmCase>().scenario.newton.criterion)))); },
              [](Project& p, int i) { p.robotCase<SerialArmCase>().scenario.newton.criterion = secondaryCriterionFromString(criteria[i].toStdString()); });
    layout->addWidget(makeForm("ik", ikFields()));
    return panel;
}

QWidget* ProjectEditors::buildPlanningPanel()
{
    auto* panel = new QWidget;
    auto* layout = new QVBoxLayout(panel);
    QBoxLayout* arm = robotSection(layout, SerialArmCase::kKind);
    arm->addWidget(new QLabel(tr("<b>Serial arm</b> (planned from its IK path)")));
    addChoice(arm, "armTiming", tr("Plan"),
              {tr("through passages (joint space: the end effector may leave the path)"), tr("along the path (its timing: the end effector stays on it)")},
              [](const Project& p) { return p.robotCase<SerialArmCase>().planning.timing == ArmTiming::AlongPath ? 1 : 0; },
              [](Project& p, int i) { p.robotCase<SerialArmCase>().planning.timing = i == 1 ? ArmTiming::AlongPath : ArmTiming::ThroughPassages; });
    pathObjectiveCombo_ = addChoice(arm, "armPathObjective", tr("Along the path: objective"),
              {tr("time-energy: min Σ h (ι + τᵀUτ)"), tr("time-optimal: min T")},
              [](const Project& p) { return p.robotCase<SerialArmCase>().planning.pathObjective == PathObjective::TimeOptimal ? 1 : 0; },
              [](Project& p, int i) {
                  p.robotCase<SerialArmCase>().planning.pathObjective = i == 1 ? PathObjective::TimeOptimal : PathObjective::TimeEnergy;
                  if (i == 0) p.robotCase<SerialArmCase>().planning.reachabilityOnly = false;  // the fast mode is time-optimal only
              });
    reachabilityBox_ = addSwitch(arm, "armReachabilityOnly", tr("Time-optimal by TOPP-RA alone (instant; no optimisation)"),
                                 [](const Project& p) { return p.robotCase<SerialArmCase>().planning.reachabilityOnly; },
                                 [](Project& p, bool on) { p.robotCase<SerialArmCase>().planning.reachabilityOnly = on; });
    arm->addWidget(makeForm("armPlanning", armPlanningFields()));
    QBoxLayout* pkm = robotSection(layout, PlanarPkmCase::kKind);
    pkm->addWidget(new QLabel(tr("<b>Planar PKM</b>")));
    using Form = TimeEnergyWeights::SingularityForm;
    const QStringList forms{tr("integrated: δ h_k ϖ in the time integral (eq. 83-84)"), tr("per sample: δ ϖ at each sample")};
    pkm->addWidget(makeForm("pkmPlanning", pkmPlanningFields()));
    addChoice(pkm, "pkmType2Condition", tr("Type-2 row keeps away from"),
              {tr("legs parallel (det J⁻¹ = 0: the geometric condition)"), tr("a leg vertical (x + r = R: the paper's eq. 112)")},
              [](const Project& p) { return p.robotCase<PlanarPkmCase>().settings.type2Condition == Type2Condition::LegsParallel ? 0 : 1; },
              [](Project& p, int i) { p.robotCase<PlanarPkmCase>().settings.type2Condition = i == 0 ? Type2Condition::LegsParallel : Type2Condition::LegVertical; });
    addChoice(pkm, "pkmDeltaForm", tr("Singularity cost δ"), forms,
              [](const Project& p) { return p.robotCase<PlanarPkmCase>().settings.weights.deltaForm == Form::Integrated ? 0 : 1; },
              [](Project& p, int i) { p.robotCase<PlanarPkmCase>().settings.weights.deltaForm = i == 0 ? Form::Integrated : Form::PerSample; });
    pkm->addWidget(buildPassageEditor());
    QBoxLayout* hexapod = robotSection(layout, GoughStewartCase::kKind);
    hexapod->addWidget(new QLabel(tr("<b>Gough-Stewart platform</b>")));
    hexapod->addWidget(makeForm("hexapodPlanning", hexapodPlanningFields()));
    addChoice(hexapod, "hexapodDeltaForm", tr("Singularity cost δ"), forms,
              [](const Project& p) { return p.robotCase<GoughStewartCase>().settings.weights.deltaForm == Form::Integrated ? 0 : 1; },
              [](Project& p, int i) { p.robotCase<GoughStewartCase>().settings.weights.deltaForm = i == 0 ? Form::Integrated : Form::PerSample; });
    hexapod->addWidget(buildPoseEditor());
    layout->addStretch();
    return panel;
}

QBoxLayout* ProjectEditors::robotSection(QBoxLayout* parent, const std::string& kind)
{
    auto* box = new QWidget;
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    parent->addWidget(box);
    sections_.emplace_back(box, kind);
    return layout;
}

QWidget* ProjectEditors::buildPoseEditor()
{
    auto* box = new QWidget;
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    poseModel_ = new widgets::PoseTableModel(this);
    poseTable_ = new QTableView;
    poseTable_->setObjectName("poseTable");
    poseTable_->setModel(poseModel_);
    poseTable_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    poseTable_->setMinimumHeight(120);
    using Column = widgets::PoseTableModel::Column;
    connect(poseModel_, &widgets::PoseTableModel::poseEdited, this, [this](int row, int column, double si) {
        const QString what = row == 0 ? tr("start pose") : row == 1 ? tr("target pose") : tr("passage pose %1").arg(row - 1);
        doc_.edit(tr("Edit %1").arg(what), [=](Project& p) {
            TimeEnergySettings& s = p.robotCase<GoughStewartCase>().settings;
            if (row < widgets::PoseTableModel::kFirstPassageRow) {
                (row == 0 ? s.start : s.target)[column] = si;
                return;
            }
            PassagePoint& pp = s.passages[static_cast<std::size_t>(row - widgets::PoseTableModel::kFirstPassageRow)];
            if (column < Column::PositionTolerance) {
                pp.position[column] = si;
                return;
            }
            pp.tolerances = pp.tolerancesFor(6);
            for (int c = column == Column::PositionTolerance ? 0 : 3, e = c + 3; c < e; ++c) pp.tolerances[c] = si;
        });
    });
    auto* buttons = new QHBoxLayout;
    auto* add = new QToolButton;
    add->setText(tr("Add passage pose"));
    add->setObjectName("addPassagePose");
    auto* remove = new QToolButton;
    remove->setText(tr("Remove passage pose"));
    remove->setObjectName("removePassagePose");
    connect(add, &QToolButton::clicked, this, [this] {
        // Halfway (in every coordinate) between the last pose passed and the target, 1 mm / 2 mrad.
        doc_.edit(tr("Add passage pose"), [](Project& p) {
            TimeEnergySettings& s = p.robotCase<GoughStewartCase>().settings;
            const Eigen::VectorXd from = s.passages.empty() ? s.start : s.passages.back().position;
            PassagePoint pp(0.5 * (from + s.target), 1e-3, -1);
            pp.tolerances = (Vector6d() << 1e-3, 1e-3, 1e-3, 2e-3, 2e-3, 2e-3).finished();
            s.passages.push_back(pp);
        });
    });
    connect(remove, &QToolButton::clicked, this, [this] {
        const auto& passages = doc_.project().robotCase<GoughStewartCase>().settings.passages;
        if (passages.empty()) return;
        const QModelIndex current = poseTable_->currentIndex();
        int j = current.isValid() ? current.row() - widgets::PoseTableModel::kFirstPassageRow : -1;
        if (j < 0) j = static_cast<int>(passages.size()) - 1;
        doc_.edit(tr("Remove passage pose %1").arg(j + 1), [j](Project& p) {
            auto& list = p.robotCase<GoughStewartCase>().settings.passages;
            if (j >= 0 && j < static_cast<int>(list.size())) list.erase(list.begin() + j);
        });
    });
    buttons->addWidget(add);
    buttons->addWidget(remove);
    buttons->addStretch();
    layout->addWidget(new QLabel(tr("Poses: x, y, z in mm, roll, pitch, yaw in degrees (R = Rz(yaw) Ry(pitch) Rx(roll))")));
    layout->addWidget(poseTable_);
    layout->addLayout(buttons);
    return box;
}

QWidget* ProjectEditors::buildPassageEditor()
{
    auto* box = new QWidget;
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    passageModel_ = new widgets::PassageTableModel(this);
    passageTable_ = new QTableView;
    passageTable_->setObjectName("passageTable");
    passageTable_->setModel(passageModel_);
    passageTable_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    passageTable_->setMinimumHeight(110);
    using Column = widgets::PassageTableModel::Column;
    connect(passageModel_, &widgets::PassageTableModel::passageEdited, this, [this](int row, int column, double si) {
        doc_.edit(tr("Edit passage %1").arg(row + 1), [=](Project& p) {
            PassagePoint& pp = p.robotCase<PlanarPkmCase>().settings.passages[static_cast<std::size_t>(row)];
            switch (column) {
            case Column::X: pp.position[0] = si; break;
            case Column::Y: pp.position[1] = si; break;
            case Column::Tolerance: pp.tolerance = si; break;
            case Column::Sample: pp.sample = static_cast<int>(si); break;
            }
        });
    });
    auto* buttons = new QHBoxLayout;
    auto* add = new QToolButton;
    add->setText(tr("Add passage"));
    add->setObjectName("addPassage");
    auto* remove = new QToolButton;
    remove->setText(tr("Remove passage"));
    remove->setObjectName("removePassage");
    connect(add, &QToolButton::clicked, this, [this] {
        // Halfway between the last point passed and the target, 1 mm tolerance: drag it on the canvas.
        doc_.edit(tr("Add passage"), [](Project& p) {
            TimeEnergySettings& s = p.robotCase<PlanarPkmCase>().settings;
            const Eigen::VectorXd from = s.passages.empty() ? s.start : s.passages.back().position;
            s.passages.push_back({0.5 * (from + s.target), 1e-3, -1});
        });
    });
    connect(remove, &QToolButton::clicked, this, [this] {
        if (doc_.project().robotCase<PlanarPkmCase>().settings.passages.empty()) return;
        const QModelIndex current = passageTable_->currentIndex();
        const int row = current.isValid() ? current.row() : static_cast<int>(doc_.project().robotCase<PlanarPkmCase>().settings.passages.size()) - 1;
        doc_.edit(tr("Remove passage %1").arg(row + 1), [row](Project& p) {
            auto& passages = p.robotCase<PlanarPkmCase>().settings.passages;
            if (row >= 0 && row < static_cast<int>(passages.size())) passages.erase(passages.begin() + row);
        });
    });
    buttons->addWidget(add);
    buttons->addWidget(remove);
    buttons->addStretch();
    layout->addWidget(new QLabel(tr("Passage points (positions and tolerances in mm; drag them on the canvas)")));
    layout->addWidget(passageTable_);
    layout->addLayout(buttons);
    return box;
}

QWidget* ProjectEditors::buildSolverPanel()
{
    auto* panel = new QWidget;
    auto* layout = new QVBoxLayout(panel);
    using P = AugmentedLagrangianOptions::Preconditioner;
    using I = AugmentedLagrangianOptions::InnerSolver;
    addChoice(layout, "alInner", tr("AL: inner loop"), {"ddp (stagewise Newton)", "lbfgs (the paper's)"},
              [](const Project& p) { return p.planner.al.innerSolver == I::Stagewise ? 0 : 1; },
              [](Project& p, int i) { p.planner.al.innerSolver = i == 0 ? I::Stagewise : I::Lbfgs; });
    preconditionerCombo_ = addChoice(layout, "alPreconditioner", tr("AL: L-BFGS preconditioner"), {"newton", "diagonal", "none"},
              [](const Project& p) { return p.planner.al.preconditioner == P::Newton ? 0 : p.planner.al.preconditioner == P::Diagonal ? 1 : 2; },
              [](Project& p, int i) { p.planner.al.preconditioner = i == 0 ? P::Newton : i == 1 ? P::Diagonal : P::None; });
    addSwitch(layout, "ipoptLimitedMemory", tr("Ipopt: limited-memory Hessian (quasi-Newton, not the exact one)"),
              [](const Project& p) { return p.planner.ipopt.limitedMemoryHessian; },
              [](Project& p, bool on) { p.planner.ipopt.limitedMemoryHessian = on; });
    layout->addWidget(makeForm("solver", solverFields()));
    return panel;
}

namespace {
/// Greys a control out without handing its focus on: Qt moves the focus of a widget being disabled
/// to the next one, and a text field that gets it takes the window's Ctrl+Z for its own undo.
void enableControl(QWidget* w, bool on)
{
    if (!w) return;
    if (!on && w->hasFocus()) w->clearFocus();
    w->setEnabled(on);
}
}  // namespace

void ProjectEditors::show(const Project& p)
{
    for (std::size_t i = 0; i < registeredRobots().size(); ++i)
        if (registeredRobots()[i].kind == p.activeKind()) robotCombo_->setCurrentIndex(static_cast<int>(i));
    const QString type = QString::fromStdString(p.robotCase<SerialArmCase>().scenario.pathSpec.type);
    pathCombo_->setCurrentText(type == "polyline" || type == "csv" ? "drawn" : type);
    for (const auto& [combo, get] : choices_) combo->setCurrentIndex(get(p));
    for (const auto& [box, get] : switches_) box->setChecked(get(p));
    // The preconditioner is L-BFGS's: it does nothing for the DDP inner loop, so it is greyed out.
    enableControl(preconditionerCombo_, p.planner.al.innerSolver == AugmentedLagrangianOptions::InnerSolver::Lbfgs);
    // The path timing's choices mean something only along the path (the fast mode: time-optimal only).
    const bool alongPath = p.robotCase<SerialArmCase>().planning.timing == ArmTiming::AlongPath;
    enableControl(pathObjectiveCombo_, alongPath);
    // ... and the joint-space plan's settings nothing along it (the path points are its grid).
    for (const char* key : {"arm_planning.intervals", "arm_planning.h_min", "arm_planning.h_max", "arm_planning.max_time",
                            "arm_planning.passages", "arm_planning.passage_tolerance", "arm_planning.q",
                            "arm_planning.initial_speed", "arm_planning.initial_acceleration"})
        enableControl(forms_["armPlanning"]->editor(key), !alongPath);
    enableControl(reachabilityBox_, alongPath && p.robotCase<SerialArmCase>().planning.pathObjective == PathObjective::TimeOptimal);
    // Only the active robot's editors are shown: the others keep their values for a switch back.
    for (const auto& [box, kind] : sections_) box->setVisible(kind == p.activeKind());
    linkModel_->setArm(p.robotCase<SerialArmCase>().scenario.arm);
    passageModel_->setPassages(p.robotCase<PlanarPkmCase>().settings.passages);
    poseModel_->setPoses(p.robotCase<GoughStewartCase>().settings.start, p.robotCase<GoughStewartCase>().settings.target, p.robotCase<GoughStewartCase>().settings.passages);
    // K0 is shown in the paper's millimetre units, whose factor depends on the objective.
    forms_["ik"]->setScale("arm.solver.seed.initial_gain", 1.0 / millimetreGainFactor(p.robotCase<SerialArmCase>().scenario.seed.objective));
    for (auto it = forms_.cbegin(); it != forms_.cend(); ++it)
        for (const ProjectField& f : *formFields_[it.key()]) it.value()->setValue(f.spec.key, f.get(p));
}

void ProjectEditors::showIssues(const ValidationReport& r)
{
    for (auto it = forms_.cbegin(); it != forms_.cend(); ++it) {
        QMap<QString, QString> marked;
        for (const ProjectField& f : *formFields_[it.key()])
            if (const FieldIssue* issue = r.covering(f.spec.key.toStdString()))
                marked[f.spec.key] = QString::fromStdString(issue->message);
        it.value()->setIssues(marked);
    }
    // The link table's cells are keyed relative to the robot ("links[1].length").
    QMap<QString, QString> links;
    const std::string prefix = "arm.robot.";
    for (const FieldIssue& i : r.issues())
        if (i.key.rfind(prefix, 0) == 0) links[QString::fromStdString(i.key.substr(prefix.size()))] = QString::fromStdString(i.message);
    linkModel_->setIssues(links);
    QMap<QString, QString> passages;
    const std::string passagePrefix = "pkm.planning.";
    for (const FieldIssue& i : r.issues())
        if (i.key.rfind(passagePrefix + "passages", 0) == 0)
            passages[QString::fromStdString(i.key.substr(passagePrefix.size()))] = QString::fromStdString(i.message);
    passageModel_->setIssues(passages);
    QMap<QString, QString> poses;
    const std::string posePrefix = "hexapod.planning.";
    for (const FieldIssue& i : r.issues())
        if (i.key.rfind(posePrefix, 0) == 0) poses[QString::fromStdString(i.key.substr(posePrefix.size()))] = QString::fromStdString(i.message);
    poseModel_->setIssues(poses);
}

ProjectEditors::ColourBy ProjectEditors::colourBy() const { return static_cast<ColourBy>(colourCombo_->currentIndex()); }

}  // namespace variplan::gui
