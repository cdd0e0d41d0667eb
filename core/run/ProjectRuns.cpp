#include "run/ProjectRuns.h"

#include "io/TextFormat.h"

#include <algorithm>
#include <stdexcept>

namespace variplan {

bool hasIkPath(const Project& project) { return project.active().ikScenario() != nullptr; }

ValidationReport validateIkInputs(const Project& project)
{
    ValidationReport r;
    project.active().validateIk(r);
    return r;
}

namespace {
/// The active robot's scenario with an IK path; throws when it has none.
const ArmScenario& ikScenarioOf(const Project& project)
{
    const ArmScenario* s = project.active().ikScenario();
    if (!s) throw std::invalid_argument(project.active().title() + " has no IK path to solve");
    return *s;
}

/// The case of the robot that made the run (the project's active one).
const RobotCase& caseOfRun(const Project& project, const PlanRun& run)
{
    if (run.robot != project.activeKind())
        throw std::invalid_argument("the plan is of " + project.robotCase(run.robot).title() + ", the project's robot is " +
                                    project.active().title());
    return project.active();
}
}  // namespace

IkRun runIk(const Project& project, const ProgressCallback& progress, const CancelToken* cancel)
{
    IkRun run;
    runIkInto(project, run, progress, cancel);
    return run;
}

void runIkInto(const Project& project, IkRun& run, const ProgressCallback& progress, const CancelToken* cancel)
{
    PathIkSolver trajectory;
    runIkInto(project, run, trajectory, progress, cancel);
}

void runIkInto(const Project& project, IkRun& run, PathIkSolver& trajectory, const ProgressCallback& progress,
               const CancelToken* cancel)
{
    solveIkPath(ikScenarioOf(project), run, trajectory, progress, cancel);
}

bool ikMatchesProject(const IkRun& ik, const Project& project, std::string* why) { return project.active().ikMatches(ik, why); }

std::shared_ptr<const TimeEnergyProblem> buildPlanningProblem(const Project& project, const PathIkResult* ik,
                                                              std::vector<std::size_t>* passagePathIndices)
{
    return project.active().planningProblem(ik, passagePathIndices);
}

PlanRun runPlan(const Project& project, PlannerKind solver, const IkRun* ik, const PlanProgressCallback& progress,
                const CancelToken* cancel, const Eigen::VectorXd* warmStart)
{
    PlanContext context;
    context.planner = &project.planner;
    context.solver = solver;
    context.ik = hasIkPath(project) ? ik : nullptr;
    // Every report is kept with the plan (its convergence, drawn again when the plan is shown again
    // or reopened), and passed on.
    std::vector<ConvergenceRecord> convergence;
    context.progress = [&](const PlanProgress& r) {
        convergence.push_back({static_cast<int>(r.solver), r.inner, r.objective, r.equalityViolation, r.inequalityViolation, r.coarseIntervals});
        if (progress) progress(r);
    };
    context.cancel = cancel;
    context.warmStart = warmStart;
    PlanRun run = project.active().plan(context);
    run.result.convergence = std::move(convergence);
    return run;
}

PlanRun restorePlan(const Project& project, PlannerKind solver, const PlanResult& saved, const IkRun* ik)
{
    PlanContext context;
    context.planner = &project.planner;
    context.solver = solver;
    context.ik = hasIkPath(project) ? ik : nullptr;
    context.saved = &saved;
    return project.active().plan(context);
}

PlanRun initialSolutionRun(const Project& project, const IkRun* ik)
{
    return project.active().initialSolution(hasIkPath(project) ? ik : nullptr);
}

std::string planCsvText(const Project& project, const PlanRun& run) { return caseOfRun(project, run).planCsv(run); }

std::string planSummaryText(const Project& project, const PlanRun& run, const IkRun* ik)
{
    const RobotCase& robot = caseOfRun(project, run);
    const PlanResult& r = run.result;
    const std::string solver = solverLabel(run);
    // A project named for itself (saved as "p1") says so above its robot's case.
    std::string out = (namesItself(project) ? "project       " + project.name + "\n" : std::string()) + robot.summaryCase(run, ik);
    const bool al = run.solver == PlannerKind::AugmentedLagrangian && !run.alongPath();
    const std::string iterations = std::to_string(r.iterations) +
                                   (al ? " outer, " + std::to_string(r.innerIterations) + " inner" : "") + " (" + r.method + ")";
    out += format("solver        %s: %s (%s)\n"
                  "travel time   %s s\n"
                  "cost          %s (weighted, not joules: %s)\n"
                  "work          %s J (actuator work, integral of |tau . actuator velocity| dt)\n"
                  "objective     %.9g\n"
                  "violation     equality %.2e, inequality %.2e\n",
                  solver.c_str(), toString(r.status).c_str(), r.message.c_str(), fixedOrExponent(run.travelTime, 6).c_str(),
                  fixedOrExponent(run.cost, 6).c_str(), robot.summaryCostTerms(run).c_str(), fixedOrExponent(run.work, 6).c_str(), r.objective, r.equalityViolation, r.inequalityViolation);
    out += robot.summaryForces(run);
    out += format("iterations    %s\nwall time     %.3f s\n", iterations.c_str(), r.seconds);
    return out;
}

std::string planStatusLine(const PlanRun& run)
{
    // A plan that did not succeed says why (the solver's message: "non-finite force Hessian at stage 3 ...").
    return format("%s %s: T = %.4f s, work %s J, cost %.5g, violation %.1e, %.2f s%s%s", solverDisplayName(run).c_str(),
                  toString(run.result.status).c_str(), run.travelTime, fixedOrExponent(run.work, 3).c_str(), run.cost,
                  std::max(run.result.equalityViolation, run.result.inequalityViolation), run.result.seconds,
                  run.warmStarted ? format(" (warm start, %d inner iterations)", run.result.innerIterations).c_str() : "",
                  run.succeeded() ? "" : (" -- " + run.result.message).c_str());
}

std::string ikStatusLine(const IkRun& run)
{
    const PathIkResult& r = run.result;
    // Solved: on the path (converged or at the iteration cap); a point out of reach is not, its
    // configuration is only the closest found ("1000/1000 solved, 1000 unreachable" said both).
    // A point stopped at the cap far above the tolerance is said to be off the path ("1000/1000
    // solved, worst error 0.4 m" hid 412 such points).
    const std::size_t unreachable = r.count(IkStatus::Unreachable), off = r.countOffThePath();
    return format("IK %s: %zu/%zu solved, %zu unreachable%s, worst error %.2e m, %d threads, %.2f ms%s", run.solverName.c_str(),
                  r.solvedCount() - unreachable, r.size(), unreachable,
                  off ? format(", %zu off the path (error over 100x the tolerance)", off).c_str() : "", r.worstError(), r.threads, r.wallSeconds * 1e3,
                  r.cancelled ? " (cancelled: partial)" : r.budgetExhausted ? " (iteration budget spent: partial)" : "");
}

}  // namespace variplan
