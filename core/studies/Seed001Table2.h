#pragma once
// Re-runs Khoukhi et al.'s (2005) experiments on our planner and holds the paper's figures beside them:
// Table 2's convergence grid (NDisc intervals with NPrimal inner / NDual outer iterations), the
// kinematic initial solution's force violations, time-energy vs energy-only travel time, passage
// precision and the EE mass 20 -> 30 kg sensitivity.

#include "planning/PlanResult.h"
#include "planning/Seed001Scenarios.h"

#include <array>
#include <vector>

namespace variplan {

struct PaperTable2Row {
    int intervals, primal, dual;
    double cpu, travelTime, energy, apEq, apIneq;
};
extern const std::array<PaperTable2Row, 4> kPaperTable2Seed001;

struct PlanSummary {
    std::string solver;
    int intervals = 0;
    int primal = 0, dual = 0;  ///< iteration limits used (0 = defaults)
    PlanStatus status = PlanStatus::Failed;
    double seconds = 0.0, travelTime = 0.0, energy = 0.0, objective = 0.0;
    double apEq = 0.0, apIneq = 0.0;
    int outer = 0, inner = 0;
    double maxForce = 0.0;         ///< N, max |tau| over the samples
    double startForce = 0.0;       ///< N, max |tau| at the first sample
};

/// Plans `c` with the AL (iteration limits primal/dual when > 0) or Ipopt and summarises it.
PlanSummary summarisePlan(const PlanarPkmPlanningCase& c, bool useIpopt, int primal = 0, int dual = 0);

struct InitialSolutionCheck {
    double travelTime = 0.0;
    double maxForce[2] = {0.0, 0.0};  ///< N, per actuator over the trapezoidal profile
    double worstViolation = 0.0;      ///< N beyond the force limits (0 = none)
};
InitialSolutionCheck checkInitialSolution(const PlanarPkmPlanningCase& c);

/// Largest distance of the planned passage samples from their points (m).
double passagePrecision(const PlanarPkmPlanningCase& c, const Eigen::VectorXd& z);

}  // namespace variplan
