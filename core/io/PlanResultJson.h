#pragma once
// A solver's result as JSON, to keep a plan in its project (the window saves its plans there, so a
// reopened project shows them without solving again): the status and message, the solution z and
// the multipliers (a warm start's), the objective and violations, iterations, seconds and the AL's
// outer-iteration history. Doubles round-trip exactly (Qt writes the shortest form that reads back).
// {
//   "status": "optimal", "message": "...", "method": "...", "objective": ..., "equality_violation": ...,
//   "inequality_violation": ..., "iterations": ..., "inner_iterations": ..., "seconds": ..., "final_penalty": ...,
//   "z": [...], "constraint_multipliers": [...], "bound_multipliers": [...],
//   "history": [{"outer", "inner", "evaluations", "objective", "travel_time", "cost", "work",
//                "equality_violation", "inequality_violation", "penalty", "cpu_seconds"}, ...]
// }

#include "planning/PlanResult.h"

#include <QJsonObject>
#include <string>

namespace variplan {

PlanStatus planStatusFromString(const std::string& name);  ///< toString's inverse; throws std::invalid_argument

QJsonObject planResultToJson(const PlanResult& result);
/// Reads what planResultToJson wrote; throws JsonFieldError naming the field below `key`
/// ("results.plans[0].z[12]: expected a number").
PlanResult planResultFromJson(const QJsonObject& json, const std::string& key);

}  // namespace variplan
