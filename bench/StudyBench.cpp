#include "BenchSections.h"
#include "BenchCommon.h"

#include "planning/Seed001Scenarios.h"
#include "studies/PlanningStudies.h"

#include <cstdio>

namespace variplan::bench {

/// An iota sweep with the AL, each value from its neighbour's plan (the default) vs every value cold.
void studyWarmStart()
{
    std::printf("7. Study: iota = 1.1^i, i = 0 .. 7, on seed001-line N = 30, AL, one thread: warm-started chains of %d vs cold\n",
                kWarmStartChain);
    const Project base = loadProject("pkm-line");  // N = 30
    std::vector<double> values;
    for (int i = 0; i < 8; ++i) values.push_back(std::pow(1.1, i));
    std::printf("   %-6s %9s %12s %10s %s\n", "start", "seconds", "inner it.", "budget hit", "objective (first, last)");
    for (bool warm : {true, false}) {
        QElapsedTimer t;
        t.start();
        StudyOptions options;
        options.solver = PlannerKind::AugmentedLagrangian;
        options.threads = 1;
        options.warmStart = warm;
        const std::vector<StudyPoint> points = runProjectStudy(base, StudyParameter::Iota, values, options);
        const double seconds = t.nsecsElapsed() * 1e-9;
        long long inner = 0;
        int spent = 0;
        for (const StudyPoint& pt : points) {
            inner += pt.innerIterations;
            if (pt.innerIterations >= AugmentedLagrangianOptions().resolvedTotalInnerIterations()) ++spent;
        }
        std::printf("   %-6s %9.3f %12lld %7d/%zu  %.8g, %.8g\n", warm ? "warm" : "cold", seconds, inner, spent, points.size(),
                    points.front().objective, points.back().objective);
    }
    std::printf("\n");
}

}  // namespace variplan::bench
