#include "robots/TimeEnergyPlanning.h"

#include "planning/AugmentedLagrangian.h"
#include "planning/Continuation.h"
#include "planning/InjectedFault.h"
#include "planning/InteriorPointSolver.h"
#include "planning/IpoptSolver.h"

#include <algorithm>

namespace variplan {

std::shared_ptr<const TimeEnergyProblem> asPlanned(std::shared_ptr<const TimeEnergyProblem> problem)
{
    // The error path's test hook (InjectedFault.h): off unless the environment names a stage.
    if (const std::optional<int> stage = injectedNanHessianStage()) return withNanHessianAtStage(*problem, *stage);
    return problem;
}

void summariseSamples(PlanRun& run)
{
    run.cost = run.samples.back().cost;
    run.work = run.samples.back().work;
    for (const PlannedSample& s : run.samples) run.peakForce = std::max(run.peakForce, s.tau.cwiseAbs().maxCoeff());
}

namespace {
/// The run's samples and what the summary reports of them, for run.result.z (solved or not).
void describeTrajectory(PlanRun& run)
{
    const TimeEnergyProblem& problem = *run.problem;
    run.samples = problem.samples(run.result.z);
    run.travelTime = problem.travelTime(run.result.z);
    summariseSamples(run);
}

/// Largest violation of the equality rows and of the inequality rows and variable bounds at z.
void violations(const NlpProblem& problem, const Eigen::VectorXd& z, double& equality, double& inequality)
{
    Eigen::VectorXd g, gl, gu, xl, xu;
    problem.constraints(z, g);
    problem.constraintBounds(gl, gu);
    problem.variableBounds(xl, xu);
    equality = inequality = 0.0;
    for (Eigen::Index i = 0; i < g.size(); ++i) {
        const double v = std::max({0.0, gl[i] - g[i], g[i] - gu[i]});
        (gl[i] == gu[i] ? equality : inequality) = std::max(gl[i] == gu[i] ? equality : inequality, v);
    }
    for (Eigen::Index i = 0; i < z.size(); ++i) inequality = std::max({inequality, xl[i] - z[i], z[i] - xu[i]});
}

/// The context's warm start when it fits the problem (the same N), marking the run; else empty (a cold start).
Eigen::VectorXd warmStartFor(const PlanContext& context, const NlpProblem& problem, PlanRun& run)
{
    if (!context.warmStart || context.warmStart->size() != problem.variableCount()) return {};
    run.warmStarted = true;
    return *context.warmStart;
}
}  // namespace

PlanRun planTimeEnergy(const std::string& robot, std::shared_ptr<const TimeEnergyProblem> planned, const PlanContext& context)
{
    PlanRun run;
    run.robot = robot;
    run.solver = context.solver;
    run.problem = std::move(planned);
    const TimeEnergyProblem& problem = *run.problem;
    const PlannerSettings& planner = *context.planner;
    if (context.saved) {
        if (context.saved->z.size() != problem.variableCount())
            throw std::invalid_argument("the saved plan has " + std::to_string(context.saved->z.size()) + " variables, the problem " +
                                        std::to_string(problem.variableCount()) + " (not a plan of these intervals)");
        run.result = *context.saved;
    } else if (context.solver == PlannerKind::Ipopt) {
        IpoptOptions o = planner.ipopt;
        o.progress = context.progress;
        o.cancel = context.cancel;
        run.result = solveWithIpopt(problem, o);
    } else if (context.solver == PlannerKind::InteriorPoint) {
        InteriorPointOptions o = planner.interiorPoint;
        o.progress = context.progress;
        o.cancel = context.cancel;
        o.start = warmStartFor(context, problem, run);
        run.result = solveWithInteriorPoint(problem, o);
    } else {
        AugmentedLagrangianOptions o = planner.al;
        o.describe = [&problem](const Eigen::VectorXd& z, OuterIterationRecord& rec) {
            rec.travelTime = problem.travelTime(z);
            rec.cost = problem.cost(z);
            rec.work = problem.work(z);
        };
        o.progress = context.progress;
        o.cancel = context.cancel;
        o.start = warmStartFor(context, problem, run);
        run.result = solveTimeEnergy(problem, o);
    }
    describeTrajectory(run);
    return run;
}

PlanRun initialSolutionPlan(const std::string& robot, std::shared_ptr<const TimeEnergyProblem> planned)
{
    PlanRun run;
    run.robot = robot;
    run.problem = std::move(planned);
    const TimeEnergyProblem& problem = *run.problem;
    run.result.z = problem.initialPoint();
    run.result.objective = problem.objective(run.result.z);
    violations(problem, run.result.z, run.result.equalityViolation, run.result.inequalityViolation);
    run.result.method = "kinematic initial solution (trapezoidal profile, seed 001 Fig. 7): not optimised";
    run.result.message = run.result.method;
    describeTrajectory(run);
    return run;
}

std::vector<FlagSpec> parallelMachineFlags()
{
    return {
        // The defaults are the scenario's (the help named seed 001's PKM's for every machine).
        {"u", "Weight U on the actuator forces or torques (times identity; default: the scenario's, 1e-4 on\n"
              "seed 001's PKM, 1 on five-bar-pick, 1e-6 on hexapod-lift-and-turn).", "W"},
        {"q", "Weight Q on the velocity (times identity; default: the scenario's, 1 on seed 001's PKM and the\n"
              "hexapod, 0.1 on five-bar-pick).", "W"},
        {"iota", "Weight on time (default: the scenario's, 1 on the built-ins).", "W"},
        {"delta", "Weight on singularity avoidance (default 0: none).", "W"},
        {"delta-form", "How delta enters: integrated (delta h_k varpi inside the time integral, the paper's eq. 83-84; default)\n"
                       "or per-sample (delta varpi once per sample).", "integrated|per-sample"},
        {"ee-mass", "End-effector (PKM, five-bar) or platform (hexapod) mass in kg (default: the scenario's, 20 on\n"
                    "seed 001's PKM and the hexapod, 0.5 on five-bar-pick).", "KG"},
    };
}

void applyTimeEnergyWeightFlags(TimeEnergyWeights& w, const FlagValues& set)
{
    if (flagSet(set, "u")) w.U = flagNumber(set, "u") * Eigen::MatrixXd::Identity(w.U.rows(), w.U.cols());
    if (flagSet(set, "q")) w.Q = flagNumber(set, "q") * Eigen::MatrixXd::Identity(w.Q.rows(), w.Q.cols());
    if (flagSet(set, "iota")) w.iota = flagNumber(set, "iota");
    if (flagSet(set, "delta")) w.delta = flagNumber(set, "delta");
    if (flagSet(set, "delta-form")) try {
        w.deltaForm = singularityFormFromString(set.at("delta-form"));
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string("--delta-form: ") + e.what());
    }
}

std::vector<ProjectOption> parallelMachineOptions(const std::string& section)
{
    return {{section + ".robot.actuator.enabled", booleanOption(), {}, true},
            {section + ".robot.friction.enabled", booleanOption(), {}, true},
            {section + ".planning.weights.delta_form", optionNames({"integrated", "per-sample"}),
             {{section + ".planning.weights.delta", QJsonValue(0.01)}}}};
}

std::vector<OptionExemption> parallelMachineExemptions(const std::string& section)
{
    return {{section + ".format", "the section's kind"},
            {section + ".name", "free text"},
            {section + ".robot.type", "fixed per section"},
            {section + ".robot.name", "free text"}};
}

}  // namespace variplan
