#pragma once
// Every boolean and enumerated option of the project document, with all its legal values, per
// robot: the active robot's own (RobotCase::options) and the planner's. The option matrix
// (tests/test_option_matrix.cpp) switches each one on the built-in scenario of each robot it
// applies to and plans with every solver, and the option fuzz target (tests/fuzz) draws documents
// from them. Declaring an option is what puts it under test; the matrix's completeness check fails
// when the format holds a boolean or a named choice that is not declared (or exempted with its reason).

#include "project/Project.h"
#include "robots/ProjectOption.h"

#include <QJsonObject>
#include <QJsonValue>
#include <string>
#include <utility>
#include <vector>

namespace variplan {

/// The options of a project whose active robot is `robot`: that robot's sections' and the planner's.
std::vector<ProjectOption> projectOptions(const RobotCase& robot);

/// Boolean or string fields of the format that are not options in this sense, with the reason
/// ("name": free text), every registered robot's included; dot paths, "*" standing for any array index.
const std::vector<OptionExemption>& projectOptionExemptions();

/// `json` with the field at dot path `key` set to `value` (array elements by index: "passages.0.sample").
/// Throws std::invalid_argument when a parent along the path is missing or of another type.
QJsonObject withField(QJsonObject json, const std::string& key, const QJsonValue& value);

}  // namespace variplan
