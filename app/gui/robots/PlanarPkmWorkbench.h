#pragma once
// The planar PKM in the window: its geometry, masses, actuator and friction models, its task
// (start, target, passages dragged on the canvas or typed in the passage table), singularity
// margins and weights; its canvas with the singular regions shaded, and its margins along a plan.

#include "EditorKit.h"
#include "robots/RobotWorkbench.h"

namespace variplan::widgets {
class PlanarPkmCanvas;
}

namespace variplan::gui {

class PassageEditor;

class PlanarPkmWorkbench : public RobotWorkbench {
    Q_OBJECT
public:
    explicit PlanarPkmWorkbench(ProjectDocument& document, QObject* parent = nullptr);
    ~PlanarPkmWorkbench() override;

    std::string kind() const override;
    QString title() const override { return tr("Planar PKM (seed 001)"); }
    QString shortName() const override { return "pkm"; }
    QWidget* canvas() const override;
    Showcase showcase() const override { return {0, "planAl", false, 15, {900, 700}, {}, {}}; }  // seed001-line as the paper plans it
    std::vector<EditorSection> editors() override { return sections_; }
    QStringList plotTabs() const override;

    void activated() override;
    void show(const Project& project) override;
    void showIssues(const ValidationReport& report) override;
    void drawPlan(const PlanRun* run, const Project& project) override;
    void setPlanStale(bool stale) override;
    void showPlannedState(const Project& project, const PlannedSample& state, bool atSample) override;
    QString forceAxis() const override { return tr("slider force [N]"); }
    QString forceSymbol() const override { return "F"; }
    QString forcesTitle() const override { return tr("Slider forces"); }
    QString manipulabilityTitle() const override { return tr("Singularity margins"); }
    void plotPlan(PlotBoard& board, const PlanRun& run, const Project& project, const QString& solver) override;
    QStringList planPlots() const override { return {"Manipulability"}; }

private:
    QWidget* buildRobotEditors();
    QWidget* buildPlanningEditors();

    EditorKit kit_;
    widgets::PlanarPkmCanvas* canvas_ = nullptr;
    std::vector<EditorSection> sections_;
    PassageEditor* passages_ = nullptr;
};

}  // namespace variplan::gui
