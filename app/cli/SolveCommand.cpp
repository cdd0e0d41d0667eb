#include "cli/SolveCommand.h"

#include "cli/CliError.h"
#include "cli/ProjectLoading.h"
#include "cli/ExitStatus.h"
#include "cli/ResultFile.h"
#include "cli/OptionValues.h"
#include "cli/TextTable.h"
#include "dynamics/TimedJointTrajectory.h"
#include "io/JointCsv.h"
#include "project/Project.h"
#include "io/ArmScenario.h"
#include "io/TextFormat.h"
#include "robots/RobotRegistry.h"

#include <QCommandLineParser>
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <numbers>

namespace variplan::cli {

namespace {

template <class F>
auto flag(const char* name, F&& f)
{
    try {
        return f();
    } catch (const std::invalid_argument& e) {
        throw CliError(std::string("--") + name + ": " + e.what());
    }
}

}  // namespace

std::optional<SolveRequest> parseSolveRequest(const QStringList& arguments)
{
    QCommandLineParser p;
    p.setApplicationDescription(QString::fromStdString(std::string(
        "Solve the inverse kinematics of every point of a scenario's path and write a joints CSV.\n"
        "SCENARIO is a project or scenario JSON file or a built-in name (seed000-square, seed000-lozenge, seed000-circle)." ) + "\n" + kExitStatusHelp));
    p.addHelpOption();
    p.addPositionalArgument("solve", "The command.");
    p.addPositionalArgument("SCENARIO", "ArmScenario file or built-in name.");
    p.addOptions({
        {"method", "IK solver: adaptive-gain (the paper's steepest descent with an adaptive gain K; seed: its former name)\nor newton (damped Gauss-Newton).", "adaptive-gain|newton"},
        {"threads", "Worker threads (0 = one per core).", "N"},
        {"out", "Joints CSV to write (default: SCENARIO-joints.csv in the current folder; - for stdout).", "FILE"},
        {"scheme", "Work sharing: chunked (deterministic) or seed-dynamic (the paper's own).", "chunked|seed-dynamic"},
        {"warm-start", "Start each point from the previous point's solution or the initial configuration.",
         "auto|previous|initial"},
        {"chunk-size", "Points per chunk of the chunked scheme.", "N"},
        {"k0-mm", "Seed solver: initial gain K0 in the paper's millimetre units (e.g. 1e-5).", "K"},
        {"decrement", "Seed solver: K decrement factor (e.g. 3.5).", "F"},
        {"max-error", "Seed solver: maximum error in metres.", "M"},
        {"tolerance", "Newton solver: positional tolerance in metres.", "M"},
        {"criterion", "Secondary criterion g (seed 000 eq. 4): in the null space (newton), or inside the steepest\n"
                      "descent's functional E + lambda g (seed, eq. 3).",
         "none|joint-centre|manipulability|potential-energy"},
        {"lambda", "Weight lambda of the secondary criterion (of the method chosen).", "W"},
        {"no-worker-column", "Leave the worker column out of the CSV (it is the only one that depends on timing)."},
        {"save-scenario", "Also save the effective scenario (after the flags) as JSON.", "FILE"},
        {"duration", "Time the path uniformly over this many seconds and add t, joint torques, power and energy\n"
                     "columns (inverse dynamics of the arm's uniform links and payload).", "S"},
    });
    if (parseOrShowHelp(p, arguments)) return std::nullopt;
    const QStringList pos = p.positionalArguments();
    if (pos.size() != 2) throw CliError("solve: expected exactly one SCENARIO (see variplan-cli solve --help)");

    const std::string name = pos[1].toStdString();
    SolveRequest request;
    ArmScenario& s = request.scenario;
    if (isProjectFile(name)) {
        // The project's robot with an IK path: the active one, or the one beside it that has one.
        // The robot with an IK path is the one solved (the active one, or the one beside it): it is
        // checked (a link of -1 m beside an active hexapod was solved unwarned), the others warned of
        // (a broken hexapod beside it stops no IK of the arm).
        const Project project = readProject(name);
        const RobotCase* solved = project.active().ikScenario() ? &project.active() : nullptr;
        for (const auto& c : project.cases())
            if (!solved && c->ikScenario()) solved = c.get();
        if (!solved) throw CliError("solve: " + name + " holds no robot with an IK path");
        ValidationReport issues;
        solved->validateIk(issues);
        if (!issues.ok()) throw ScenarioError(name + ": " + issues.text());
        // Its planning is not run here: each of its problems is warned of, as the other robots' are.
        ValidationReport all;
        solved->validate(all);
        for (const FieldIssue& i : all.issues()) {
            const bool ofIk = std::any_of(issues.issues().begin(), issues.issues().end(),
                                          [&](const FieldIssue& k) { return k.key == i.key && k.message == i.message; });
            if (!ofIk) std::fprintf(stderr, "variplan-cli: warning: %s: not used by solve: %s\n", name.c_str(), i.message.c_str());
        }
        warnOfOtherRobots(project, name, solved->kind());
        const ArmScenario* ik = solved->ikScenario();
        s = *ik;
        if (namesItself(project)) request.project = project.name;
    } else {
        // Another robot's built-in is said to be one ("no built-in of that name" read as a typo).
        for (const RegisteredRobot& r : registeredRobots()) {
            bool its = false;
            for (const std::string& n : r.builtInNames()) its |= n == name;
            for (const auto& [alias, n] : r.builtInAliases()) its |= alias == name;
            const auto robot = its ? r.makeDefault() : nullptr;
            if (robot && !robot->ikScenario()) {
                std::string arms;
                for (const std::string& n : armScenarioNames()) arms += (arms.empty() ? "" : ", ") + n;
                throw ScenarioError("solve: '" + name + "' is a built-in of " + robot->title() + ", which has no IK path: solve runs the serial arm's IK (" +
                                    arms + "); variplan-cli plan " + name + " plans it");
            }
        }
        s = loadArmScenario(name);
    }
    if (p.isSet("method")) s.method = flag("method", [&] { return ikMethodFromString(p.value("method").toStdString()); });
    if (p.isSet("threads")) s.trajectory.threads = integerOption(p, "threads", 0, 1024, 0);
    if (p.isSet("scheme"))
        s.trajectory.scheme = flag("scheme", [&] { return trajectorySchemeFromString(p.value("scheme").toStdString()); });
    if (p.isSet("warm-start")) {
        const std::string w = p.value("warm-start").toStdString();
        s.warmStartAuto = w == "auto";
        if (!s.warmStartAuto) s.trajectory.warmStart = flag("warm-start", [&] { return warmStartFromString(w); });
    }
    if (p.isSet("chunk-size")) s.trajectory.chunkSize = integerOption(p, "chunk-size", 1, 100000000, 50);
    if (p.isSet("k0-mm")) s.adaptiveGain.initialGain = gainFromMillimetreUnits(numberOption(p, "k0-mm"), s.adaptiveGain.objective);
    if (p.isSet("decrement")) s.adaptiveGain.decrementFactor = numberOption(p, "decrement");
    if (p.isSet("max-error")) s.adaptiveGain.maxError = numberOption(p, "max-error");
    if (p.isSet("tolerance")) s.newton.tolerance = numberOption(p, "tolerance");
    // The criterion and its weight go to the method that will run.
    const bool seedMethod = s.method == IkMethod::AdaptiveGain;
    if (p.isSet("criterion")) {
        const SecondaryCriterion c = flag("criterion", [&] { return secondaryCriterionFromString(p.value("criterion").toStdString()); });
        (seedMethod ? s.adaptiveGain.criterion : s.newton.criterion) = c;
    }
    if (p.isSet("lambda")) (seedMethod ? s.adaptiveGain.criterionWeight : s.newton.criterionWeight) = numberOption(p, "lambda");
    flag(seedMethod ? "k0-mm/decrement/max-error/lambda" : "k0-mm/decrement/max-error", [&] { s.adaptiveGain.validate(); return 0; });
    flag("tolerance/criterion/lambda", [&] { s.newton.validate(); return 0; });
    request.out = p.isSet("out") ? p.value("out").toStdString() : (request.project.empty() ? s.name : request.project) + "-joints.csv";
    request.workerColumn = !p.isSet("no-worker-column");
    if (p.isSet("duration")) {
        request.duration = numberOption(p, "duration");
        if (!(*request.duration > 0)) throw CliError("--duration: must be > 0 s");
    }
    if (p.isSet("save-scenario")) request.saveScenario = p.value("save-scenario").toStdString();
    return request;
}

int executeSolve(const SolveRequest& request)
{
    const ArmScenario& s = request.scenario;
    const Path path = s.buildPath();
    const auto solver = s.makeSolver();
    const PathIkOptions options = s.resolvedTrajectory();
    PathIkSolver trajectory;
    installInterruptHandler();
    const PathIkResult r = trajectory.solve(s.arm, path, *solver, options, {}, &interruptToken());
    const std::size_t unconverged = r.size() - r.count(IkStatus::Converged);
    const RunOutcome outcome = r.cancelled ? RunOutcome::Cancelled : unconverged > 0 ? RunOutcome::Failed : RunOutcome::Succeeded;

    const std::string& out = request.out;
    JointCsvOptions csv;
    csv.workerColumn = request.workerColumn;
    TimedDynamics timed;
    if (request.duration && outcome == RunOutcome::Succeeded) {
        if (r.solvedCount() != r.size() || r.size() < 2)
            throw CliError("--duration: every point must be solved to time the path");
        csv.dt = *request.duration / static_cast<double>(r.size() - 1);
        timed = timedJointDynamics(s.arm, r.joints, csv.dt);
        csv.dynamics = &timed;
    }
    const std::string written = writeResult(out, jointCsvText(path, r, csv), outcome);
    if (!request.saveScenario.empty()) saveArmScenarioFile(s, request.saveScenario);

    std::ptrdiff_t stepAt = -1;
    const double step = r.largestJointStep(&stepAt);
    std::FILE* summary = out == "-" ? stderr : stdout;
    if (!request.project.empty()) std::fprintf(summary, "project       %s\n", request.project.c_str());
    std::fprintf(summary,
                 "scenario      %s (%s solver, %s warm start, %s scheme, %d threads)\n"
                 "points        %zu: %zu converged, %zu max-iterations, %zu unreachable\n"
                 "worst error   %.3e m\n"
                 "largest step  %.6f rad (%.3f deg) between points %td and %td\n"
                 "iterations    %lld (%.1f per point)\n"
                 "wall time     %.6f s (%.3f us per point)\n"
                 "result        %s\n"
                 "output        %s\n",
                 s.name.c_str(), solver->name().c_str(), toString(options.warmStart).c_str(),
                 toString(options.scheme).c_str(), r.threads, r.size(), r.count(IkStatus::Converged),
                 r.count(IkStatus::MaxIterations), r.count(IkStatus::Unreachable), r.worstError(), step,
                 step * 180.0 / std::numbers::pi, stepAt - 1, stepAt, r.totalIterations(),
                 r.size() ? static_cast<double>(r.totalIterations()) / static_cast<double>(r.size()) : 0.0,
                 r.wallSeconds, r.size() ? r.wallSeconds * 1e6 / static_cast<double>(r.size()) : 0.0,
                 outcome == RunOutcome::Succeeded ? "every point converged"
                 : outcome == RunOutcome::Cancelled
                     ? format("CANCELLED after %zu of %zu points", r.solvedCount(), r.size()).c_str()
                 : r.budgetExhausted
                     ? format("FAILED: the iteration budget (%lld, trajectory.iteration_budget_per_point %d x %zu points) was spent after "
                              "%zu points; the rest are not solved (--out left as it was)",
                              r.iterationBudget, options.iterationBudgetPerPoint, r.size(), r.solvedCount()).c_str()
                     : format("FAILED: %zu of %zu points did not converge (--out left as it was)", unconverged, r.size()).c_str(),
                 written.c_str());
    if (csv.dynamics)
        std::fprintf(summary, "dynamics      timed over %.3f s: peak |tau| %.3f N m, actuator work %.3f J\n",
                     csv.dt * static_cast<double>(r.size() - 1), timed.torque.cwiseAbs().maxCoeff(), timed.energy[timed.energy.size() - 1]);
    return outcome == RunOutcome::Succeeded ? kSuccess : outcome == RunOutcome::Cancelled ? kCancelled : kSolveFailed;
}

int runSolve(const QStringList& arguments)
{
    const std::optional<SolveRequest> request = parseSolveRequest(arguments);
    return request ? executeSolve(*request) : kSuccess;
}

}  // namespace variplan::cli
