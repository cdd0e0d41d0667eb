#include "cli/ProjectLoading.h"

#include <cstdio>

namespace variplan::cli {

Project loadProjectToRun(const std::string& nameOrFile)
{
    Project project = loadProject(nameOrFile);
    warnOfOtherRobots(project, nameOrFile);
    return project;
}

void warnOfOtherRobots(const Project& project, const std::string& nameOrFile, const std::string& run)
{
    if (const std::string problems = otherRobotsProblems(project, run); !problems.empty())
        std::fprintf(stderr, "variplan-cli: warning: %s: not run here, so not checked: %s\n", nameOrFile.c_str(), problems.c_str());
}

}  // namespace variplan::cli
