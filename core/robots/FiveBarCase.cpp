#include "robots/FiveBarCase.h"

#include "io/CsvNumber.h"
#include "io/FiveBarScenario.h"
#include "io/TextFormat.h"
#include "robots/TimeEnergyPlanning.h"

#include <limits>
#include <stdexcept>

namespace variplan {

FiveBarCase::FiveBarCase() : FiveBarPlanningCase(fiveBarCase("five-bar-pick")) {}

void FiveBarCase::readSections(const JsonReader& root, const QJsonObject& json)
{
    if (!root.has("five-bar")) return;
    (void)root.object("five-bar");  // marks the key as read; the five-bar reader checks its inside
    static_cast<FiveBarPlanningCase&>(*this) =
        readSection("five-bar", [&] { return fiveBarCaseFromJson(json.value("five-bar").toObject(), false); });
}

void FiveBarCase::writeSections(QJsonObject& root) const { root["five-bar"] = fiveBarCaseToJson(*this); }

void FiveBarCase::validate(ValidationReport& r) const
{
    ValidationReport own;
    collectIssues(own);
    r.merge(own, "five-bar.");
}

std::shared_ptr<const TimeEnergyProblem> FiveBarCase::planningProblem(const PathIkResult*, std::vector<std::size_t>*) const
{
    return asPlanned(std::make_shared<TimeEnergyProblem>(robot(), settings));
}

PlanRun FiveBarCase::plan(const PlanContext& context) const { return planTimeEnergy(kind(), planningProblem(nullptr, nullptr), context); }

PlanRun FiveBarCase::initialSolution(const IkRun*) const { return initialSolutionPlan(kind(), planningProblem(nullptr, nullptr)); }

std::string FiveBarCase::planCsv(const PlanRun& run) const
{
    std::string out = "k,t,h,x,y,vx,vy,ax,ay,tau1,tau2,cost,power,work,theta1,theta2,type1_1,type1_2,type2\n";
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const auto samples = run.problem->samples(run.result.z);
    for (std::size_t k = 0; k < samples.size(); ++k) {
        const PlannedSample& s = samples[k];
        const Point2 p(s.p[0], s.p[1]);
        const auto theta = fiveBarInverseKinematics(bar, p);
        const FiveBarMargins m = fiveBarMargins(bar, p);
        out += std::to_string(k);
        for (double v : {s.t, s.h, s.p[0], s.p[1], s.w[0], s.w[1], s.v[0], s.v[1], s.tau[0], s.tau[1], s.cost, s.power, s.work,
                         theta ? (*theta)[0] : nan, theta ? (*theta)[1] : nan, m.type1[0], m.type1[1], m.type2})
            out += ',' + formatDouble(v);
        out += '\n';
    }
    return out;
}

std::string FiveBarCase::summaryCase(const PlanRun&, const IkRun*) const
{
    const TimeEnergyWeights& w = settings.weights;
    return format("scenario      %s: planar five-bar, working mode %s, N = %d, EE mass %s kg, %zu passages,\n"
                  "              margins %g (type 1) and %g (type 2), weights U = %g I, Q = %g I, iota = %g, delta = %g\n",
                  name.c_str(), workingModeString(bar.elbows).c_str(), settings.intervals, fixedOrExponent(bar.endEffectorMass, 2).c_str(), settings.passages.size(),
                  settings.type1Margin, settings.type2Margin, w.U(0, 0), w.Q(0, 0), w.iota, w.delta);
}

std::string FiveBarCase::summaryCostTerms(const PlanRun&) const { return "sum h tau^T U tau + integral of v^T Q v dt"; }

std::string FiveBarCase::summaryForces(const PlanRun& run) const { return format("peak torque   %s N m\n", fixedOrExponent(run.peakForce, 4).c_str()); }

std::vector<ProjectOption> FiveBarCase::options() const
{
    return {{"five-bar.planning.weights.delta_form", optionNames({"integrated", "per-sample"}),
             {{"five-bar.planning.weights.delta", QJsonValue(1e-4)}}}};
}

std::vector<OptionExemption> FiveBarCase::optionExemptions() const
{
    return {{"five-bar.format", "the section's kind"},
            {"five-bar.name", "free text"},
            {"five-bar.robot.type", "fixed per section"},
            {"five-bar.robot.name", "free text"},
            {"five-bar.robot.working_mode", "the mechanism's branch: a task's points lie in one (the FK/IK tests cover all four)"},
            {"five-bar.robot.assembly_mode", "the mechanism's branch: a task's points lie in one (the FK/IK tests cover both)"}};
}

std::vector<FlagSpec> FiveBarCase::flags() const { return parallelMachineFlags(); }

void FiveBarCase::applyFlags(const FlagValues& set)
{
    applyTimeEnergyWeightFlags(settings.weights, set);
    if (flagSet(set, "ee-mass")) bar.endEffectorMass = flagNumber(set, "ee-mass");
}

std::vector<StudyParameterSpec> FiveBarCase::studyParameters() const
{
    return {timeWeightStudy(), {"ee-mass", "end-effector mass [kg]", {0.1, 0.25, 0.5, 1.0, 2.0}}};
}

void FiveBarCase::setStudyParameter(const std::string& id, double v)
{
    if (id == "iota") settings.weights.iota = v;
    else if (id == "ee-mass") bar.endEffectorMass = v;
    else throw std::invalid_argument("study parameter " + id + " does not apply to the planar five-bar (iota, ee-mass)");
}

}  // namespace variplan
