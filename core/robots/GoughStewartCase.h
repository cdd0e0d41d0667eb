#pragma once
// The 6-DOF Gough-Stewart platform (hexapod) as a robot of the project: the platform and its
// planning settings (a GoughStewartPlanningCase: planning/GoughStewartPlanningCase.h), in the document's
// "gough-stewart" section (a variplan-gough-stewart object, io/GoughStewartScenario.h). It is planned in pose
// coordinates by minimum time and energy, clear of its singularities.

#include "planning/GoughStewartPlanningCase.h"
#include "robots/RobotCase.h"

namespace variplan {

class GoughStewartCase final : public RobotCase, public GoughStewartPlanningCase {
public:
    static constexpr const char* kKind = "gough-stewart";

    GoughStewartCase();  ///< seed001-hexapod
    explicit GoughStewartCase(GoughStewartPlanningCase c) : GoughStewartPlanningCase(std::move(c)) {}

    std::unique_ptr<RobotCase> clone() const override { return std::make_unique<GoughStewartCase>(*this); }
    std::string kind() const override { return kKind; }
    std::string title() const override { return "the Gough-Stewart platform"; }
    std::string caseName() const override { return name; }
    std::string forceUnit() const override { return "N"; }
    int intervals() const override { return settings.intervals; }
    void setIntervals(int n) override { settings.intervals = n; }

    std::vector<std::string> sections() const override { return {"gough-stewart"}; }
    std::vector<std::string> formerSections() const override { return {"hexapod"}; }
    void readSections(const JsonReader& root, const QJsonObject& json) override;
    void writeSections(QJsonObject& root) const override;
    void validate(ValidationReport& report) const override;

    std::shared_ptr<const TimeEnergyProblem> planningProblem(const PathIkResult* ik,
                                                             std::vector<std::size_t>* passagePathIndices) const override;
    PlanRun plan(const PlanContext& context) const override;
    PlanRun initialSolution(const IkRun* ik) const override;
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
