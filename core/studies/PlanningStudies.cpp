#include "studies/PlanningStudies.h"

#include "parallel/JobRunner.h"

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

namespace {
void applyParameter(Project& p, StudyParameter parameter, double v)
{
    const bool arm = p.robot == ProjectRobot::SerialArm;
    if (p.robot == ProjectRobot::Hexapod) {
        switch (parameter) {
        case StudyParameter::Iota: p.hexapod.settings.weights.iota = v; return;
        case StudyParameter::EndEffectorMass: p.hexapod.hexapod.platformMass = v; return;
        case StudyParameter::LegMass:
        case StudyParameter::SliderMass:
            throw std::invalid_argument("study parameter " + toString(parameter) + " applies to the planar PKM only");
        }
    }
    switch (parameter) {
    case StudyParameter::Iota: (arm ? p.armPlanning.iota : p.pkm.settings.weights.iota) = v; return;
    case StudyParameter::EndEffectorMass: (arm ? p.arm.arm.payloadMass : p.pkm.pkm.endEffectorMass) = v; return;
    case StudyParameter::LegMass:
    case StudyParameter::SliderMass:
        if (arm) throw std::invalid_argument("study parameter " + toString(parameter) + " applies to the PKM only");
        (parameter == StudyParameter::LegMass ? p.pkm.pkm.legMass : p.pkm.pkm.sliderMass) = v;
        return;
    }
}
}  // namespace

std::vector<StudyPoint> runProjectStudy(const Project& base, StudyParameter parameter, const std::vector<double>& values,
                                        const StudyOptions& options, const IkRun* ik)
{
    // Validate every variant up front, so a bad value fails before any work starts.
    if (values.empty() || values.size() > kMaxStudyValues)
        throw std::invalid_argument("a study takes 1 .. " + std::to_string(kMaxStudyValues) + " values, got " + std::to_string(values.size()));
    std::vector<Project> variants;
    for (double v : values) {
        Project p = base;
        applyParameter(p, parameter, v);
        if (const ValidationReport r = validateProject(p); !r.ok()) throw std::invalid_argument(r.text());
        variants.push_back(std::move(p));
    }
    IkRun own;
    if (base.robot == ProjectRobot::SerialArm && !ik && !variants.empty()) {
        own = runIk(base, {}, options.cancel);  // the parameters studied leave the IK path as it is
        ik = &own;
    }
    JobRunner runner;
    return runner.run<StudyPoint>(static_cast<int>(variants.size()), [&](int i) {
        const PlanRun run = runPlan(variants[static_cast<std::size_t>(i)], options.solver, ik, {}, options.cancel);
        StudyPoint pt;
        pt.parameter = values[static_cast<std::size_t>(i)];
        pt.status = run.result.status;
        pt.travelTime = run.travelTime;
        pt.cost = run.cost;
        pt.work = run.work;
        pt.objective = run.result.objective;
        pt.maxViolation = std::max(run.result.equalityViolation, run.result.inequalityViolation);
        pt.maxForce = run.peakForce;
        pt.iterations = run.result.iterations;
        pt.history = run.result.history;
        return pt;
    }, options.threads, options.cancel, [&](int i, int, const StudyPoint& pt) {
        if (options.done) options.done(i, pt);
    });
}

std::vector<StudyPoint> runPlanningStudy(const PlanningCase& base, StudyParameter parameter,
                                         const std::vector<double>& values, bool useIpopt, int threads)
{
    StudyOptions o;
    o.solver = useIpopt ? PlannerKind::Ipopt : PlannerKind::AugmentedLagrangian;
    o.threads = threads;
    return runProjectStudy(Project::fromPlanningCase(base), parameter, values, o);
}

}  // namespace variplan
