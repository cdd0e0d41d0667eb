#pragma once
// The robots VariPlan knows, in the order the window and the help list them. Adding a robot is
// writing its RobotCase and one line in RobotRegistry.cpp; the project document, the CLI, the
// batch job, the studies and the tests find it here.

#include "robots/RobotCase.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace variplan {

struct RegisteredRobot {
    std::string kind;        ///< RobotCase::kind(): the document's robot_kind
    std::string fileFormat;  ///< its single-robot file format ("variplan-" + kind), which opens as a project of it
    std::string formerFileFormat;  ///< the format's name before it was the kind's ("variplan-scenario"), still read; "" if none
    std::function<std::unique_ptr<RobotCase>()> makeDefault;     ///< its default case (a built-in)
    std::function<std::vector<std::string>()> builtInNames;      ///< "arm-circle", ...
    /// (alias, name): the built-ins' former names ("seed000-circle" for "arm-circle"), still loaded.
    std::function<std::vector<std::pair<std::string, std::string>>()> builtInAliases;
    /// One of its built-ins or a file of its format; throws ScenarioError naming the file and field.
    std::function<std::unique_ptr<RobotCase>(const std::string& nameOrFile)> load;
    /// Writes a case of it as a file of its format (export-scenario); throws ScenarioError.
    std::function<void(const RobotCase& robotCase, const std::string& fileName)> saveFile;
};

const std::vector<RegisteredRobot>& registeredRobots();
/// The robot of that kind; null when none is registered.
const RegisteredRobot* findRobot(const std::string& kind);
/// "serial-arm, planar-pkm, gough-stewart".
std::string robotKindList();

/// The case a built-in name or a single-robot file describes (a project file is the project's
/// business). Throws ScenarioError: no such file or built-in (listing them), an unreadable file, a
/// format of no robot, or the robot's own field errors.
std::unique_ptr<RobotCase> loadRobotCase(const std::string& nameOrFile);

/// The robot one of whose built-ins is `name` or has it as an alias; null when none.
const RegisteredRobot* robotWithBuiltIn(const std::string& name);

}  // namespace variplan
