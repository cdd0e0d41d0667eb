#include "cli/PlanCommand.h"

#include "cli/CliError.h"
#include "cli/OptionValues.h"
#include "io/PlanCsv.h"
#include "io/PlanningScenario.h"
#include "planning/AugmentedLagrangian.h"
#include "planning/IpoptSolver.h"
#include "planning/Seed001Scenarios.h"

#include <QCommandLineParser>
#include <cmath>
#include <cstdio>
#include <iostream>

namespace variplan::cli {


int runPlan(const QStringList& arguments)
{
    QCommandLineParser p;
    p.setApplicationDescription(
        "Minimum time-energy, singularity-free trajectory of seed 001's planar PKM.\n"
        "SCENARIO: seed001-line, seed001-passage or a planning scenario file (variplan-cli export-scenario).\n"
        "Cost: sum h (tau^T U tau + iota) + integral of v^T Q v dt (+ delta * singularity cost).");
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
    });
    if (parseOrShowHelp(p, arguments)) return 0;
    const QStringList pos = p.positionalArguments();
    if (pos.size() != 2) throw CliError("plan: expected exactly one SCENARIO (seed001-line, seed001-passage or a file)");
    PlanningCase c = loadPlanningCase(pos[1].toStdString());  // ScenarioError: exit 2 with the field named
    const std::string solver = p.isSet("solver") ? p.value("solver").toStdString() : "al";
    if (solver != "al" && solver != "ipopt") throw CliError("--solver: expected al or ipopt, got '" + solver + "'");
    using Preconditioner = AugmentedLagrangianOptions::Preconditioner;
    const std::string pre = p.isSet("preconditioner") ? p.value("preconditioner").toStdString() : "newton";
    if (pre != "newton" && pre != "diagonal" && pre != "none")
        throw CliError("--preconditioner: expected newton, diagonal or none, got '" + pre + "'");
    const Preconditioner preconditioner =
        pre == "newton" ? Preconditioner::Newton : (pre == "diagonal" ? Preconditioner::Diagonal : Preconditioner::None);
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
    PlanResult r;
    if (solver == "ipopt") {
        r = solveWithIpopt(problem);
    } else {
        AugmentedLagrangianOptions o;
        o.preconditioner = preconditioner;
        o.describe = [&](const Eigen::VectorXd& z, OuterIterationRecord& rec) {
            rec.travelTime = problem.travelTime(z);
            rec.energy = problem.energy(z);
        };
        r = solveWithAugmentedLagrangian(problem, o);
    }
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
                 "iterations    %d%s\n"
                 "wall time     %.3f s\n"
                 "output        %s\n",
                 c.name.c_str(), c.settings.intervals, c.pkm.endEffectorMass, w.U(0, 0), w.Q(0, 0), w.iota, w.delta,
                 solver.c_str(), toString(r.status).c_str(), r.message.c_str(), problem.travelTime(r.z),
                 problem.energy(r.z), r.objective, r.equalityViolation, r.inequalityViolation, r.iterations,
                 solver == "al" ? (" outer, " + std::to_string(r.innerIterations) + " inner (L-BFGS)").c_str() : " (Ipopt)",
                 r.seconds, out == "-" ? "stdout" : out.c_str());
    return (r.status == PlanStatus::Optimal || r.status == PlanStatus::Acceptable) ? 0 : 1;
}

}  // namespace variplan::cli
