#include "ProjectEditors.h"

#include "FieldForm.h"
#include "LinkTableModel.h"

#include <QComboBox>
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
               {tr("Solver options"), makeForm("solver", solverFields()), false}};
}

ProjectEditors::~ProjectEditors()
{
    // Editors lose focus while the window is torn down and would send a last edit: not any more.
    for (widgets::FieldForm* f : forms_) f->blockSignals(true);
    linkModel_->blockSignals(true);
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
    robotCombo_->addItems({tr("Serial arm (seed 000)"), tr("Planar PKM (seed 001)")});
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
        doc_.edit(tr("Switch robot"), [i](Project& p) { p.robot = i == 0 ? ProjectRobot::SerialArm : ProjectRobot::Pkm; });
    });
    connect(pathCombo_, &QComboBox::activated, this, [this](int i) {
        const std::string type = pathCombo_->itemText(i).toStdString();
        doc_.edit(tr("Choose path %1").arg(pathCombo_->itemText(i)), [&type](Project& p) {
            PathSpec& s = p.arm.pathSpec;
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
            ArmLink& l = p.arm.arm.links[static_cast<std::size_t>(row)];
            switch (column) {
            case Column::Length: l.length = si; break;
            case Column::Mass: l.mass = si; break;
            case Column::Com: l.comDistance = si; break;
            case Column::Inertia: l.inertia = si; break;
            case Column::JointMin: l.jointMin = si; break;
            case Column::JointMax: l.jointMax = si; break;
            case Column::Initial: p.arm.arm.initialConfiguration[row] = si; break;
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
            p.arm.arm.links.push_back(p.arm.arm.links.back());
            Eigen::VectorXd& q = p.arm.arm.initialConfiguration;
            q.conservativeResize(q.size() + 1);
            q[q.size() - 1] = 0.0;
        });
        emit pathChanged();
    });
    connect(removeLink, &QToolButton::clicked, this, [this] {
        if (doc_.project().arm.arm.dof() <= 2) return;
        doc_.edit(tr("Remove link"), [](Project& p) {
            p.arm.arm.links.pop_back();
            p.arm.arm.initialConfiguration.conservativeResize(p.arm.arm.dof());
        });
        emit pathChanged();
    });
    buttons->addWidget(addLink);
    buttons->addWidget(removeLink);
    buttons->addStretch();
    layout->addWidget(new QLabel(tr("<b>Serial arm</b> (links: lengths and COM in mm, angles in degrees)")));
    layout->addWidget(linkTable_);
    layout->addLayout(buttons);
    layout->addWidget(makeForm("armRobot", armRobotFields()));
    layout->addWidget(new QLabel(tr("<b>Planar PKM</b>")));
    layout->addWidget(makeForm("pkmRobot", pkmRobotFields()));
    return panel;
}

QWidget* ProjectEditors::buildIkPanel()
{
    auto* panel = new QWidget;
    auto* layout = new QVBoxLayout(panel);
    methodCombo_ = new QComboBox;
    methodCombo_->setObjectName("ikMethod");
    methodCombo_->addItems({"seed", "newton"});
    schemeCombo_ = new QComboBox;
    schemeCombo_->setObjectName("scheme");
    schemeCombo_->addItems({"chunked", "seed-dynamic"});
    criterionCombo_ = new QComboBox;
    criterionCombo_->setObjectName("criterion");
    criterionCombo_->addItems({"none", "joint-centre", "manipulability", "potential-energy"});
    layout->addWidget(new QLabel(tr("Method (seed: the paper's steepest descent; newton: damped Gauss-Newton)")));
    layout->addWidget(methodCombo_);
    layout->addWidget(new QLabel(tr("Work sharing")));
    layout->addWidget(schemeCombo_);
    layout->addWidget(new QLabel(tr("Newton: secondary criterion in the null space")));
    layout->addWidget(criterionCombo_);
    layout->addWidget(makeForm("ik", ikFields()));
    connect(methodCombo_, &QComboBox::activated, this, [this](int i) {
        doc_.edit(tr("IK method"), [i](Project& p) { p.arm.method = i == 0 ? IkMethod::Seed : IkMethod::Newton; });
    });
    connect(schemeCombo_, &QComboBox::activated, this, [this](int i) {
        doc_.edit(tr("Scheme"), [i](Project& p) {
            p.arm.trajectory.scheme = i == 0 ? TrajectoryScheme::Chunked : TrajectoryScheme::SeedDynamic;
        });
    });
    connect(criterionCombo_, &QComboBox::activated, this, [this](int) {
        const std::string c = criterionCombo_->currentText().toStdString();
        doc_.edit(tr("Criterion"), [&c](Project& p) { p.arm.newton.criterion = secondaryCriterionFromString(c); });
    });
    return panel;
}

QWidget* ProjectEditors::buildPlanningPanel()
{
    auto* panel = new QWidget;
    auto* layout = new QVBoxLayout(panel);
    layout->addWidget(new QLabel(tr("<b>Serial arm</b> (along its IK path)")));
    layout->addWidget(makeForm("armPlanning", armPlanningFields()));
    layout->addWidget(new QLabel(tr("<b>Planar PKM</b>")));
    layout->addWidget(makeForm("pkmPlanning", pkmPlanningFields()));
    return panel;
}

void ProjectEditors::show(const Project& p)
{
    robotCombo_->setCurrentIndex(p.robot == ProjectRobot::SerialArm ? 0 : 1);
    const QString type = QString::fromStdString(p.arm.pathSpec.type);
    pathCombo_->setCurrentText(type == "polyline" || type == "csv" ? "drawn" : type);
    methodCombo_->setCurrentIndex(p.arm.method == IkMethod::Seed ? 0 : 1);
    schemeCombo_->setCurrentIndex(p.arm.trajectory.scheme == TrajectoryScheme::Chunked ? 0 : 1);
    criterionCombo_->setCurrentText(QString::fromStdString(toString(p.arm.newton.criterion)));
    linkModel_->setArm(p.arm.arm);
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
}

ProjectEditors::ColourBy ProjectEditors::colourBy() const { return static_cast<ColourBy>(colourCombo_->currentIndex()); }

}  // namespace variplan::gui
