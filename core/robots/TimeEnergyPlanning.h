#pragma once
// A time-energy problem planned with the project's planner, for any robot posed as one
// (TimeEnergyProblem): the AL or Ipopt, the samples and what the summary reports of them, or the
// kinematic initial solution without optimising. The robots' cases call these.

#include "robots/CommandLineFlags.h"
#include "robots/ProjectOption.h"
#include "robots/RobotRuns.h"

#include <memory>
#include <string>

namespace variplan {

/// The problem as it will be planned: wrapped by the error path's test hook (planning/InjectedFault.h)
/// when the environment names a stage, as it is otherwise.
std::shared_ptr<const TimeEnergyProblem> asPlanned(std::shared_ptr<const TimeEnergyProblem> problem);

/// Plans `problem` with context's solver and options (progress, cancel, the AL's warm start), or
/// takes context.saved's result as it is. The run's samples, travel time, cost, work and peak force
/// are filled in, solved or not. A saved result of another size: std::invalid_argument.
PlanRun planTimeEnergy(const std::string& robot, std::shared_ptr<const TimeEnergyProblem> problem, const PlanContext& context);

/// The planner's starting point without any optimisation: the kinematic initial solution (the
/// trapezoidal speed profile along start -> passages -> target, Khoukhi et al. 2005, Fig. 7), with its forces,
/// work and violations (result.iterations = 0), to export and plot beside the optimum.
PlanRun initialSolutionPlan(const std::string& robot, std::shared_ptr<const TimeEnergyProblem> problem);

/// Cost, work and peak force of run.samples (cumulative columns: the last sample holds the totals).
void summariseSamples(PlanRun& run);

// --- What every robot planned by time and energy in its own coordinates shares (the PKMs).
/// A parallel machine's flags: the weights (--u, --q, --iota, --delta, --delta-form) and --ee-mass,
/// its moving mass (the planar PKM's end effector, the hexapod's platform).
std::vector<FlagSpec> parallelMachineFlags();
/// Applies the set ones to the weights (U and Q keep their size: times identity).
void applyTimeEnergyWeightFlags(TimeEnergyWeights& weights, const FlagValues& set);
/// The options under test of a parallel machine's section ("planar-pkm", "gough-stewart"): its actuator and friction
/// models (physical), and the weights' delta form (with delta > 0).
std::vector<ProjectOption> parallelMachineOptions(const std::string& section);
/// The fields of such a section that are not options, with the reason.
std::vector<OptionExemption> parallelMachineExemptions(const std::string& section);

}  // namespace variplan
