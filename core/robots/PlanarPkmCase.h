#pragma once
// Khoukhi et al.'s (2005) 2-DOF planar parallel kinematic machine as a robot of the project: the machine and
// its planning settings (a PlanarPkmPlanningCase: planning/Seed001Scenarios.h), in the document's "planar-pkm"
// section (a variplan-planar-pkm object, io/PlanarPkmScenario.h). It is planned in Cartesian
// coordinates of its end effector by minimum time and energy, clear of its singularities.

#include "planning/Seed001Scenarios.h"
#include "robots/RobotCase.h"

namespace variplan {

class PlanarPkmCase final : public RobotCase, public PlanarPkmPlanningCase {
public:
    static constexpr const char* kKind = "planar-pkm";

    PlanarPkmCase();  ///< seed001-line
    explicit PlanarPkmCase(PlanarPkmPlanningCase c) : PlanarPkmPlanningCase(std::move(c)) {}

    std::unique_ptr<RobotCase> clone() const override { return std::make_unique<PlanarPkmCase>(*this); }
    std::string kind() const override { return kKind; }
    std::string title() const override { return "the planar PKM"; }
    std::string caseName() const override { return name; }
    std::string forceUnit() const override { return "N"; }
    int intervals() const override { return settings.intervals; }
    void setIntervals(int n) override { settings.intervals = n; }

    std::vector<std::string> sections() const override { return {"planar-pkm"}; }
    std::vector<std::string> formerSections() const override { return {"pkm"}; }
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
