#include "BenchSections.h"
#include "BenchCommon.h"

#include "planning/ArmPlanningCase.h"
#include "planning/FiveBarPlanningCase.h"
#include "planning/GoughStewartPlanningCase.h"
#include "planning/InteriorPointSolver.h"
#include "planning/IpoptSolver.h"
#include "planning/Seed001Scenarios.h"
#include "studies/Seed000Tables.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace variplan::bench {

namespace {

/// What a solver did over one ensemble of nearly identical problems.
struct EnsembleStats {
    std::vector<double> seconds, gaps;  ///< per member; gap in % of the reference objective
    int usable = 0;                     ///< optimal or acceptable, violation <= 1e-6
    int atOptimum = 0;                  ///< usable and within 0.1 % of the reference objective
    int budgetSpent = 0;                ///< AL: the inner iteration budget ran out
    long long inner = 0;
};

}  // namespace

/// Robustness, not one draw: the DDP's path far from the optimum is sensitive to the last bits of its
/// input (last sessions measured 10 to 10000 inner iterations on problems differing by 1e-10), so one
/// run per row is a lottery ticket. Each row here solves `members` problems whose weight U differs by a
/// relative 1e-10 * i and reports the spread: median and worst wall time, how many ended usable, how
/// many spent the AL's inner budget, and the objective's spread against the first member's Ipopt optimum.
void ensembles(int members, const std::vector<std::string>& solvers, const std::vector<std::string>& cases)
{
    std::printf("8. Ensembles: each row solves %d problems with U scaled by 1 + 1e-10 i (i = 0 .. %d): median and worst\n"
                "   wall time, usable ends (optimal/acceptable at violation <= 1e-6), usable within +0.1 %% of member 0's\n"
                "   Ipopt optimum, AL inner budget spent, objective gap range against that optimum, total inner iterations;\n"
                "   al-ddp: the AL with its DDP inner loop, al-ddp-c the same continued down to 10 intervals (the AL's\n"
                "   default until 2026-12-24), al-ipm: the AL on the interior point (`plan --solver al` now); ipm: VariPlan's\n"
                "   interior point (`plan`), its column the total of its iterations\n",
                members, members - 1);
    std::printf("%-22s %-9s %9s %9s %7s %7s %7s %19s %9s\n", "case", "solver", "median s", "worst s", "usable", "<=0.1%",
                "budget", "gap % (min..max)", "inner");
    const ArmScenario circle = loadArmScenario("arm-circle");
    const PathIkResult ik = ikAlong(circle);
    struct Row {
        const char* name;
        int n;
        bool al = true;  ///< the hexapod's DDP AL takes ~35 s a member at N = 30 (and the five-bar's is no default):
                         ///< Ipopt, the interior point and the AL on it only
    };
    const int budget = withInner(AugmentedLagrangianOptions::InnerSolver::Stagewise).resolvedTotalInnerIterations();
    for (const Row row : {Row{"pkm-line", 30}, Row{"pkm-line", 100}, Row{"pkm-passage", 30}, Row{"pkm-passage", 100},
                          Row{"arm-circle", 10}, Row{"arm-circle", 30}, Row{"arm-circle", 100}, Row{"hexapod", 10, false},
                          Row{"hexapod", 30, false}, Row{"five-bar-pick", 30, false}, Row{"five-bar-pick", 100, false}}) {
        if (!cases.empty() && std::find(cases.begin(), cases.end(), row.name) == cases.end()) continue;
        auto problemFor = [&](int i) -> std::unique_ptr<TimeEnergyProblem> {
            const double scale = 1.0 + 1e-10 * i;
            if (std::string(row.name) == "hexapod") {
                GoughStewartPlanningCase c = goughStewartCase("hexapod-lift-and-turn");
                c.settings.intervals = row.n;
                c.settings.weights.U *= scale;
                return std::make_unique<TimeEnergyProblem>(c.robot(), c.settings);
            }
            if (std::string(row.name) == "five-bar-pick") {
                FiveBarPlanningCase c = fiveBarCase("five-bar-pick");
                c.settings.intervals = row.n;
                c.settings.weights.U *= scale;
                return std::make_unique<TimeEnergyProblem>(c.robot(), c.settings);
            }
            if (std::string(row.name) == "arm-circle") {
                ArmPlanningOptions o;
                o.intervals = row.n;
                ArmPlanningCase c = armPlanningAlongIkPath(circle.arm, ik, o);
                c.settings.weights.U *= scale;
                return std::make_unique<TimeEnergyProblem>(c.robot, c.settings);
            }
            PlanarPkmPlanningCase c = seed001Case(row.name);
            c.settings.intervals = row.n;
            c.settings.weights.U *= scale;
            return std::make_unique<PlanarPkmTimeEnergyProblem>(c.pkm, c.settings);
        };
        double reference = 0.0;
        for (const char* solver : {"ipopt", "ipm", "al-ddp", "al-ddp-c", "al-ipm"}) {
            if (!row.al && std::string(solver).starts_with("al-ddp")) continue;
            if (!solvers.empty() && std::find(solvers.begin(), solvers.end(), solver) == solvers.end() &&
                !(std::string(solver) == "ipopt"))  // member 0's Ipopt optimum is every row's reference
                continue;
            EnsembleStats st;
            for (int i = 0; i < members; ++i) {
                const auto problem = problemFor(i);
                const std::string which = solver;
                const PlanResult r = which == "ipopt"    ? solveWithIpopt(*problem)
                                     : which == "ipm"    ? solveWithInteriorPoint(*problem)
                                     : which == "al-ddp" ? solveWithAugmentedLagrangian(*problem, withInner(AugmentedLagrangianOptions::InnerSolver::Stagewise))
                                     : which == "al-ipm" ? solveWithAugmentedLagrangian(*problem, withInner(AugmentedLagrangianOptions::InnerSolver::InteriorPoint))
                                                         : solveContinued(*problem);
                if (which == "ipopt" && i == 0) reference = r.objective;
                st.seconds.push_back(r.seconds);
                st.gaps.push_back(100.0 * (r.objective - reference) / std::abs(reference));
                const bool ok = r.usable() && std::max(r.equalityViolation, r.inequalityViolation) <= 1e-6;
                st.usable += ok ? 1 : 0;
                st.atOptimum += ok && st.gaps.back() <= 0.1 ? 1 : 0;
                st.budgetSpent += r.innerIterations >= budget ? 1 : 0;
                st.inner += which == "ipm" ? r.iterations : r.innerIterations;  // the interior point's own iterations
            }
            const std::string label = std::string(row.name) + " N=" + std::to_string(row.n);
            const auto [lo, hi] = std::minmax_element(st.gaps.begin(), st.gaps.end());
            std::printf("%-22s %-9s %9.3f %9.3f %4d/%-2d %4d/%-2d %4d/%-2d %+9.3f..%+8.3f %9s\n", label.c_str(), solver,
                        median(st.seconds), *std::max_element(st.seconds.begin(), st.seconds.end()), st.usable, members, st.atOptimum,
                        members, st.budgetSpent, members, *lo, *hi,
                        std::string(solver) == "ipopt" ? "" : std::to_string(st.inner).c_str());
            std::fflush(stdout);
        }
    }
    std::printf("\n");
}

}  // namespace variplan::bench
