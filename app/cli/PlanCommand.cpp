#include "cli/PlanCommand.h"

#include "cli/CliError.h"
#include "cli/OptionValues.h"
#include "cli/TextTable.h"
#include "io/PlanCsv.h"
#include "io/PlanningScenario.h"
#include "io/Scenario.h"
#include "planning/ArmPlanningCase.h"
#include "planning/AugmentedLagrangian.h"
#include "planning/IpoptSolver.h"
#include "planning/Seed001Scenarios.h"

#include <QCommandLineParser>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace variplan::cli {

namespace {

PlanResult solveWith(const std::string& solver, const TimeEnergyProblem& problem,
                     AugmentedLagrangianOptions::Preconditioner preconditioner)
{
    if (solver == "ipopt") return solveWithIpopt(problem);
    AugmentedLagrangianOptions o;
    o.preconditioner = preconditioner;
    o.describe = [&](const Eigen::VectorXd& z, OuterIterationRecord& rec) {
        rec.travelTime = problem.travelTime(z);
        rec.energy = problem.energy(z);
    };
    return solveWithAugmentedLagrangian(problem, o);
}

/// The AL's convergence history, one row per outer iteration (seed 001 Table 2's columns).
void printHistory(std::FILE* to, const PlanResult& r)
{
    TextTable t({"outer", "inner", "objective", "T [s]", "energy", "APEq", "APIneq", "rho", "cpu [s]"});
    for (const OuterIterationRecord& h : r.history)
        t.addRow({std::to_string(h.outer), std::to_string(h.inner), format("%.9g", h.objective), format("%.6f", h.travelTime),
                  format("%.6f", h.energy), format("%.2e", h.equalityViolation), format("%.2e", h.inequalityViolation),
                  format("%.0e", h.penalty), format("%.3f", h.cpuSeconds)});
    std::fprintf(to, "%s", t.render().c_str());
}

std::string iterationText(const std::string& solver, const PlanResult& r)
{
    return std::to_string(r.iterations) +
           (solver == "al" ? " outer, " + std::to_string(r.innerIterations) + " inner (L-BFGS)" : " (Ipopt)");
}

/// The serial arm in joint space along the IK path of its scenario.
int planArm(const QCommandLineParser& p, const std::string& name, const std::string& solver,
            AugmentedLagrangianOptions::Preconditioner preconditioner)
{
    for (const char* pkmOnly : {"delta", "ee-mass"})
        if (p.isSet(pkmOnly)) throw CliError(std::string("--") + pkmOnly + ": applies to the PKM only, not to a serial-arm scenario");
    const Scenario s = loadScenario(name);
    const Path path = s.buildPath();
    const auto ikSolver = s.makeSolver();
    TrajectorySolver trajectory;
    const TrajectoryResult ik = trajectory.solve(s.arm, path, *ikSolver, s.resolvedTrajectory());
    ArmPlanningOptions o;
    o.intervals = integerOption(p, "intervals", 2, 100000, o.intervals);
    o.passages = integerOption(p, "passages", 0, 100000, o.passages);
    if (p.isSet("passage-tolerance")) o.passageTolerance = numberOption(p, "passage-tolerance");
    if (p.isSet("torque-limit")) o.torqueLimit = numberOption(p, "torque-limit");
    if (p.isSet("u")) o.u = numberOption(p, "u");
    if (p.isSet("q")) o.q = numberOption(p, "q");
    if (p.isSet("iota")) o.iota = numberOption(p, "iota");
    const ArmPlanningCase c = [&] {
        try {
            return armPlanningAlongIkPath(s.arm, ik, o);
        } catch (const std::invalid_argument& e) {
            throw CliError(std::string("plan: ") + e.what());
        }
    }();
    const TimeEnergyProblem problem(c.robot, c.settings);
    const PlanResult r = solveWith(solver, problem, preconditioner);
    const std::string out = p.isSet("out") ? p.value("out").toStdString() : s.name + "-plan.csv";
    if (out == "-") std::cout << jointPlanCsvText(problem, s.arm, r.z);
    else writeJointPlanCsv(out, problem, s.arm, r.z);

    const auto samples = problem.samples(r.z);
    double peak = 0.0;
    for (const PlannedSample& smp : samples) peak = std::max(peak, smp.tau.cwiseAbs().maxCoeff());
    std::FILE* summary = out == "-" ? stderr : stdout;
    std::fprintf(summary,
                 "scenario      %s: %d-joint arm in joint space along its IK path (%zu points, %zu solved), N = %d,\n"
                 "              %d passage configurations (tolerance %g rad), |tau| <= %g N m, weights U = %g I, Q = %g I, iota = %g\n"
                 "solver        %s: %s (%s)\n"
                 "travel time   %.6f s\n"
                 "energy        %.6f (sum h tau^T U tau + integral of qd^T Q qd dt)\n"
                 "objective     %.9g\n"
                 "violation     equality %.2e, inequality %.2e\n"
                 "peak torque   %.3f N m\n"
                 "path offset   %.4f m (largest distance of the end effector at a sample from the path)\n"
                 "iterations    %s\n"
                 "wall time     %.3f s\n"
                 "output        %s\n",
                 s.name.c_str(), s.arm.dof(), ik.size(), ik.solvedCount(), o.intervals, o.passages, o.passageTolerance,
                 o.torqueLimit, o.u, o.q, o.iota, solver.c_str(), toString(r.status).c_str(), r.message.c_str(),
                 problem.travelTime(r.z), problem.energy(r.z), r.objective, r.equalityViolation, r.inequalityViolation,
                 peak, pathDeviation(s.arm, path, samples), iterationText(solver, r).c_str(), r.seconds,
                 out == "-" ? "stdout" : out.c_str());
    if (p.isSet("history")) printHistory(summary, r);
    return (r.status == PlanStatus::Optimal || r.status == PlanStatus::Acceptable) ? 0 : 1;
}

}  // namespace


int runPlan(const QStringList& arguments)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        "Minimum time-energy trajectory (seed 001): of the planar PKM in Cartesian space, or of a serial arm in\n"
        "joint space along the IK path of its scenario (start, target and --passages configurations from the IK).\n"
        "SCENARIO: seed001-line, seed001-passage or a planning scenario file (PKM); seed000-circle, seed000-square,\n"
        "seed000-lozenge or an arm scenario file (serial arm). Both: variplan-cli export-scenario.\n"
        "Cost: sum h (tau^T U tau + iota) + integral of v^T Q v dt (+ delta * singularity cost, PKM).");
    p.addHelpOption();
    p.addPositionalArgument("plan", "The command.");
    p.addPositionalArgument("SCENARIO", "Built-in planning scenario or file.");
    p.addOptions({
        {"solver", "al (augmented Lagrangian, L-BFGS inner loop) or ipopt (reference).", "al|ipopt"},
        {"intervals", "Number of sampling intervals N (default 30).", "N"},
        {"out", "Trajectory CSV (default SCENARIO-plan.csv; - for stdout).", "FILE"},
        {"u", "Weight U on the actuator forces (times identity, default 1e-4).", "W"},
        {"q", "Weight Q on the EE velocity (times identity, default 1).", "W"},
        {"iota", "Weight on time (default 1).", "W"},
        {"delta", "Weight on singularity avoidance (default 0).", "W"},
        {"ee-mass", "End-effector mass in kg (default 20).", "KG"},
        {"preconditioner", "AL's L-BFGS initial inverse Hessian: newton (default), diagonal or none.",
         "newton|diagonal|none"},
        {"passages", "Arm: intermediate IK configurations to pass (default 4).", "M"},
        {"passage-tolerance", "Arm: tolerance on each passage configuration, rad (default 1e-3).", "RAD"},
        {"torque-limit", "Arm: joint torque limit, N m (default 100).", "NM"},
        {"history", "Print the AL's convergence history (one row per outer iteration)."},
    });
    if (parseOrShowHelp(p, arguments)) return 0;
    const QStringList pos = p.positionalArguments();
    if (pos.size() != 2) throw CliError("plan: expected exactly one SCENARIO (seed001-line, seed001-passage or a file)");
    const std::string solver = p.isSet("solver") ? p.value("solver").toStdString() : "al";
    if (solver != "al" && solver != "ipopt") throw CliError("--solver: expected al or ipopt, got '" + solver + "'");
    using Preconditioner = AugmentedLagrangianOptions::Preconditioner;
    const std::string pre = p.isSet("preconditioner") ? p.value("preconditioner").toStdString() : "newton";
    if (pre != "newton" && pre != "diagonal" && pre != "none")
        throw CliError("--preconditioner: expected newton, diagonal or none, got '" + pre + "'");
    const Preconditioner preconditioner =
        pre == "newton" ? Preconditioner::Newton : (pre == "diagonal" ? Preconditioner::Diagonal : Preconditioner::None);
    if (isArmScenario(pos[1].toStdString())) return planArm(p, pos[1].toStdString(), solver, preconditioner);
    for (const char* armOnly : {"passages", "passage-tolerance", "torque-limit"})
        if (p.isSet(armOnly)) throw CliError(std::string("--") + armOnly + ": applies to serial-arm scenarios only");
    PlanningCase c = loadPlanningCase(pos[1].toStdString());  // ScenarioError: exit 2 with the field named
    c.settings.intervals = integerOption(p, "intervals", 2, 100000, c.settings.intervals);
    if (p.isSet("u")) c.settings.weights.U = numberOption(p, "u") * Eigen::Matrix2d::Identity();
    if (p.isSet("q")) c.settings.weights.Q = numberOption(p, "q") * Eigen::Matrix2d::Identity();
    if (p.isSet("iota")) c.settings.weights.iota = numberOption(p, "iota");
    if (p.isSet("delta")) c.settings.weights.delta = numberOption(p, "delta");
    if (p.isSet("ee-mass")) c.pkm.endEffectorMass = numberOption(p, "ee-mass");

    const PkmTimeEnergyProblem problem = [&] {
        try {
            return PkmTimeEnergyProblem(c.pkm, c.settings);
        } catch (const std::invalid_argument& e) {
            throw CliError(std::string("plan: ") + e.what());
        }
    }();
    const PlanResult r = solveWith(solver, problem, preconditioner);
    const std::string out = p.isSet("out") ? p.value("out").toStdString() : c.name + "-plan.csv";
    if (out == "-") std::cout << planCsvText(problem, r.z);
    else writePlanCsv(out, problem, r.z);

    std::FILE* summary = out == "-" ? stderr : stdout;
    const TimeEnergyWeights& w = c.settings.weights;
    std::fprintf(summary,
                 "scenario      %s, N = %d, EE mass %.1f kg, weights U = %g I, Q = %g I, iota = %g, delta = %g\n"
                 "solver        %s: %s (%s)\n"
                 "travel time   %.6f s\n"
                 "energy        %.6f (sum h tau^T U tau + integral of v^T Q v dt)\n"
                 "objective     %.9g\n"
                 "violation     equality %.2e, inequality %.2e\n"
                 "iterations    %s\n"
                 "wall time     %.3f s\n"
                 "output        %s\n",
                 c.name.c_str(), c.settings.intervals, c.pkm.endEffectorMass, w.U(0, 0), w.Q(0, 0), w.iota, w.delta,
                 solver.c_str(), toString(r.status).c_str(), r.message.c_str(), problem.travelTime(r.z),
                 problem.energy(r.z), r.objective, r.equalityViolation, r.inequalityViolation,
                 iterationText(solver, r).c_str(),
                 r.seconds, out == "-" ? "stdout" : out.c_str());
    if (p.isSet("history")) printHistory(summary, r);
    return (r.status == PlanStatus::Optimal || r.status == PlanStatus::Acceptable) ? 0 : 1;
}

}  // namespace variplan::cli
