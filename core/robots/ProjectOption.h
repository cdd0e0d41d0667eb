#pragma once
// A boolean or enumerated option of the project document with all its legal values: the option
// matrix (tests/test_option_matrix.cpp) switches each one on the built-in scenario of each robot
// and plans with every solver, and the option fuzz target draws documents from them. Each robot
// declares its own (RobotCase::options); project/ProjectOptions adds the planner's.

#include <QJsonValue>
#include <string>
#include <utility>
#include <vector>

namespace variplan {

struct ProjectOption {
    std::string key;                 ///< dot path in a variplan-project document ("planar-pkm.robot.friction.enabled")
    std::vector<QJsonValue> values;  ///< every legal value, the default among them
    /// Fields that must be set too for the option to take effect (delta_form counts only with delta > 0,
    /// the preconditioner only with the L-BFGS inner loop).
    std::vector<std::pair<std::string, QJsonValue>> alongside = {};
    /// A property of the robot's model (actuator, friction): the matrix also switches all of these on together.
    bool physical = false;
};

/// A boolean or string field of the format that is not an option in this sense, with the reason.
using OptionExemption = std::pair<std::string, std::string>;

/// JSON string values from C strings ({"adaptive-gain", "newton"}).
std::vector<QJsonValue> optionNames(std::initializer_list<const char*> names);
/// {false, true}.
const std::vector<QJsonValue>& booleanOption();

}  // namespace variplan
