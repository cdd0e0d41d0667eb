#pragma once
// The redundant planar serial arm (the parallel variational-IK paper) as a robot of the project: its scenario (the arm, its
// path, the IK solver and trajectory settings: io/ArmScenario.h) and its planning settings
// (planning/ArmPlanningCase.h), in the document's "serial-arm" and "serial-arm-planning" sections. It is planned
// along its IK path: in joint space through passage configurations (the time-energy problem of
// Khoukhi et al. (2005) posed on the arm), or the path itself timed (planning/ArmPathTiming.h).

#include "io/ArmScenario.h"
#include "planning/ArmPlanningCase.h"
#include "robots/RobotCase.h"

namespace variplan {

class SerialArmCase final : public RobotCase {
public:
    static constexpr const char* kKind = "serial-arm";

    ArmScenario scenario;              ///< the arm, its path, IK and trajectory settings
    ArmPlanningOptions planning;    ///< planning settings and weights (passages by path index too)

    SerialArmCase();  ///< the parallel variational-IK paper's arm on the circle
    explicit SerialArmCase(ArmScenario s) : scenario(std::move(s)) {}

    std::unique_ptr<RobotCase> clone() const override { return std::make_unique<SerialArmCase>(*this); }
    std::string kind() const override { return kKind; }
    std::string title() const override { return "the serial arm"; }
    std::string plannerName(PlannerKind kind) const override;
    std::string caseName() const override { return scenario.name; }
    std::string caseDescription() const override { return scenario.description; }
    std::string forceUnit() const override { return "N m"; }
    int intervals() const override { return planning.intervals; }
    void setIntervals(int n) override { planning.intervals = n; }

    std::vector<std::string> sections() const override { return {"serial-arm", "serial-arm-planning"}; }
    std::vector<std::string> formerSections() const override { return {"arm", "arm_planning"}; }
    void readSections(const JsonReader& root, const QJsonObject& json) override;
    void writeSections(QJsonObject& root) const override;
    void validate(ValidationReport& report) const override;
    void setBaseDirectory(const std::string& folder) override { scenario.baseDirectory = folder; }

    using RobotCase::ikScenario;
    const ArmScenario* ikScenario() const override { return &scenario; }
    void validateIk(ValidationReport& report) const override;
    bool ikMatches(const IkRun& ik, std::string* why = nullptr) const override;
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
