#pragma once
// The command line of variplan-cli: which command runs, and a check of a whole command line
// without running it (the fuzz target of the option handling calls that; see tests/fuzz).

#include <QStringList>

namespace variplan::cli {

/// Runs the command of `arguments` (arguments[0] is the program) and returns its exit status
/// (cli/ExitStatus.h). Bad usage or input throws CliError, ScenarioError, FileFormatError or
/// std::invalid_argument, each naming the flag, field or line (main(): exit status 2).
int runCommandLine(const QStringList& arguments);

/// Parses and checks `arguments` as runCommandLine would -- options, values, the scenario loaded
/// and validated with the flags applied -- but solves, plans and writes nothing. Throws the same
/// errors. (reproduce and scenarios take no input worth checking; their names are accepted.)
void checkCommandLine(const QStringList& arguments);

}  // namespace variplan::cli
