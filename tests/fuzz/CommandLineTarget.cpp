// Fuzz target: variplan-cli's command line (every command's options, their values, the scenario
// named and the flags applied to it), checked as the program checks it before it runs anything:
// cli::checkCommandLine solves, plans and writes nothing. One argument per line of the input.

#include "FuzzChecks.h"

#include "cli/CommandLine.h"

#include <QStringList>

namespace variplan::fuzz {

bool fuzzCommandLine(std::string_view input)
{
    QStringList arguments{"variplan-cli"};
    std::size_t begin = 0;
    while (begin <= input.size() && arguments.size() < 64) {
        const std::size_t end = std::min(input.find('\n', begin), input.size());
        arguments << QString::fromUtf8(input.data() + begin, static_cast<qsizetype>(end - begin));
        begin = end + 1;
    }
    return accepts([&] { cli::checkCommandLine(arguments); });
}

}  // namespace variplan::fuzz
