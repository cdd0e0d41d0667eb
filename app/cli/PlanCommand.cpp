#include "cli/PlanCommand.h"

#include "cli/RobotFlags.h"
#include "cli/CliError.h"
#include "cli/ProjectLoading.h"
#include "cli/ExitStatus.h"
#include "cli/ResultFile.h"
#include "cli/OptionValues.h"
#include "cli/TextTable.h"
#include "io/FileIo.h"
#include "io/PlanarPkmScenario.h"
#include "io/TextFormat.h"
#include "project/Project.h"
#include "run/ProjectRuns.h"

#include <QCommandLineParser>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace variplan::cli {

namespace {

/// The AL's convergence history, one row per outer iteration (Khoukhi et al. 2005, Table 2's columns).
void printHistory(std::FILE* to, const PlanResult& r)
{
    TextTable t({"outer", "inner", "objective", "T [s]", "cost", "work [J]", "APEq", "APIneq", "rho", "cpu [s]"});
    for (const OuterIterationRecord& h : r.history)
        t.addRow({std::to_string(h.outer), std::to_string(h.inner), format("%.9g", h.objective), fixedOrExponent(h.travelTime, 6),
                  fixedOrExponent(h.cost, 6), fixedOrExponent(h.work, 4), format("%.2e", h.equalityViolation),
                  format("%.2e", h.inequalityViolation), format("%.0e", h.penalty), format("%.3f", h.cpuSeconds)});
    std::fprintf(to, "%s", t.render().c_str());
}

/// The command's own flags (the planner's and the output's); every other flag is a robot's.
constexpr std::initializer_list<const char*> kPlanFlags = {"solver", "inner", "continuation", "preconditioner", "intervals",
                                                           "out", "history", "initial"};

/// The command-line flags applied to the project's fields.
void applyFlags(const QCommandLineParser& p, Project& project)
{
    applyRobotFlags(p, project, kPlanFlags);
    RobotCase& robot = project.active();
    robot.setIntervals(integerOption(p, "intervals", 2, 100000, robot.intervals()));
    try {
        if (p.isSet("solver")) project.planner.solver = plannerKindFromString(p.value("solver").toStdString());
    } catch (const std::invalid_argument& e) {
        throw CliError(std::string("--solver: ") + e.what());
    }
    try {
        if (p.isSet("inner")) project.planner.al.innerSolver = innerSolverFromString(p.value("inner").toStdString());
    } catch (const std::invalid_argument& e) {
        throw CliError(std::string("--inner: ") + e.what());
    }
    if (p.isSet("continuation")) {
        bool ok = false;
        const int n = p.value("continuation").toInt(&ok);
        if (!ok || n < 0) throw CliError("--continuation: expected a whole number >= 0 (0 = off), got '" + p.value("continuation").toStdString() + "'");
        project.planner.al.continuationIntervals = n;
    }
    try {
        if (p.isSet("preconditioner"))
            project.planner.al.preconditioner = preconditionerFromString(p.value("preconditioner").toStdString());
    } catch (const std::invalid_argument& e) {
        throw CliError(std::string("--preconditioner: ") + e.what());
    }
    // The AL's flags with a planner that does not use them are said to do nothing (--continuation 5
    // with the default interior point was taken without a word).
    const bool al = project.planner.solver == PlannerKind::AugmentedLagrangian;
    const auto inner = project.planner.al.innerSolver;
    const auto unused = [&](const char* flag, bool used, const char* appliesTo) {
        if (p.isSet(flag) && !used)
            std::fprintf(stderr, "variplan-cli: warning: --%s applies to %s; not used by this plan (%s)\n", flag, appliesTo,
                         al ? ("--inner " + toString(inner)).c_str() : ("--solver " + toString(project.planner.solver)).c_str());
    };
    unused("inner", al, "--solver al");
    unused("history", al, "--solver al (the AL's outer iterations)");  // it printed an empty table
    unused("continuation", al && inner != AugmentedLagrangianOptions::InnerSolver::InteriorPoint, "--solver al with --inner ddp or lbfgs");
    unused("preconditioner", al && inner == AugmentedLagrangianOptions::InnerSolver::Lbfgs, "--solver al with --inner lbfgs");
}

}  // namespace


std::optional<PlanRequest> parsePlanRequest(const QStringList& arguments)
{
    QCommandLineParser p;
    p.setApplicationDescription(QString::fromStdString(std::string(
        "Minimum time-energy trajectory (seed 001): of a parallel machine (the planar PKM, the Gough-Stewart\n"
        "platform, the planar five-bar) in its own coordinates, or of a serial arm in joint space along the IK path\n"
        "of its scenario (start, target and --passages configurations from the IK), or timed along that path.\n"
        "SCENARIO: a variplan-project file (its robot, settings and planner; flags override them), or one robot's\n"
        "built-in or file (all: variplan-cli export-scenario):\n") + robotScenarioHelp() +
        "Cost: sum h (tau^T U tau + iota + delta varpi) + integral of v^T Q v dt (varpi: a parallel machine's singularity cost).\n" +
        kExitStatusHelp));
    p.addHelpOption();
    p.addPositionalArgument("plan", "The command.");
    p.addPositionalArgument("SCENARIO", "Built-in planning scenario or file.");
    p.addOptions({
        {"solver", "interior-point (VariPlan's primal-dual interior point, the default: reliable on every ensemble\n"
                   "measured and the fastest on most rows, docs/benchmarks.md), al (VariPlan's augmented Lagrangian,\n"
                   "seed 001's method) or ipopt (the reference). A project file brings its own.", "interior-point|al|ipopt"},
        {"inner", "AL's inner loop: ipm (the interior point on the merit over all the variables, default: no\n"
                  "lottery over the ensembles), ddp (stagewise Newton on the controls) or lbfgs (the paper's L-BFGS).", "ipm|ddp|lbfgs"},
        {"continuation", "AL with --inner ddp or lbfgs: solve first on about N/3, N/9, ... intervals down to this many and warm-start each finer level (default 10; 0 = off, one cold solve as in the paper).", "N"},
        {"intervals", "Number of sampling intervals N (default 30).", "N"},
        {"out", "Trajectory CSV (default SCENARIO-plan.csv; - for stdout).", "FILE"},
        {"preconditioner", "With --inner lbfgs: L-BFGS's initial inverse Hessian, newton (default), diagonal or none.",
         "newton|diagonal|none"},
        {"history", "Print the AL's convergence history (one row per outer iteration)."},
        {"initial", "Write the kinematic initial solution (the trapezoidal profile of Fig. 7) as the plan CSV instead of\n"
                    "optimising: the starting point, to plot beside the optimum."},
    });
    // The robots' own flags (RobotCase::flags): each applies to the robots that declare it.
    p.addOptions(robotFlagOptions(kPlanFlags));
    if (parseOrShowHelp(p, arguments)) return std::nullopt;
    const QStringList pos = p.positionalArguments();
    if (pos.size() != 2) throw CliError("plan: expected exactly one SCENARIO (a built-in of variplan-cli scenarios, or a file)");
    const std::string name = pos[1].toStdString();
    // A project file, an arm scenario or a planning scenario: all become one project (a project
    // file brings its planner choice; the others plan with the default planner unless --solver says otherwise).
    PlanRequest request;
    Project& project = request.project;
    project = loadProjectToRun(name);  // ScenarioError: exit 2 naming the file and field
    applyFlags(p, project);
    const ValidationReport issues = validateProject(project);
    if (!issues.ok()) throw CliError("plan: " + issues.text());
    request.initial = p.isSet("initial");
    request.history = p.isSet("history");
    request.out = p.isSet("out") ? p.value("out").toStdString() : (namesItself(project) ? project.name : activeCaseName(project)) + (request.initial ? "-initial.csv" : "-plan.csv");
    return request;
}

int executePlan(const PlanRequest& request)
{
    const Project& project = request.project;
    const std::string& out = request.out;
    const bool arm = hasIkPath(project);  // planned along an IK path, solved first
    installInterruptHandler();
    const CancelToken& cancel = interruptToken();
    IkRun ik;
    if (arm) {
        ik = runIk(project, {}, &cancel);
        if (ik.result.cancelled) {
            std::fprintf(stderr, "variplan-cli: plan: cancelled while solving the IK path (%zu of %zu points); nothing written\n",
                         ik.result.solvedCount(), ik.result.size());
            return kCancelled;
        }
    }
    if (request.initial) {
        if (request.history) std::fprintf(stderr, "variplan-cli: warning: --history applies to a plan by --solver al; not used by --initial (no solve)\n");
        const PlanRun init = [&] {
            try {
                return initialSolutionRun(project, arm ? &ik : nullptr);
            } catch (const std::invalid_argument& e) {
                throw CliError(std::string("plan: ") + e.what());
            }
        }();
        const std::string written = writeResult(out, planCsvText(project, init), RunOutcome::Succeeded);
        std::FILE* summary = out == "-" ? stderr : stdout;
        std::fprintf(summary,
                     "initial       %s\n"
                     "travel time   %s s\n"
                     "cost          %s (weighted)\n"
                     "work          %s J\n"
                     "objective     %.9g\n"
                     "violation     equality %.2e, inequality %.2e (force limits and rows at the profile's samples)\n"
                     "peak force    %s\n"
                     "output        %s\n",
                     init.result.method.c_str(), fixedOrExponent(init.travelTime, 6).c_str(), fixedOrExponent(init.cost, 6).c_str(),
                     fixedOrExponent(init.work, 6).c_str(), init.result.objective,
                     init.result.equalityViolation, init.result.inequalityViolation, fixedOrExponent(init.peakForce, 3).c_str(), written.c_str());
        return kSuccess;
    }
    const PlanRun run = [&] {
        try {
            return runPlan(project, project.planner.solver, arm ? &ik : nullptr, {}, &cancel);
        } catch (const std::invalid_argument& e) {
            throw CliError(std::string("plan: ") + e.what());
        }
    }();
    const RunOutcome outcome = run.result.status == PlanStatus::Cancelled ? RunOutcome::Cancelled
                               : run.succeeded()                          ? RunOutcome::Succeeded
                                                                          : RunOutcome::Failed;
    const std::string written = writeResult(out, planCsvText(project, run), outcome);

    std::FILE* summary = out == "-" ? stderr : stdout;
    std::fprintf(summary, "%soutput        %s%s\n", planSummaryText(project, run, arm ? &ik : nullptr).c_str(), written.c_str(),
                 outcome == RunOutcome::Succeeded || out == "-" ? "" : " (the plan did not succeed: --out left as it was)");
    if (request.history && !run.result.history.empty()) printHistory(summary, run.result);  // (the AL's only: the others warned)
    return outcome == RunOutcome::Succeeded ? kSuccess : outcome == RunOutcome::Cancelled ? kCancelled : kSolveFailed;
}

int runPlan(const QStringList& arguments)
{
    const std::optional<PlanRequest> request = parsePlanRequest(arguments);
    return request ? executePlan(*request) : kSuccess;
}

}  // namespace variplan::cli
