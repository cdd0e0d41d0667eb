#include "cli/ReproduceCommand.h"

#include "cli/CliError.h"
#include "cli/OptionValues.h"
#include "cli/TextTable.h"
#include "studies/Seed000Tables.h"
#include "planning/AugmentedLagrangian.h"
#include "studies/Seed001Table2.h"

#include <QCommandLineParser>
#include <QThread>
#include <algorithm>
#include <iostream>

namespace variplan::cli {

namespace {

void printSettings(const ArmScenario& s, int threads)
{
    const AdaptiveGainOptions& o = s.adaptiveGain;
    std::cout << "Settings (the paper leaves these open; ours are the defaults of the seed000-* scenarios):\n"
              << format("  objective %s, K0 = %g (mm units) = %g (SI), decrement factor %g, max error %g m,\n",
                        o.objective == DescentObjective::Distance ? "distance |x_ref - x| (List 1)" : "squared error (eq. 5)",
                        gainToMillimetreUnits(o.initialGain, o.objective), o.initialGain, o.decrementFactor, o.maxError)
              << format("  K %s per point, overshooting step %s, warm start from the %s,\n",
                        o.gainPolicy == GainPolicy::ResetPerPoint ? "reset" : "carried over",
                        o.overshootPolicy == OvershootPolicy::Keep ? "kept" : "rejected",
                        s.resolvedTrajectory().warmStart == WarmStart::InitialConfiguration ? "initial configuration"
                                                                                              : "previous point")
              << format("  %d worker threads; iterations summed over the three seed paths (1000 points each).\n", threads)
              << "Runtimes are not comparable in absolute terms (paper: 4 x Pentium Pro 200 MHz); compare the\n"
                 "shape: the 'rel' columns divide each row by the table's best row.\n\n";
}

void printSweep(const char* title, const char* param, const std::vector<SweepRow>& ours,
                const std::array<PaperSweepRow, 7>& paper, bool scientific)
{
    long long bestOurs = ours.front().totalIterations();
    for (const auto& r : ours) bestOurs = std::min(bestOurs, r.totalIterations());
    long long bestPaper = paper.front().iterations;
    for (const auto& r : paper) bestPaper = std::min(bestPaper, r.iterations);
    TextTable t({param, "paper runtime s", "paper iterations", "rel", "our runtime s", "our iterations",
                 "rel", "square", "lozenge", "circle"});
    for (std::size_t i = 0; i < ours.size(); ++i) {
        const SweepRow& r = ours[i];
        t.addRow({scientific ? format("%.0e", r.parameter) : format("%.1f", r.parameter),
                  format("%.6f", paper[i].runtime), std::to_string(paper[i].iterations),
                  format("%.2f", static_cast<double>(paper[i].iterations) / static_cast<double>(bestPaper)),
                  format("%.6f", r.totalSeconds()), std::to_string(r.totalIterations()),
                  format("%.2f", static_cast<double>(r.totalIterations()) / static_cast<double>(bestOurs)),
                  std::to_string(r.iterations[0]), std::to_string(r.iterations[1]), std::to_string(r.iterations[2])});
    }
    std::cout << title << "\n" << t.render();
    auto argmin = [](auto begin, auto end, auto key) {
        return std::min_element(begin, end, [&](const auto& a, const auto& b) { return key(a) < key(b); });
    };
    const auto po = argmin(paper.begin(), paper.end(), [](const PaperSweepRow& r) { return r.iterations; });
    const auto oo = argmin(ours.begin(), ours.end(), [](const SweepRow& r) { return r.totalIterations(); });
    const auto pt = argmin(paper.begin(), paper.end(), [](const PaperSweepRow& r) { return r.runtime; });
    const auto ot = argmin(ours.begin(), ours.end(), [](const SweepRow& r) { return r.totalSeconds(); });
    // The paper ranks by run time; its iteration counts rank a neighbour first in Table I. Both here.
    auto ranking = [&](auto key, auto value, const auto& rows) {
        std::vector<std::size_t> order(rows.size());
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return key(rows[a]) < key(rows[b]); });
        std::string out;
        for (std::size_t i : order) out += (out.empty() ? "" : " < ") + format(scientific ? "%.0e" : "%.1f", value(rows[i]));
        return out;
    };
    const auto paperTime = [](const PaperSweepRow& r) { return r.runtime; };
    const auto paperIt = [](const PaperSweepRow& r) { return static_cast<double>(r.iterations); };
    const auto paperParam = [](const PaperSweepRow& r) { return r.parameter; };
    const auto ourTime = [](const SweepRow& r) { return r.totalSeconds(); };
    const auto ourIt = [](const SweepRow& r) { return static_cast<double>(r.totalIterations()); };
    const auto ourParam = [](const SweepRow& r) { return r.parameter; };
    std::cout << format("Best %s by run time (the paper's ranking): paper %g, ours %g; by iterations: paper %g, ours %g.\n", param,
                        pt->parameter, ot->parameter, po->parameter, oo->parameter)
              << "  ranked by run time:   paper " << ranking(paperTime, paperParam, paper) << "\n"
              << "                        ours  " << ranking(ourTime, ourParam, ours) << "\n"
              << "  ranked by iterations: paper " << ranking(paperIt, paperParam, paper) << "\n"
              << "                        ours  " << ranking(ourIt, ourParam, ours) << "\n"
              << "  (our run times are milliseconds on this machine and vary between runs; the iterations do not)\n\n";
}

int reproduceSeed001Table2()
{
    const PlanarPkmPlanningCase line = seed001Case("pkm-line");
    const TimeEnergyWeights& w = line.settings.weights;
    std::cout << "Seed 001 - minimum time-energy planning of the 2-DOF PKM, line (-0.7, -1.0) -> (0.7, -1.6) m.\n"
              << format("Weights (ours; the paper's cannot be recovered): U = %g I, Q = %g I, iota = %g, delta = %g.\n",
                        w.U(0, 0), w.Q(0, 0), w.iota, w.delta)
              << "Cost sum h (tau^T U tau + iota) + integral of v^T Q v dt; 'energy' leaves iota out. With gravity\n"
                 "inside tau^T U tau, holding the EE costs energy per second, so these weights favour fast motions:\n"
                 "travel times are not comparable with the paper's 6-9.5 s. CPU: paper Matlab (2005), ours this machine.\n\n";
    TextTable t({"NDisc", "NPrimal", "NDual", "paper CPU s", "paper tT s", "paper energy", "paper APEq", "paper APIneq",
                 "our CPU s", "our tT s", "our energy", "our APEq", "our APIneq"});
    for (const PaperTable2Row& row : kPaperTable2Seed001) {
        PlanarPkmPlanningCase c = line;
        c.settings.intervals = row.intervals;
        const PlanSummary s = summarisePlan(c, false, row.primal, row.dual);
        t.addRow({std::to_string(row.intervals), std::to_string(row.primal), std::to_string(row.dual), format("%.2f", row.cpu),
                  format("%.2f", row.travelTime), format("%.2f", row.energy), format("%.0e", row.apEq), format("%.0e", row.apIneq),
                  format("%.3f", s.seconds), format("%.3f", s.travelTime), format("%.3f", s.energy), format("%.1e", s.apEq),
                  format("%.1e", s.apIneq)});
    }
    std::cout << "Table 2 - convergence history (our AL stopped at the paper's NPrimal inner / NDual outer limits)\n"
              << t.render() << "\n";

    TextTable conv({"NDisc", "solver", "status", "CPU s", "tT s", "energy", "objective", "gap to Ipopt", "APEq", "APIneq", "iterations"});
    PlanSummary te30;
    for (int n : {10, 20, 30}) {
        PlanarPkmPlanningCase c = line;
        c.settings.intervals = n;
        const PlanSummary ref = summarisePlan(c, true);
        const PlanSummary al = summarisePlan(c, false);
        if (n == 30) te30 = al;
        for (const PlanSummary* s : {&al, &ref})
            conv.addRow({std::to_string(n), s->solver, toString(s->status), format("%.3f", s->seconds), format("%.4f", s->travelTime),
                         format("%.4f", s->energy), format("%.6f", s->objective),
                         s == &al ? format("%+.3f %%", 100.0 * (al.objective - ref.objective) / ref.objective) : "",
                         format("%.1e", s->apEq), format("%.1e", s->apIneq),
                         s->solver == "al" ? format("%d outer / %d inner", s->outer, s->inner) : format("%d", s->outer)});
    }
    // The paper's singularity weight, delta = 1 (section 5.3), in its integrated form (eq. 83-84:
    // delta h_k varpi inside the time integral), beside today's delta = 0 at N = 30.
    {
        PlanarPkmPlanningCase c = line;
        c.settings.weights.delta = 1.0;
        c.settings.weights.deltaForm = TimeEnergyWeights::SingularityForm::Integrated;
        const PlanSummary ref = summarisePlan(c, true);
        const PlanSummary al = summarisePlan(c, false);
        for (const PlanSummary* s : {&al, &ref})
            conv.addRow({"30, delta 1", s->solver, toString(s->status), format("%.3f", s->seconds), format("%.4f", s->travelTime),
                         format("%.4f", s->energy), format("%.6f", s->objective),
                         s == &al ? format("%+.3f %%", 100.0 * (al.objective - ref.objective) / ref.objective) : "",
                         format("%.1e", s->apEq), format("%.1e", s->apIneq),
                         s->solver == "al" ? format("%d outer / %d inner", s->outer, s->inner) : format("%d", s->outer)});
    }
    std::cout << "Converged solutions (AL defaults vs Ipopt with exact Hessian; the last rows with the paper's delta = 1,\n"
                 "integrated over time as eq. 83-84 write it)\n"
              << conv.render() << "\n";

    const InitialSolutionCheck init = checkInitialSolution(line);
    std::cout << format("Kinematic initial solution (trapezoid 0.2 m/s, 2 m/s^2, %.2f s): max |tau1| = %.1f N, max |tau2| = %.1f N;\n",
                        init.travelTime, init.maxForce[0], init.maxForce[1])
              << (init.worstViolation > 0 ? format("  violates the force limits by %.1f N (the paper: it violates them).\n", init.worstViolation)
                                          : std::string("  within the limits (+-550 N, +-700 N): our model does not reproduce the paper's violation.\n"));

    PlanarPkmPlanningCase energyOnly = line;
    energyOnly.settings.weights.iota = 0.0;
    energyOnly.settings.hMin = energyOnly.settings.hMax = init.travelTime / energyOnly.settings.intervals;
    const PlanSummary eo = summarisePlan(energyOnly, false);
    std::cout << format("Time-energy vs energy-only (iota = 0, fixed h = %.4f s), N = 30: %.3f s vs %.3f s -> %.0f %% faster (paper: 34 %%).\n",
                        energyOnly.settings.hMin, te30.travelTime, eo.travelTime, 100.0 * (1.0 - te30.travelTime / eo.travelTime));

    const PlanarPkmPlanningCase passage = seed001Case("pkm-passage");
    {
        const PlanarPkmTimeEnergyProblem problem(passage.pkm, passage.settings);
        AugmentedLagrangianOptions o;
        o.innerSolver = AugmentedLagrangianOptions::InnerSolver::Lbfgs;  // the paper's, as its iteration counts
        const PlanResult r = solveWithAugmentedLagrangian(problem, o);
        std::cout << format("Passage through (0, -1.4), (0.4, -1.1), (0.5, -1.0) m, tolerance 1 mm: precision %.1e m with %d outer / %d inner\n"
                            "  iterations, %s (paper: 7e-4 with 10 dual, 7 primal).\n",
                            passagePrecision(passage, r.z), r.iterations, r.innerIterations, toString(r.status).c_str());
    }
    PlanarPkmPlanningCase heavy = line;
    heavy.pkm.endEffectorMass = 30.0;
    const PlanSummary h = summarisePlan(heavy, false);
    std::cout << format("EE mass 20 -> 30 kg (N = 30): travel time %.3f -> %.3f s, energy %.3f -> %.3f, max |tau| %.1f -> %.1f N,\n"
                        "  at the start %.1f -> %.1f N (paper: torques, energy and time grow, mostly at the start).\n",
                        te30.travelTime, h.travelTime, te30.energy, h.energy, te30.maxForce, h.maxForce, te30.startForce, h.startForce);
    return 0;
}

}  // namespace

int runReproduce(const QStringList& arguments)
{
    QCommandLineParser p;
    p.setApplicationDescription("Re-run seed 000's experiments and print the paper's tables beside ours.");
    p.addHelpOption();
    p.addPositionalArgument("reproduce", "The command.");
    p.addPositionalArgument("TABLE", "table1 (initial K), table2 (decrement factor), table3 (speed-up) or seed001-table2.");
    p.addOptions({{"threads", "Worker threads for tables 1 and 2 (0 = one per core).", "N"},
                  {"max-threads", "Table 3: largest worker count (default max(4, cores)).", "P"},
                  {"repeats", "Table 3: runs per cell, best kept (default 5).", "R"}});
    if (parseOrShowHelp(p, arguments)) return 0;
    const QStringList pos = p.positionalArguments();
    if (pos.size() != 2) throw CliError("reproduce: expected one of table1, table2, table3, seed001-table2");
    if (pos[1] == "seed001-table2") return reproduceSeed001Table2();
    const int cores = std::max(1, QThread::idealThreadCount());
    const int threads = integerOption(p, "threads", 0, 1024, 0);
    const std::vector<ArmScenario> scenarios = seed000Scenarios();
    const std::string table = pos[1].toStdString();

    if (table == "table1" || table == "table2") {
        printSettings(scenarios.front(), threads ? threads : cores);
        if (table == "table1") {
            std::vector<double> k0;
            for (const auto& r : kPaperTable1) k0.push_back(r.parameter);
            printSweep("Table I - result of K variation (decrement factor 3.5)", "K0 (mm units)",
                       sweepInitialGain(scenarios, k0, threads), kPaperTable1, true);
        } else {
            std::vector<double> f;
            for (const auto& r : kPaperTable2) f.push_back(r.parameter);
            printSweep("Table II - result of variation of the decrement factor of K (K0 = 1e-5 mm units)",
                       "factor", sweepDecrementFactor(scenarios, f, threads), kPaperTable2, false);
        }
        return 0;
    }
    if (table == "table3") {
        const int maxThreads = integerOption(p, "max-threads", 1, 1024, std::max(4, cores));
        const int repeats = integerOption(p, "repeats", 1, 1000, 5);
        printSettings(scenarios.front(), maxThreads);
        std::cout << format("This machine has %d cores: counts above that share cores, so their efficiency\n"
                            "falls by construction. Times are the best of %d runs.\n\n", cores, repeats);
        const auto rows = measureScaling(scenarios, maxThreads, repeats);
        std::vector<std::string> header{"trajectory", "", "serial"};
        for (int q = 1; q <= maxThreads; ++q) header.push_back(std::to_string(q));
        TextTable t(header);
        for (std::size_t i = 0; i < rows.size(); ++i) {
            const ScalingRow& r = rows[i];
            const PaperScalingRow& paper = kPaperTable3[i];
            auto line = [&](const char* what, bool isPaper, auto cell, bool withSerial) {
                std::vector<std::string> row{isPaper ? std::string(paper.path) + " (paper)" : r.path, what,
                                             withSerial ? format("%.6f", isPaper ? paper.serial : r.serialSeconds) : ""};
                for (int q = 1; q <= maxThreads; ++q) row.push_back(isPaper && q > 4 ? "" : cell(q));
                t.addRow(row);
            };
            auto paperTime = [&](int q) { return paper.parallel[static_cast<std::size_t>(q - 1)]; };
            line("runtime s", true, [&](int q) { return format("%.6f", paperTime(q)); }, true);
            line("speed-up", true, [&](int q) { return format("%.4f", paper.serial / paperTime(q)); }, false);
            line("efficiency", true, [&](int q) {
                return q == 1 ? std::string() : format("%.4f", paperTime(1) / (q * paperTime(q)));
            }, false);
            line("runtime s", false, [&](int q) { return format("%.6f", r.parallelSeconds[static_cast<std::size_t>(q - 1)]); }, true);
            line("speed-up", false, [&](int q) { return format("%.4f", r.speedUp(q)); }, false);
            line("efficiency", false, [&](int q) { return q == 1 ? std::string() : format("%.4f", r.efficiency(q)); }, false);
        }
        std::cout << "Table III - runtime of serial and parallel algorithms\n" << t.render();
        return 0;
    }
    throw CliError("reproduce: unknown table '" + table + "' (table1, table2, table3, seed001-table2)");
}

}  // namespace variplan::cli
