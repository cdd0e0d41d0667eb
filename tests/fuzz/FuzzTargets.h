#pragma once
// The fuzz targets: every loader of a file a user can hand VariPlan (scenario, planning scenario,
// hexapod scenario and project JSON, path and joint CSV) and the command line of variplan-cli.
// Each takes raw bytes and must either accept them or reject them with the error a user is shown
// (ScenarioError, FileFormatError, JsonFieldError, std::invalid_argument, CliError). Anything else
// -- a crash, a sanitizer report, another exception, a hang -- is a bug. What a target accepts it
// also checks: the document saved again loads again into the same document (what the window and
// the CLI rely on when they save), and the work it describes can start (paths build, the
// planner's initial solution evaluates). The same functions run under libFuzzer (FuzzerEntry.cpp,
// built with -DVARIPLAN_BUILD_FUZZERS=ON and clang) and in the normal test suite over their seeds
// and every crash found so far (test_fuzz_regressions).

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace variplan::fuzz {

/// A property a target checks did not hold for an input it accepted: a bug, never a bad input.
class PropertyViolation : public std::logic_error {
public:
    using std::logic_error::logic_error;
};

bool fuzzScenarioJson(std::string_view input);
bool fuzzPlanningScenarioJson(std::string_view input);
bool fuzzHexapodScenarioJson(std::string_view input);
bool fuzzProjectJson(std::string_view input);
bool fuzzPathCsv(std::string_view input);
bool fuzzJointCsv(std::string_view input);
/// Each returns whether it accepted the input (false: rejected cleanly); a finding throws.
/// The input is one argument per line, the program name left out ("plan\nseed001-line\n--intervals\n5").
bool fuzzCommandLine(std::string_view input);
/// The input is a stream of choices (robot, every declared option, parameters in their ranges,
/// solver): a legal project, planned at small N; true unless the IK did not converge.
bool fuzzLegalOptions(std::string_view input);

struct FuzzTarget {
    const char* name;  ///< the fuzzer's name without "fuzz_": scenario-json, ..., command-line
    bool (*run)(std::string_view input);  ///< true: the input was accepted
};
const std::vector<FuzzTarget>& fuzzTargets();

/// A seed input: a file name and its bytes.
struct SeedInput {
    std::string name;
    std::string bytes;
};
/// Valid inputs for a target, written by the project's own writers (every built-in scenario, a
/// project per robot, a small solve's joints CSV, ...), so the seeds follow the formats as they change.
std::vector<SeedInput> seedInputs(std::string_view target);

}  // namespace variplan::fuzz
