#include "ProjectEditors.h"

#include "robots/RobotRegistry.h"

#include <QComboBox>
#include <QLabel>
#include <QVBoxLayout>
#include <algorithm>

namespace variplan::gui {

namespace {
QString panelTitle(RobotWorkbench::Panel p)
{
    switch (p) {
    case RobotWorkbench::Panel::Project: return QObject::tr("Project");
    case RobotWorkbench::Panel::Robot: return QObject::tr("Robot");
    case RobotWorkbench::Panel::IkAndTrajectory: return QObject::tr("IK and trajectory");
    case RobotWorkbench::Panel::Planning: return QObject::tr("Planning and weights");
    }
    return {};
}
}  // namespace

ProjectEditors::ProjectEditors(ProjectDocument& document, const std::vector<std::unique_ptr<RobotWorkbench>>& robots, QObject* parent)
    : QObject(parent), doc_(document), kit_(document, this)
{
    // The robot chooser heads the project panel; each robot's editors follow in their panels.
    robotCombo_ = new QComboBox;
    robotCombo_->setObjectName("robotKind");
    for (const auto& r : robots) robotCombo_->addItem(r->title());
    connect(robotCombo_, &QComboBox::activated, this, [this](int i) {
        doc_.edit(tr("Switch robot"), [i](Project& p) {
            p.activate(registeredRobots()[static_cast<std::size_t>(i)].kind);  // the combo lists them in the registry's order
        });
    });
    using P = RobotWorkbench::Panel;
    const std::pair<P, bool> layout[] = {{P::Project, true}, {P::Robot, true}, {P::IkAndTrajectory, false}, {P::Planning, false}};
    for (const auto& [which, left] : layout) {
        auto* panel = new QWidget;
        auto* v = new QVBoxLayout(panel);
        if (which == P::Project) {
            v->addWidget(new QLabel(tr("Robot")));
            v->addWidget(robotCombo_);
        }
        for (const auto& r : robots)
            for (const RobotWorkbench::EditorSection& s : r->editors())
                if (s.panel == which) {
                    v->addWidget(s.widget);
                    sections_.push_back({panelTitle(which), s.widget, r->kind()});
                }
        v->addStretch();
        panels_.push_back({panelTitle(which), panel, left});
    }
    panels_.push_back({tr("Solver options"), buildSolverPanel(), false});
}

ProjectEditors::~ProjectEditors()
{
    // Editors lose focus while the window is torn down and would send a last edit: not any more.
    kit_.silence();
    robotCombo_->blockSignals(true);
}

QWidget* ProjectEditors::buildSolverPanel()
{
    auto* panel = new QWidget;
    auto* layout = new QVBoxLayout(panel);
    using P = AugmentedLagrangianOptions::Preconditioner;
    using I = AugmentedLagrangianOptions::InnerSolver;
    // Which planner F6 (Run > Plan) uses: the project's "planner.solver".
    static const PlannerKind planners[] = {PlannerKind::InteriorPoint, PlannerKind::AugmentedLagrangian, PlannerKind::Ipopt};
    kit_.addChoice(layout, "planner", tr("Planner (F6)"),
                   {"interior point (VariPlan's, the default)", "AL (seed 001's augmented Lagrangian)", "Ipopt (the reference)"},
                   [](const Project& p) { return static_cast<int>(std::find(std::begin(planners), std::end(planners), p.planner.solver) - std::begin(planners)); },
                   [](Project& p, int i) { p.planner.solver = planners[i]; });
    plannerNote_ = new QLabel;
    plannerNote_->setObjectName("plannerNote");
    plannerNote_->setWordWrap(true);
    plannerNote_->setStyleSheet("color: #666;");
    layout->addWidget(plannerNote_);
    static const I inners[] = {I::InteriorPoint, I::Stagewise, I::Lbfgs};
    kit_.addChoice(layout, "alInner", tr("AL: inner loop"),
                   {"ipm (the interior point, all variables; the default)", "ddp (stagewise Newton on the controls)", "lbfgs (the paper's)"},
                   [](const Project& p) { return static_cast<int>(std::find(std::begin(inners), std::end(inners), p.planner.al.innerSolver) - std::begin(inners)); },
                   [](Project& p, int i) { p.planner.al.innerSolver = inners[i]; });
    preconditionerCombo_ = kit_.addChoice(layout, "alPreconditioner", tr("AL: L-BFGS preconditioner"), {"newton", "diagonal", "none"},
                   [](const Project& p) { return p.planner.al.preconditioner == P::Newton ? 0 : p.planner.al.preconditioner == P::Diagonal ? 1 : 2; },
                   [](Project& p, int i) { p.planner.al.preconditioner = i == 0 ? P::Newton : i == 1 ? P::Diagonal : P::None; });
    kit_.addSwitch(layout, "ipoptLimitedMemory", tr("Ipopt: limited-memory Hessian (quasi-Newton, not the exact one)"),
                   [](const Project& p) { return p.planner.ipopt.limitedMemoryHessian; },
                   [](Project& p, bool on) { p.planner.ipopt.limitedMemoryHessian = on; });
    layout->addWidget(kit_.makeForm("solver", solverFields()));
    layout->addStretch();
    return panel;
}

bool ProjectEditors::panelApplies(const QString& title, const std::string& kind) const
{
    bool anyRobot = false;
    for (const Section& s : sections_)
        if (s.panel == title) {
            anyRobot = true;
            if (s.kind == kind) return true;
        }
    return !anyRobot || title == panelTitle(RobotWorkbench::Panel::Project);  // the chooser and the solver options: always
}

void ProjectEditors::show(const Project& p, RobotWorkbench& active)
{
    for (std::size_t i = 0; i < registeredRobots().size(); ++i)
        if (registeredRobots()[i].kind == p.activeKind()) robotCombo_->setCurrentIndex(static_cast<int>(i));
    kit_.show(p);
    // The preconditioner is L-BFGS's: it does nothing for the DDP inner loop, so it is greyed out.
    enableControl(preconditionerCombo_, p.planner.al.innerSolver == AugmentedLagrangianOptions::InnerSolver::Lbfgs);
    const std::string runs = p.active().plannerName(p.planner.solver);
    // Along the arm's path its barrier solve takes the interior point's and the AL's place (the
    // toolbar said "Plan (barrier, along the path)" over "Planner (F6): interior point").
    plannerNote_->setText(runs == displayName(p.planner.solver)
                              ? QString()
                              : tr("F6 runs %1 for %2 as it is set to plan now; this choice is for plans in its own coordinates.")
                                    .arg(QString::fromStdString(runs), QString::fromStdString(p.active().title())));
    plannerNote_->setVisible(!plannerNote_->text().isEmpty());
    // Only the active robot's editors are shown: the others keep their values for a switch back.
    for (const Section& s : sections_) s.widget->setVisible(s.kind == p.activeKind());
    active.show(p);
}

void ProjectEditors::showIssues(const ValidationReport& r, RobotWorkbench& active)
{
    kit_.showIssues(r);
    active.showIssues(r);
}

}  // namespace variplan::gui
