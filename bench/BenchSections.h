#pragma once
// variplan-bench: all figures of one run are measured on the same machine in the same process,
// and reported as ratios against a baseline or peer of that run.
//   1. ns per point of the seed and Newton solvers on the three seed paths, serial, warm start
//      from the previous point, with KDL's ChainIkSolverPos_LMA (position-only weights, same
//      tolerance, same warm starts) as peer.
//   2. parallel efficiency T1 / (p Tp), p = 1 .. 2 x cores, on 10^3 and 10^5 points.
//   3. time per point from 10^3 to 10^6 points, and memory per point.
//   4. planning on seed001-line: AL (DDP and L-BFGS inner loops) vs Ipopt vs NLopt AUGLAG on the same
//      problem, N = 10 .. 100 (--large: .. 1000), and the passage case at N = 30
//      (--large adds 300 and 1000; rows at N >= 300 also run with h_min = 0.5 ms, where N h_min stays
//      below the optimal T: large N that is not the fixed-time regime).
//   5. planning the serial arm along seed000-circle's IK path: AL vs Ipopt, N = 10, 30, 100 (`arm` runs it alone).
//   6. planning seed001-hexapod (the 6-DOF Gough-Stewart platform): AL vs Ipopt, N = 10, 30
//      (`variplan-bench hexapod [--sizes 10,30,100]`), and the cost of one stage's force derivatives.
//   7. an iota study on seed001-line (AL): warm-started chains vs every value cold, one thread
//      (`variplan-bench study`).
//   9. the arm timed along seed000-circle's path: TOPP-RA, barrier, Ipopt (`path` runs it alone).
//   8. robustness: each planning row over six nearly identical problems (U scaled by 1 + 1e-10 i),
//      Ipopt vs the AL plain vs continued (`variplan-bench ensemble`, ~8 min; not in the full run).
//   9. the stage kernels: microseconds per interval of one evaluation with derivatives, the Lagrangian
//      Hessian callback, the DDP's full stage expansion and one stage's force derivatives, on the PKM
//      (seed001-line) and the arm (`variplan-bench kernels`).
// One file per section (IkBench.cpp, PlanningBench.cpp, PathTimingBench.cpp, StudyBench.cpp,
// EnsembleBench.cpp, KernelBench.cpp); variplan_bench.cpp picks them from the command line.

#include "io/ArmScenario.h"

#include <string>
#include <vector>

namespace variplan::bench {

// 1-3: the IK solvers.
void solverCostPerPoint(const std::vector<ArmScenario>& scenarios);
void parallelEfficiency(const ArmScenario& base, int maxThreads);
void scaling(const ArmScenario& base);
// 4-6: planning against Ipopt (and NLopt for the PKM).
void planning(const std::vector<int>& sizes, bool large);
void armPlanning(const std::vector<int>& sizes);
void fiveBarPlanning(const std::vector<int>& sizes);
void hexapodPlanning(const std::vector<int>& sizes);
// 7: the warm-started iota study.
void studyWarmStart();
// The arm timed along its path.
void pathTiming();
// 8: robustness over ensembles of nearly identical problems.
/// solvers, cases: only these (ipopt always runs: its member 0 is the reference); empty = all.
void ensembles(int members, const std::vector<std::string>& solvers, const std::vector<std::string>& cases);
// 9: the stage kernels.
void kernels();

}  // namespace variplan::bench
