#pragma once
// The robots' command-line overrides (RobotCase::flags), shared by `plan` and `study`: one option
// per flag any registered robot declares, and the set ones applied to the active robot, which
// refuses a flag it does not take by naming the robots that do.

#include "project/Project.h"

#include <QCommandLineOption>
#include <QCommandLineParser>
#include <QList>
#include <initializer_list>

namespace variplan::cli {

/// Every registered robot's flags, once each, leaving out the command's own (`commandFlags`).
/// Every registered robot with its built-in scenarios and its file format, one per line
/// ("  the planar PKM: seed001-line, seed001-passage or a variplan-planar-pkm file"): the help of the
/// commands that take a SCENARIO.
std::string robotScenarioHelp();
QList<QCommandLineOption> robotFlagOptions(std::initializer_list<const char*> commandFlags);
/// Applies the robot flags set on the command line to the project's active robot. The command's own
/// flags that are set are handed along (a robot may refuse a combination: the arm along its path
/// takes no --intervals). Throws CliError naming the flag.
void applyRobotFlags(const QCommandLineParser& parser, Project& project, std::initializer_list<const char*> commandFlags);

}  // namespace variplan::cli
