#pragma once
// variplan-cli solve SCENARIO [options]: IK of every path point, joints CSV and a summary.
// Parsing (the flags applied to the scenario, every check of the command line) is apart from the
// run, so the command line can be checked -- and fuzzed -- without solving.

#include "io/ArmScenario.h"

#include <QStringList>
#include <optional>
#include <string>

namespace variplan::cli {

/// What a solve command line asks for, checked.
struct SolveRequest {
    ArmScenario scenario;                ///< the scenario with the flags applied and validated
    std::string out;                  ///< --out, or SCENARIO-joints.csv; "-" for stdout
    bool workerColumn = true;
    std::optional<double> duration;   ///< --duration in s (> 0)
    std::string saveScenario;         ///< --save-scenario, empty when not asked
    std::string project;              ///< the project's own name, when it has one (not its built-in's)
};

/// Throws CliError / ScenarioError naming the flag or field; nullopt when --help was printed.
std::optional<SolveRequest> parseSolveRequest(const QStringList& arguments);
int executeSolve(const SolveRequest& request);
int runSolve(const QStringList& arguments);

}  // namespace variplan::cli
