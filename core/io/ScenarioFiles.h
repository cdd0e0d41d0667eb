#pragma once
// Loading and saving a robot's single-robot scenario file, the same for every format: a built-in
// name or a file (errors as ScenarioError naming the file or listing the built-ins), and atomic
// saves (QSaveFile: a failed save leaves the previous file as it was).

#include "io/ArmScenario.h"
#include "io/FileIo.h"

#include <QFile>
#include <QJsonObject>
#include <string>
#include <utility>
#include <vector>

namespace variplan {

/// (alias, name): a built-in's former name.
using BuiltInAliases = std::vector<std::pair<std::string, std::string>>;

/// `builtIn(name)` for one of `names` or their `aliases`, else `fromJson` of the file; `what` names
/// the format in messages ("planning scenario").
template <class BuiltIn, class FromJson>
auto loadBuiltInOrFile(const std::string& what, const std::string& nameOrFile, const std::vector<std::string>& names,
                       const BuiltInAliases& aliases, BuiltIn&& builtIn, FromJson&& fromJson) -> decltype(builtIn(nameOrFile))
{
    for (const auto& [alias, name] : aliases)
        if (alias == nameOrFile) return builtIn(name);
    std::string list;
    for (const auto& n : names) {
        if (n == nameOrFile) return builtIn(n);
        list += (list.empty() ? "" : ", ") + n;
    }
    if (!QFile::exists(QString::fromStdString(nameOrFile)))
        throw ScenarioError(what + " '" + nameOrFile + "': no such file and no built-in of that name (built-ins: " + list + ")");
    try {
        return fromJson(readJsonObjectFile(nameOrFile));
    } catch (const FileFormatError& e) {
        throw ScenarioError(e.what());
    } catch (const std::exception& e) {
        throw ScenarioError(nameOrFile + ": " + e.what());
    }
}

/// Writes the scenario as indented JSON, atomically. Throws ScenarioError.
void saveScenarioJson(const QJsonObject& json, const std::string& fileName);

}  // namespace variplan
