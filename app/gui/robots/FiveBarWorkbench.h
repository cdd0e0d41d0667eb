#pragma once
// The planar five-bar in the window: its geometry, masses, torque limits, working and assembly
// modes, its task (start, target, passages dragged on the canvas or typed in the passage table),
// singularity margins and weights; its canvas with the singular regions shaded, and its margins
// and joint angles along a plan.

#include "EditorKit.h"
#include "robots/RobotWorkbench.h"

namespace variplan::widgets {
class FiveBarCanvas;
}

namespace variplan::gui {

class PassageEditor;

class FiveBarWorkbench : public RobotWorkbench {
    Q_OBJECT
public:
    explicit FiveBarWorkbench(ProjectDocument& document, QObject* parent = nullptr);
    ~FiveBarWorkbench() override;

    std::string kind() const override;
    QString title() const override { return tr("Planar five-bar (2 revolute actuators)"); }
    QString shortName() const override { return "five-bar"; }
    QWidget* canvas() const override;
    Showcase showcase() const override { return {0, "planAl", false, 15, {900, 700}, {"Manipulability", "Torques"}, {}}; }
    std::vector<EditorSection> editors() override { return sections_; }
    QStringList plotTabs() const override;

    void activated() override;
    void show(const Project& project) override;
    void showIssues(const ValidationReport& report) override;
    void drawPlan(const PlanRun* run, const Project& project) override;
    void setPlanStale(bool stale) override;
    void showPlannedState(const Project& project, const PlannedSample& state, bool atSample) override;
    QString forceAxis() const override { return tr("joint torque [N m]"); }
    QString forceSymbol() const override { return "tau"; }
    QString manipulabilityTitle() const override { return tr("Singularity margins"); }
    void plotPlan(PlotBoard& board, const PlanRun& run, const Project& project, const QString& solver) override;
    QStringList planPlots() const override { return {"Manipulability", "Joint angles"}; }

private:
    QWidget* buildRobotEditors();
    QWidget* buildPlanningEditors();

    EditorKit kit_;
    widgets::FiveBarCanvas* canvas_ = nullptr;
    std::vector<EditorSection> sections_;
    PassageEditor* passages_ = nullptr;
};

}  // namespace variplan::gui
