#include "studies/Seed000Tables.h"

#include "studies/SpeedUpMeasurement.h"

#include <algorithm>
#include <limits>

namespace variplan {

const std::array<PaperSweepRow, 7> kPaperTable1 = {{{1e-7, 39.591645, 11312173},
                                                    {1e-6, 5.607276, 1556972},
                                                    {1e-5, 1.770620, 475771},
                                                    {1e-4, 1.781677, 473525},
                                                    {1e-3, 2.679360, 721290},
                                                    {1e-2, 3.197007, 888495},
                                                    {1e-1, 3.794507, 1058256}}};
const std::array<PaperSweepRow, 7> kPaperTable2 = {{{2.5, 1.949138, 515262},
                                                    {3.0, 1.735694, 463516},
                                                    {3.5, 1.692396, 456315},
                                                    {4.0, 1.770886, 485912},
                                                    {4.5, 1.825743, 494129},
                                                    {5.0, 1.881447, 513256},
                                                    {5.5, 2.140153, 564328}}};
const std::array<PaperScalingRow, 3> kPaperTable3 = {{
    {"square", 0.410148, {0.422566, 0.262434, 0.196172, 0.166699}},
    {"lozenge", 0.399995, {0.410373, 0.278132, 0.209027, 0.181598}},
    {"circle", 0.401886, {0.412573, 0.263856, 0.202245, 0.176175}},
}};

std::vector<ArmScenario> seed000Scenarios()
{
    return {loadArmScenario("arm-square"), loadArmScenario("arm-lozenge"), loadArmScenario("arm-circle")};
}

namespace {
template <class Modify>
std::vector<SweepRow> sweep(const std::vector<ArmScenario>& scenarios, const std::vector<double>& values,
                            int threads, Modify modify)
{
    PathIkSolver solver;
    std::vector<SweepRow> rows;
    for (double v : values) {
        SweepRow row;
        row.parameter = v;
        for (std::size_t i = 0; i < scenarios.size() && i < 3; ++i) {
            ArmScenario s = scenarios[i];
            s.method = IkMethod::AdaptiveGain;
            modify(s.adaptiveGain, v);
            PathIkOptions t = s.resolvedTrajectory();
            t.threads = threads;
            const auto result = solver.solve(s.arm, s.buildPath(), *s.makeSolver(), t);
            row.iterations[i] = result.totalIterations();
            row.seconds[i] = result.wallSeconds;
        }
        rows.push_back(row);
    }
    return rows;
}
}  // namespace

std::vector<SweepRow> sweepInitialGain(const std::vector<ArmScenario>& scenarios,
                                       const std::vector<double>& k0Millimetre, int threads)
{
    return sweep(scenarios, k0Millimetre, threads, [](AdaptiveGainOptions& o, double k) {
        o.initialGain = gainFromMillimetreUnits(k, o.objective);
    });
}

std::vector<SweepRow> sweepDecrementFactor(const std::vector<ArmScenario>& scenarios,
                                           const std::vector<double>& factors, int threads)
{
    return sweep(scenarios, factors, threads, [](AdaptiveGainOptions& o, double f) { o.decrementFactor = f; });
}

std::vector<ScalingRow> measureScaling(const std::vector<ArmScenario>& scenarios, int maxThreads, int repeats)
{
    std::vector<ScalingRow> rows;
    for (const ArmScenario& s : scenarios) {
        // The best of the repeats of each cell (the paper reports one time per cell).
        ScalingRow row;
        row.path = s.name;
        row.serialSeconds = std::numeric_limits<double>::infinity();
        row.parallelSeconds.assign(static_cast<std::size_t>(std::max(0, maxThreads)), std::numeric_limits<double>::infinity());
        for (const SpeedUpCell& c : measureSpeedUpCells(s, maxThreads, repeats)) {
            double& best = c.threads == 0 ? row.serialSeconds : row.parallelSeconds[static_cast<std::size_t>(c.threads - 1)];
            best = std::min(best, c.seconds);
        }
        rows.push_back(row);
    }
    return rows;
}

}  // namespace variplan
