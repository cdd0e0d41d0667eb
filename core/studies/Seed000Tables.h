#pragma once
// Re-runs the parallel variational-IK paper's experiments (Tables I-III) on our implementation, and holds the paper's
// published figures beside them. Headless: the CLI prints these, the tests check their shape.

#include "io/ArmScenario.h"

#include <array>
#include <vector>

namespace variplan {

/// The three seed scenarios (square, lozenge, circle), loaded from the built-in files.
std::vector<ArmScenario> seed000Scenarios();

struct SweepRow {
    double parameter = 0.0;                  ///< K0 in the paper's mm units, or the decrement factor
    std::array<long long, 3> iterations{};   ///< per path: square, lozenge, circle
    std::array<double, 3> seconds{};         ///< per path, wall time
    long long totalIterations() const { return iterations[0] + iterations[1] + iterations[2]; }
    double totalSeconds() const { return seconds[0] + seconds[1] + seconds[2]; }
};

struct PaperSweepRow {
    double parameter;
    double runtime;     ///< s, 4 x Pentium Pro 200 MHz
    long long iterations;
};
extern const std::array<PaperSweepRow, 7> kPaperTable1;  ///< initial K sweep
extern const std::array<PaperSweepRow, 7> kPaperTable2;  ///< decrement factor sweep

/// Table I: initial gain K0 (mm units) swept with everything else as in each scenario.
std::vector<SweepRow> sweepInitialGain(const std::vector<ArmScenario>& scenarios,
                                       const std::vector<double>& k0Millimetre, int threads);
/// Table II: decrement factor swept.
std::vector<SweepRow> sweepDecrementFactor(const std::vector<ArmScenario>& scenarios,
                                           const std::vector<double>& factors, int threads);

struct ScalingRow {
    std::string path;
    double serialSeconds = 0.0;           ///< in the calling thread, no pool
    std::vector<double> parallelSeconds;  ///< index p-1: p workers
    double speedUp(int p) const { return serialSeconds / parallelSeconds[static_cast<std::size_t>(p - 1)]; }
    double efficiency(int p) const
    {
        return parallelSeconds[0] / (p * parallelSeconds[static_cast<std::size_t>(p - 1)]);
    }
};
struct PaperScalingRow {
    const char* path;
    double serial;
    std::array<double, 4> parallel;
};
extern const std::array<PaperScalingRow, 3> kPaperTable3;

/// Table III: serial and 1..maxThreads workers; each time is the best of `repeats` runs.
std::vector<ScalingRow> measureScaling(const std::vector<ArmScenario>& scenarios, int maxThreads, int repeats);

}  // namespace variplan
