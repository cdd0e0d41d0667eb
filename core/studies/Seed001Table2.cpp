#include "studies/Seed001Table2.h"

#include "planning/AugmentedLagrangian.h"
#include "planning/IpoptSolver.h"

#include <algorithm>

namespace variplan {

const std::array<PaperTable2Row, 4> kPaperTable2Seed001 = {{
    {10, 4, 7, 12.62, 9.50, 6874.37, 3e-3, 3e-3},
    {20, 4, 7, 29.25, 8.01, 5156.28, 1e-3, 1e-3},
    {20, 5, 10, 35.54, 7.31, 4910.39, 5e-4, 4e-4},
    {30, 5, 10, 69.83, 6.07, 4010.23, 2e-5, 3e-5},
}};

PlanSummary summarisePlan(const PlanarPkmPlanningCase& c, bool useIpopt, int primal, int dual)
{
    const PlanarPkmTimeEnergyProblem problem(c.pkm, c.settings);
    PlanResult r;
    if (useIpopt) {
        r = solveWithIpopt(problem);
    } else {
        AugmentedLagrangianOptions o;
        o.innerSolver = AugmentedLagrangianOptions::InnerSolver::Lbfgs;  // the paper's inner loop, its NPrimal limit
        if (primal > 0) o.inner.maxIterations = primal;
        if (dual > 0) o.maxOuterIterations = dual;
        r = solveWithAugmentedLagrangian(problem, o);
    }
    PlanSummary s;
    s.solver = useIpopt ? "ipopt" : "al";
    s.intervals = c.settings.intervals;
    s.primal = primal;
    s.dual = dual;
    s.status = r.status;
    s.seconds = r.seconds;
    s.travelTime = problem.travelTime(r.z);
    s.energy = problem.cost(r.z);  // the paper's "Energy" column is the weighted cost
    s.objective = r.objective;
    s.apEq = r.equalityViolation;
    s.apIneq = r.inequalityViolation;
    s.outer = r.iterations;
    s.inner = r.innerIterations;
    const auto samples = problem.samples(r.z);
    for (const auto& smp : samples) s.maxForce = std::max(s.maxForce, smp.tau.cwiseAbs().maxCoeff());
    s.startForce = samples.front().tau.cwiseAbs().maxCoeff();
    return s;
}

InitialSolutionCheck checkInitialSolution(const PlanarPkmPlanningCase& c)
{
    const PlanarPkmTimeEnergyProblem problem(c.pkm, c.settings);
    const Eigen::VectorXd z = problem.initialPoint();
    InitialSolutionCheck r;
    r.travelTime = problem.travelTime(z);
    for (const auto& smp : problem.samples(z))
        for (int i = 0; i < 2; ++i) {
            r.maxForce[i] = std::max(r.maxForce[i], std::abs(smp.tau[i]));
            r.worstViolation = std::max({r.worstViolation, smp.tau[i] - c.pkm.forceMax[i], c.pkm.forceMin[i] - smp.tau[i]});
        }
    return r;
}

double passagePrecision(const PlanarPkmPlanningCase& c, const Eigen::VectorXd& z)
{
    const PlanarPkmTimeEnergyProblem problem(c.pkm, c.settings);
    double worst = 0.0;
    for (std::size_t j = 0; j < c.settings.passages.size(); ++j) {
        const int k = problem.passageSamples()[j];
        worst = std::max(worst, (z.segment<2>(problem.p(k)) - c.settings.passages[j].position).norm());
    }
    return worst;
}

}  // namespace variplan
