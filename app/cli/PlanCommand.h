#pragma once
// variplan-cli plan SCENARIO [--solver al|interior-point|ipopt] ...: Khoukhi et al.'s (2005) minimum time-energy planning.
// Parsing (the project with the flags applied, validated) is apart from the run, so the command
// line can be checked -- and fuzzed -- without planning.

#include "project/Project.h"

#include <QStringList>
#include <optional>
#include <string>

namespace variplan::cli {

/// What a plan command line asks for, checked.
struct PlanRequest {
    Project project;       ///< the scenario or project with the flags applied, validated
    std::string out;       ///< --out, or SCENARIO-plan.csv (SCENARIO-initial.csv with --initial); "-" for stdout
    bool initial = false;  ///< write the kinematic initial solution instead of optimising
    bool history = false;  ///< print the AL's convergence history
};

/// Throws CliError / ScenarioError naming the flag or field; nullopt when --help was printed.
std::optional<PlanRequest> parsePlanRequest(const QStringList& arguments);
int executePlan(const PlanRequest& request);
int runPlan(const QStringList& arguments);

}  // namespace variplan::cli
