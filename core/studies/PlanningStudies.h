#pragma once
// Seed 001's parameter studies as parallel jobs: a sweep of the time weight iota (the time-energy
// Pareto front) and a sensitivity to one model parameter (EE mass by default). Each job is one
// independent planning solve; results are identical for any thread count.

#include "planning/PlanResult.h"
#include "planning/Seed001Scenarios.h"

#include <string>
#include <vector>

namespace variplan {

struct StudyPoint {
    double parameter = 0.0;
    PlanStatus status = PlanStatus::Failed;
    double travelTime = 0.0;  ///< s
    double cost = 0.0;        ///< weighted time-energy cost (not joules)
    double work = 0.0;        ///< J, actuator work
    double objective = 0.0;
    double maxViolation = 0.0;
    double maxForce = 0.0;  ///< N over all samples
    int iterations = 0;
};

enum class StudyParameter { Iota, EndEffectorMass, LegMass, SliderMass };
StudyParameter studyParameterFromString(const std::string& name);  ///< "iota", "ee-mass", ... ; throws
std::string toString(StudyParameter p);

/// Solves `base` once per value of the parameter, with Ipopt (useIpopt) or the AL.
std::vector<StudyPoint> runPlanningStudy(const PlanningCase& base, StudyParameter parameter,
                                         const std::vector<double>& values, bool useIpopt, int threads);

}  // namespace variplan
