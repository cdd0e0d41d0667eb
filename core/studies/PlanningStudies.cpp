#include "studies/PlanningStudies.h"

#include "parallel/JobRunner.h"
#include "planning/AugmentedLagrangian.h"
#include "planning/IpoptSolver.h"

#include <algorithm>
#include <stdexcept>

namespace variplan {

StudyParameter studyParameterFromString(const std::string& name)
{
    for (auto p : {StudyParameter::Iota, StudyParameter::EndEffectorMass, StudyParameter::LegMass, StudyParameter::SliderMass})
        if (toString(p) == name) return p;
    throw std::invalid_argument("unknown study parameter '" + name + "' (iota, ee-mass, leg-mass, slider-mass)");
}

std::string toString(StudyParameter p)
{
    switch (p) {
    case StudyParameter::Iota: return "iota";
    case StudyParameter::EndEffectorMass: return "ee-mass";
    case StudyParameter::LegMass: return "leg-mass";
    case StudyParameter::SliderMass: return "slider-mass";
    }
    return "iota";
}

std::vector<StudyPoint> runPlanningStudy(const PlanningCase& base, StudyParameter parameter,
                                         const std::vector<double>& values, bool useIpopt, int threads)
{
    // Validate every variant up front, so a bad value fails before any work starts.
    std::vector<PlanningCase> cases;
    for (double v : values) {
        PlanningCase c = base;
        switch (parameter) {
        case StudyParameter::Iota: c.settings.weights.iota = v; break;
        case StudyParameter::EndEffectorMass: c.pkm.endEffectorMass = v; break;
        case StudyParameter::LegMass: c.pkm.legMass = v; break;
        case StudyParameter::SliderMass: c.pkm.sliderMass = v; break;
        }
        PkmTimeEnergyProblem check(c.pkm, c.settings);  // throws std::invalid_argument naming the field
        cases.push_back(std::move(c));
    }
    JobRunner runner;
    return runner.run<StudyPoint>(static_cast<int>(cases.size()), [&](int i) {
        const PlanningCase& c = cases[static_cast<std::size_t>(i)];
        const PkmTimeEnergyProblem problem(c.pkm, c.settings);
        const PlanResult r = useIpopt ? solveWithIpopt(problem) : solveWithAugmentedLagrangian(problem);
        StudyPoint pt;
        pt.parameter = values[static_cast<std::size_t>(i)];
        pt.status = r.status;
        pt.travelTime = problem.travelTime(r.z);
        pt.cost = problem.cost(r.z);
        pt.work = problem.work(r.z);
        pt.objective = r.objective;
        pt.maxViolation = std::max(r.equalityViolation, r.inequalityViolation);
        for (const auto& s : problem.samples(r.z)) pt.maxForce = std::max(pt.maxForce, s.tau.cwiseAbs().maxCoeff());
        pt.iterations = r.iterations;
        return pt;
    }, threads);
}

}  // namespace variplan
