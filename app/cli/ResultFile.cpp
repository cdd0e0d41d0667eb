#include "cli/ResultFile.h"

#include "io/FileIo.h"

#include <iostream>

namespace variplan::cli {

std::string resultFileName(const std::string& out, RunOutcome outcome)
{
    if (outcome == RunOutcome::Succeeded || out == "-") return out;
    const char* tag = outcome == RunOutcome::Failed ? ".failed" : ".cancelled";
    const std::size_t slash = out.find_last_of('/');
    const std::size_t dot = out.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash) || dot == slash + 1) return out + tag;
    return out.substr(0, dot) + tag + out.substr(dot);
}

std::string writeResult(const std::string& out, const std::string& text, RunOutcome outcome)
{
    if (out == "-") {
        std::cout << text;
        return "stdout";
    }
    const std::string file = resultFileName(out, outcome);
    writeFileAtomically(file, text);
    return file;
}

}  // namespace variplan::cli
