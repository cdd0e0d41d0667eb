#pragma once
// The planar five-bar (2-DOF, two revolute actuators on the base: the DexTAR layout) as a robot of
// the project: the mechanism and its planning settings (planning/FiveBarPlanningCase.h), in the
// document's "five-bar" section (a variplan-five-bar object, io/FiveBarScenario.h). It is planned
// in Cartesian coordinates of its end effector by minimum time and energy, in one working and one
// assembly mode, clear of its type-1 and type-2 singularities.

#include "planning/FiveBarPlanningCase.h"
#include "robots/RobotCase.h"

namespace variplan {

class FiveBarCase final : public RobotCase, public FiveBarPlanningCase {
public:
    static constexpr const char* kKind = "five-bar";

    FiveBarCase();  ///< five-bar-pick
    explicit FiveBarCase(FiveBarPlanningCase c) : FiveBarPlanningCase(std::move(c)) {}

    std::unique_ptr<RobotCase> clone() const override { return std::make_unique<FiveBarCase>(*this); }
    std::string kind() const override { return kKind; }
    std::string title() const override { return "the planar five-bar"; }
    std::string caseName() const override { return name; }
    std::string forceUnit() const override { return "N m"; }
    int intervals() const override { return settings.intervals; }
    void setIntervals(int n) override { settings.intervals = n; }

    std::vector<std::string> sections() const override { return {"five-bar"}; }
    std::vector<std::string> formerSections() const override { return {"five_bar"}; }
    void readSections(const JsonReader& root, const QJsonObject& json) override;
    void writeSections(QJsonObject& root) const override;
    void validate(ValidationReport& report) const override;

    std::shared_ptr<const TimeEnergyProblem> planningProblem(const PathIkResult* ik,
                                                             std::vector<std::size_t>* passagePathIndices) const override;
    PlanRun plan(const PlanContext& context) const override;
    PlanRun initialSolution(const IkRun* ik) const override;
    /// k, t, h, x, y, vx, vy, ax, ay, tau1, tau2, cost, power, work, theta1, theta2 (rad), and the
    /// margins type1_1, type1_2, type2 (sines).
    std::string planCsv(const PlanRun& run) const override;
    std::string summaryCase(const PlanRun& run, const IkRun* ik) const override;
    std::string summaryCostTerms(const PlanRun& run) const override;
    std::string summaryForces(const PlanRun& run) const override;

    std::vector<ProjectOption> options() const override;
    std::vector<OptionExemption> optionExemptions() const override;
    std::vector<FlagSpec> flags() const override;
    void applyFlags(const FlagValues& set) override;
    std::vector<StudyParameterSpec> studyParameters() const override;
    void setStudyParameter(const std::string& id, double value) override;
};

}  // namespace variplan
