#include "robots/PlanarPkmCase.h"

#include "io/PlanCsv.h"
#include "io/PlanarPkmScenario.h"
#include "io/TextFormat.h"
#include "planning/PlanarPkmPlanningRobot.h"
#include "robots/TimeEnergyPlanning.h"

#include <stdexcept>

namespace variplan {

PlanarPkmCase::PlanarPkmCase() : PlanarPkmPlanningCase(seed001Case("pkm-line")) {}

void PlanarPkmCase::readSections(const JsonReader& root, const QJsonObject& json)
{
    if (!root.has("planar-pkm")) return;
    (void)root.object("planar-pkm");  // marks the key as read; the planning reader checks its inside
    static_cast<PlanarPkmPlanningCase&>(*this) = readSection("planar-pkm", [&] { return planarPkmCaseFromJson(json.value("planar-pkm").toObject(), false); });
}

void PlanarPkmCase::writeSections(QJsonObject& root) const { root["planar-pkm"] = planarPkmCaseToJson(*this); }

void PlanarPkmCase::validate(ValidationReport& r) const
{
    ValidationReport machine;
    pkm.collectIssues(machine);
    r.merge(machine, "planar-pkm.robot.");
    ValidationReport planning;
    if (machine.ok()) settings.collectIssues(PlanarPkmPlanningRobot(pkm, settings.type1Margin, settings.type2Margin), planning);
    else settings.collectRobotFreeIssues(2, planning);  // the points' checks need a sound machine
    r.merge(planning, "planar-pkm.planning.");
}

std::shared_ptr<const TimeEnergyProblem> PlanarPkmCase::planningProblem(const PathIkResult*, std::vector<std::size_t>*) const
{
    return asPlanned(std::make_shared<PlanarPkmTimeEnergyProblem>(pkm, settings));
}

PlanRun PlanarPkmCase::plan(const PlanContext& context) const { return planTimeEnergy(kind(), planningProblem(nullptr, nullptr), context); }

PlanRun PlanarPkmCase::initialSolution(const IkRun*) const { return initialSolutionPlan(kind(), planningProblem(nullptr, nullptr)); }

std::string PlanarPkmCase::planCsv(const PlanRun& run) const { return planarPkmPlanCsvText(*run.problem, pkm, run.result.z); }

std::string PlanarPkmCase::summaryCase(const PlanRun&, const IkRun*) const
{
    const TimeEnergyWeights& w = settings.weights;
    return format("scenario      %s, N = %d, EE mass %s kg, weights U = %g I, Q = %g I, iota = %g, delta = %g\n", name.c_str(),
                  settings.intervals, fixedOrExponent(pkm.endEffectorMass, 1).c_str(), w.U(0, 0), w.Q(0, 0), w.iota, w.delta);
}

std::string PlanarPkmCase::summaryCostTerms(const PlanRun&) const { return "sum h tau^T U tau + integral of v^T Q v dt"; }

std::string PlanarPkmCase::summaryForces(const PlanRun& run) const { return format("peak force    %s N\n", fixedOrExponent(run.peakForce, 3).c_str()); }

std::vector<ProjectOption> PlanarPkmCase::options() const
{
    std::vector<ProjectOption> out = parallelMachineOptions("planar-pkm");
    out.push_back({"planar-pkm.planning.type2_condition", optionNames({"legs-parallel", "leg-vertical"})});
    return out;
}

std::vector<OptionExemption> PlanarPkmCase::optionExemptions() const { return parallelMachineExemptions("planar-pkm"); }

std::vector<FlagSpec> PlanarPkmCase::flags() const
{
    std::vector<FlagSpec> out = parallelMachineFlags();
    out.push_back({"type2-condition", "PKM: the type-2 row keeps the legs from parallel (legs-parallel, default) or, as the paper states\n"
                                      "it (eq. 112), a leg from vertical (leg-vertical).", "legs-parallel|leg-vertical"});
    return out;
}

void PlanarPkmCase::applyFlags(const FlagValues& set)
{
    applyTimeEnergyWeightFlags(settings.weights, set);
    if (flagSet(set, "ee-mass")) pkm.endEffectorMass = flagNumber(set, "ee-mass");
    if (flagSet(set, "type2-condition")) try {
        settings.type2Condition = type2ConditionFromString(set.at("type2-condition"));
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string("--type2-condition: ") + e.what());
    }
}

std::vector<StudyParameterSpec> PlanarPkmCase::studyParameters() const
{
    return {timeWeightStudy(),
            {"ee-mass", "end-effector mass [kg]", {5.0, 10.0, 20.0, 30.0, 40.0}},
            {"leg-mass", "leg mass (each) [kg]", {2.0, 3.5, 5.07, 7.0, 10.0}},
            {"slider-mass", "slider mass (each) [kg]", {0.5, 1.0, 2.0, 4.0, 8.0}}};
}

void PlanarPkmCase::setStudyParameter(const std::string& id, double v)
{
    if (id == "iota") settings.weights.iota = v;
    else if (id == "ee-mass") pkm.endEffectorMass = v;
    else if (id == "leg-mass") pkm.legMass = v;
    else if (id == "slider-mass") pkm.sliderMass = v;
    else throw std::invalid_argument("study parameter " + id + " does not apply to the planar PKM (iota, ee-mass, leg-mass, slider-mass)");
}

}  // namespace variplan
