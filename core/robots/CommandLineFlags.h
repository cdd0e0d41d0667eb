#pragma once
// The command-line overrides a robot takes (`variplan-cli plan` and `study`): each robot declares
// its flags in one table (RobotCase::flags) and applies the set ones to its case; the CLI builds
// its options from every registered robot's table and refuses a flag the active robot does not
// take, naming the robots that do.

#include <map>
#include <string>
#include <vector>

namespace variplan {

struct FlagSpec {
    std::string name;       ///< without the dashes: "torque-limit"
    std::string help;       ///< one sentence, with its unit and default
    std::string valueName;  ///< "NM"; empty for a switch
};

/// The flags set on the command line: name -> value ("" for a switch).
using FlagValues = std::map<std::string, std::string>;

/// The flag's value as a finite number; throws std::invalid_argument("--name: expected a number, got '...'", or "... is out of a
/// double's range" for a numeral such as 1e400).
double flagNumber(const FlagValues& flags, const std::string& name);
/// The flag's value as an integer in [min, max], or `fallback` when it is not set; throws naming it.
int flagInteger(const FlagValues& flags, const std::string& name, int min, int max, int fallback);
/// True when the flag is set.
inline bool flagSet(const FlagValues& flags, const std::string& name) { return flags.count(name) != 0; }

}  // namespace variplan
