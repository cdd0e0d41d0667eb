#include "robots/GoughStewartCase.h"

#include "io/GoughStewartScenario.h"
#include "io/PlanCsv.h"
#include "io/TextFormat.h"
#include "robots/TimeEnergyPlanning.h"

#include <stdexcept>

namespace variplan {

GoughStewartCase::GoughStewartCase() : GoughStewartPlanningCase(goughStewartCase("hexapod-lift-and-turn")) {}

void GoughStewartCase::readSections(const JsonReader& root, const QJsonObject& json)
{
    if (!root.has("gough-stewart")) return;
    (void)root.object("gough-stewart");  // marks the key as read; the hexapod reader checks its inside
    static_cast<GoughStewartPlanningCase&>(*this) =
        readSection("gough-stewart", [&] { return goughStewartCaseFromJson(json.value("gough-stewart").toObject(), false); });
}

void GoughStewartCase::writeSections(QJsonObject& root) const { root["gough-stewart"] = goughStewartCaseToJson(*this); }

void GoughStewartCase::validate(ValidationReport& r) const
{
    ValidationReport own;
    collectIssues(own);
    r.merge(own, "gough-stewart.");
}

std::shared_ptr<const TimeEnergyProblem> GoughStewartCase::planningProblem(const PathIkResult*, std::vector<std::size_t>*) const
{
    return asPlanned(std::make_shared<TimeEnergyProblem>(robot(), settings));
}

PlanRun GoughStewartCase::plan(const PlanContext& context) const { return planTimeEnergy(kind(), planningProblem(nullptr, nullptr), context); }

PlanRun GoughStewartCase::initialSolution(const IkRun*) const { return initialSolutionPlan(kind(), planningProblem(nullptr, nullptr)); }

std::string GoughStewartCase::planCsv(const PlanRun& run) const { return hexapodPlanCsvText(*run.problem, hexapod, run.result.z); }

std::string GoughStewartCase::summaryCase(const PlanRun&, const IkRun*) const
{
    const TimeEnergyWeights& w = settings.weights;
    return format("scenario      %s: 6-leg Gough-Stewart platform in pose coordinates, N = %d, platform %s kg, %zu passage pose(s),\n"
                  "              singularity margin %g, weights U = %g I, Q = %g I, iota = %g, delta = %g\n",
                  name.c_str(), settings.intervals, fixedOrExponent(hexapod.platformMass, 1).c_str(), settings.passages.size(), singularityMargin, w.U(0, 0),
                  w.Q(0, 0), w.iota, w.delta);
}

std::string GoughStewartCase::summaryCostTerms(const PlanRun&) const { return "sum h tau^T U tau + integral of pose_d^T Q pose_d dt"; }

std::string GoughStewartCase::summaryForces(const PlanRun& run) const
{
    return format("peak force    %s N (largest leg force)\n", fixedOrExponent(run.peakForce, 3).c_str());
}

std::vector<ProjectOption> GoughStewartCase::options() const
{
    std::vector<ProjectOption> out = parallelMachineOptions("gough-stewart");
    return out;
}

std::vector<OptionExemption> GoughStewartCase::optionExemptions() const { return parallelMachineExemptions("gough-stewart"); }

std::vector<FlagSpec> GoughStewartCase::flags() const
{
    return parallelMachineFlags();
}

void GoughStewartCase::applyFlags(const FlagValues& set)
{
    applyTimeEnergyWeightFlags(settings.weights, set);
    if (flagSet(set, "ee-mass")) hexapod.platformMass = flagNumber(set, "ee-mass");
}

std::vector<StudyParameterSpec> GoughStewartCase::studyParameters() const
{
    return {timeWeightStudy(),
            {"ee-mass", "platform mass [kg]", {5.0, 10.0, 20.0, 30.0, 40.0}}};
}

void GoughStewartCase::setStudyParameter(const std::string& id, double v)
{
    if (id == "iota") settings.weights.iota = v;
    else if (id == "ee-mass") hexapod.platformMass = v;
    else throw std::invalid_argument("study parameter " + id + " does not apply to the Gough-Stewart platform (iota, ee-mass)");
}

}  // namespace variplan
