#pragma once
// One robot's part of a project: its model, its task and its planning settings, and everything the
// rest of VariPlan asks of a robot -- its sections of the project document (read, write, validate
// with field-keyed errors), its planning problem and plan (and, for a robot planned along an IK
// path, that path), its plan CSV and summary lines, its command-line flags, its options under test
// and its study parameters. Each robot implements it once, in its own files, and is listed in
// robots/RobotRegistry; nothing else branches on the kind of robot.

#include "common/ValidationReport.h"
#include "io/JsonReader.h"
#include "robots/CommandLineFlags.h"
#include "robots/ProjectOption.h"
#include "robots/RobotRuns.h"

#include <QJsonObject>
#include <memory>
#include <string>
#include <vector>

namespace variplan {

struct ArmScenario;

/// A parameter a study sweeps (variplan-cli study, the window's Study dialog and its Sensitivity tab).
struct StudyParameterSpec {
    std::string id;      ///< "iota", "ee-mass", "torque-limit": the CLI's word
    std::string axis;    ///< "payload mass [kg]": the plot axis, with the unit
    std::vector<double> values;  ///< the window's default sweep (SI units)
};

/// The time weight iota, every robot's first study (the time-energy Pareto front).
inline StudyParameterSpec timeWeightStudy() { return {"iota", "time weight ι [1/s]", {0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0}}; }

class RobotCase {
public:
    virtual ~RobotCase() = default;
    virtual std::unique_ptr<RobotCase> clone() const = 0;

    /// "serial-arm", "planar-pkm", "gough-stewart": the document's robot_kind and the CLI's word.
    virtual std::string kind() const = 0;
    /// "the serial arm": how messages and the window name the robot.
    virtual std::string title() const = 0;
    /// The name of its case ("arm-circle", "pkm-line").
    virtual std::string caseName() const = 0;
    /// Its case's description (free text), the project's when it is opened alone.
    virtual std::string caseDescription() const { return {}; }
    /// What a plan asked of this planner runs, as messages and the window name it: displayName(kind),
    /// unless the case plans otherwise (the arm timed along its path: "barrier" for the AL and the
    /// interior point, "Ipopt", "TOPP-RA" alone).
    virtual std::string plannerName(PlannerKind kind) const { return displayName(kind); }
    /// The unit of its actuator forces: "N" (linear actuators), "N m" (joint torques).
    virtual std::string forceUnit() const = 0;
    /// Planning intervals N (the arm's joint-space plan; along its path the path points are the grid).
    virtual int intervals() const = 0;
    virtual void setIntervals(int n) = 0;

    // --- Its part of the project document (SI units).
    /// The top-level keys it owns ("serial-arm" and "serial-arm-planning"; "planar-pkm"; "gough-stewart").
    virtual std::vector<std::string> sections() const = 0;
    /// The same sections' names in version 1 documents (before they were named for the kind),
    /// still read: "arm" and "arm_planning"; "pkm"; "hexapod"; "five_bar".
    virtual std::vector<std::string> formerSections() const { return {}; }
    /// Reads its sections from the document's root; an absent section keeps the default. Errors
    /// through `root` (the active JsonIssueCollector), keyed by the full path ("planar-pkm.robot.L").
    virtual void readSections(const JsonReader& root, const QJsonObject& json) = 0;
    virtual void writeSections(QJsonObject& root) const = 0;
    /// Every problem of its sections, keyed by JSON path.
    virtual void validate(ValidationReport& report) const = 0;
    /// The folder of the file it was read from (relative file names in its sections).
    virtual void setBaseDirectory(const std::string& /*folder*/) {}

    // --- Planning.
    /// The scenario whose IK path the robot is planned along (the serial arm's); null when none.
    virtual const ArmScenario* ikScenario() const { return nullptr; }
    /// The problems of what its IK path reads (the arm, its path, the IK solvers and the trajectory;
    /// not the planning that follows it): an invalid N stops a plan, not the IK it is planned along.
    /// Nothing for a robot without an IK path.
    virtual void validateIk(ValidationReport& /*report*/) const {}
    ArmScenario* ikScenario() { return const_cast<ArmScenario*>(static_cast<const RobotCase&>(*this).ikScenario()); }
    /// True when `ik` solves this robot along its path (an IK kept from before an undo or of another
    /// arm does not); `why` says what differs. Robots without an IK path: always false.
    virtual bool ikMatches(const IkRun& /*ik*/, std::string* why = nullptr) const
    {
        if (why) *why = "this robot is not planned along an IK path";
        return false;
    }
    /// The time-energy problem (null where the robot is planned otherwise, the arm along its path).
    /// `ik`: the solved path of a robot planned along one. Throws std::invalid_argument naming the field.
    virtual std::shared_ptr<const TimeEnergyProblem> planningProblem(const PathIkResult* ik,
                                                                     std::vector<std::size_t>* passagePathIndices) const = 0;
    /// Plans (context.ik: the solved path, checked with ikMatches; null: solved here first).
    virtual PlanRun plan(const PlanContext& context) const = 0;
    /// The kinematic initial solution as a run (throws std::invalid_argument where there is none).
    virtual PlanRun initialSolution(const IkRun* ik) const = 0;
    /// The plan CSV of a run of this robot (io/PlanCsv.h), byte-identical between the CLI and the window.
    virtual std::string planCsv(const PlanRun& run) const = 0;
    /// The summary's opening lines ("scenario ..."), its cost terms, and its force lines ("peak ...").
    virtual std::string summaryCase(const PlanRun& run, const IkRun* ik) const = 0;
    virtual std::string summaryCostTerms(const PlanRun& run) const = 0;
    virtual std::string summaryForces(const PlanRun& run) const = 0;

    // --- Options under test, command-line flags, studies.
    /// Its boolean and enumerated options (project/ProjectOptions adds the planner's).
    virtual std::vector<ProjectOption> options() const = 0;
    /// Boolean or string fields of its sections that are not options, with the reason.
    virtual std::vector<OptionExemption> optionExemptions() const = 0;
    /// The command-line overrides it takes, in one table.
    virtual std::vector<FlagSpec> flags() const = 0;
    /// Applies the set flags it takes; `set` holds every flag set (the planner's too), so a robot can
    /// refuse a combination. Throws std::invalid_argument("--name: ...").
    virtual void applyFlags(const FlagValues& set) = 0;
    /// Every study this robot takes (the CLI's study PARAMETER, the window's Study dialog): the time
    /// weight (the Pareto front) first, then the sensitivities, the one offered first leading.
    virtual std::vector<StudyParameterSpec> studyParameters() const = 0;
    /// Sets one (by id); throws std::invalid_argument for a parameter it does not have.
    virtual void setStudyParameter(const std::string& id, double value) = 0;

protected:
    RobotCase() = default;
    RobotCase(const RobotCase&) = default;
    RobotCase& operator=(const RobotCase&) = default;
};

}  // namespace variplan
