#pragma once
// Every boolean and enumerated option of the project document, with all its legal values, per
// robot: the option matrix (tests/test_option_matrix.cpp) switches each one on the built-in
// scenario of each robot it applies to and plans with every solver, and the option fuzz target
// (tests/fuzz) draws documents from them. Declaring an option here is what puts it under test;
// the matrix's completeness check fails when the project format holds a boolean or a named choice
// that is not declared (or listed in projectOptionExemptions() with its reason).

#include "io/Project.h"

#include <QJsonObject>
#include <QJsonValue>
#include <string>
#include <utility>
#include <vector>

namespace variplan {

struct ProjectOption {
    std::string key;                 ///< dot path in a variplan-project document ("pkm.robot.friction.enabled")
    std::vector<QJsonValue> values;  ///< every legal value, the default among them
    /// Fields that must be set too for the option to take effect (delta_form counts only with delta > 0,
    /// the preconditioner only with the L-BFGS inner loop).
    std::vector<std::pair<std::string, QJsonValue>> alongside;
    /// A property of the robot's model (actuator, friction): the matrix also switches all of these on together.
    bool physical = false;
};

/// The options of a project whose active robot is `robot`: that robot's section and the planner's.
std::vector<ProjectOption> projectOptions(ProjectRobot robot);

/// Boolean or string fields of the format that are not options in this sense, with the reason
/// ("name": free text); dot paths, "*" standing for any array index.
const std::vector<std::pair<std::string, std::string>>& projectOptionExemptions();

/// `json` with the field at dot path `key` set to `value` (array elements by index: "passages.0.sample").
/// Throws std::invalid_argument when a parent along the path is missing or of another type.
QJsonObject withField(QJsonObject json, const std::string& key, const QJsonValue& value);

}  // namespace variplan
