#pragma once
// The planner's settings, whatever the robot: which solver plans (VariPlan's augmented Lagrangian,
// VariPlan's interior point, or Ipopt, the reference) and the options of each, with their part of the
// project document:
//   "planner": { "solver": "al" | "interior-point" | "ipopt",
//                "al": { "initial_penalty", "penalty_increase", "max_penalty", "feasibility_tolerance",
//                        "optimality_tolerance", "max_outer_iterations",
//                        "inner": "ddp" (stagewise Newton, default) | "lbfgs" (the paper's),
//                        "max_stagewise_iterations", "max_total_inner_iterations" (0 = 20 x the inner cap),
//                        "max_inner_iterations" (L-BFGS), "continuation_intervals" (coarsest N of the
//                        continuation, default 10, 0 = off), "lbfgs_memory",
//                        "preconditioner": "newton" | "diagonal" | "none" },
//                "interior_point": { "tolerance", "constraint_tolerance", "max_iterations" },
//                "ipopt": { "tolerance", "constraint_tolerance", "max_iterations", "limited_memory_hessian" } }

#include "io/JsonReader.h"
#include "planning/AugmentedLagrangian.h"
#include "planning/InteriorPointSolver.h"
#include "planning/IpoptSolver.h"

#include <QJsonObject>
#include <string>

namespace variplan {

enum class PlannerKind { AugmentedLagrangian, Ipopt, InteriorPoint };
std::string toString(PlannerKind k);    ///< "al", "ipopt", "interior-point"
/// How the window and the summaries name it: "AL", "Ipopt", "interior point".
std::string displayName(PlannerKind k);
PlannerKind plannerKindFromString(const std::string& name);  ///< throws std::invalid_argument
std::string toString(AugmentedLagrangianOptions::Preconditioner p);
AugmentedLagrangianOptions::Preconditioner preconditionerFromString(const std::string& name);  ///< throws

struct PlannerSettings {
    /// The interior point by default: over `variplan-bench ensemble`'s perturbed members (the PKM and
    /// the arm) it is the one planner that ends every member within 0.1 % of Ipopt, 6-16x faster than
    /// Ipopt there; on the hexapod 0.4-0.9x Ipopt's time (its closed-form kernels), where the AL takes 6-40x
    /// (docs/benchmarks.md "The interior point against Ipopt").
    PlannerKind solver = PlannerKind::InteriorPoint;
    AugmentedLagrangianOptions al;
    InteriorPointOptions interiorPoint;
    IpoptOptions ipopt;
};

/// The "planner" object (field errors through the reader, keyed "planner.al.initial_penalty").
PlannerSettings plannerSettingsFromJson(const JsonReader& reader);
QJsonObject plannerSettingsToJson(const PlannerSettings& settings);

}  // namespace variplan
