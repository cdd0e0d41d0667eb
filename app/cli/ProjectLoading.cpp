#include "cli/ProjectLoading.h"

#include <cstdio>

namespace variplan::cli {

Project loadProjectToRun(const std::string& nameOrFile)
{
    Project project = loadProject(nameOrFile);
    if (const std::string problems = otherRobotsProblems(project); !problems.empty())
        std::fprintf(stderr, "variplan-cli: warning: %s: not run here, so not checked: %s\n", nameOrFile.c_str(), problems.c_str());
    return project;
}

}  // namespace variplan::cli
