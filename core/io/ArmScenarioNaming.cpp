#include "io/ArmScenarioNaming.h"

#include "io/TextFormat.h"

#include <QFileInfo>
#include <algorithm>

namespace variplan {

namespace {
/// The same path: the fields its type reads (a shape chosen over a drawn path keeps the vertices).
bool samePath(const PathSpec& a, const PathSpec& b)
{
    if (a.type != b.type || a.count != b.count) return false;
    if (a.type == "polyline") return a.vertices == b.vertices && a.closed == b.closed;
    if (a.type == "csv") return a.file == b.file && a.closed == b.closed;
    if (a.type == "line") return a.from == b.from && a.to == b.to;
    return a.centre == b.centre && a.size == b.size && (a.type != "circle" || a.startAngle == b.startAngle);
}

bool namedByVariPlan(const std::string& name)
{
    const auto& b = builtInArmScenarios();
    if (std::any_of(b.begin(), b.end(), [&](const ArmScenario& s) { return s.name == name; })) return true;
    // The built-ins' former names (files from before 2026-12-23 carry them) and the loader's default.
    const auto& aliases = armScenarioAliases();
    if (name == "untitled" || std::any_of(aliases.begin(), aliases.end(), [&](const auto& a) { return a.first == name; })) return true;
    for (const char* type : {"square", "lozenge", "circle", "line", "drawn"})
        if (name == std::string(type) + " path") return true;
    return name.starts_with("CSV path (") && name.ends_with(")");
}

std::string describe(const PathSpec& p)
{
    const std::string points = p.count > 0 ? format(", %zu points", p.count) : std::string();
    if (p.type == "polyline")
        return format("%zu waypoints drawn in the window%s", p.vertices.size(), p.closed ? ", closed" : "") +
               (p.count > 0 ? format(", resampled to %zu points", p.count) : std::string());
    if (p.type == "csv") return "imported from " + p.file;
    if (p.type == "line")
        return format("a line from (%g, %g) mm to (%g, %g) mm", 1e3 * p.from.x(), 1e3 * p.from.y(), 1e3 * p.to.x(), 1e3 * p.to.y()) + points;
    return format("a %s of %s %g mm centred (%g, %g) mm", p.type.c_str(), p.type == "circle" ? "radius" : "side", 1e3 * p.size,
                  1e3 * p.centre.x(), 1e3 * p.centre.y()) + points;
}
}  // namespace

std::string pathScenarioName(const PathSpec& path)
{
    if (path.type == "polyline") return "drawn path";
    if (path.type == "csv") return "CSV path (" + QFileInfo(QString::fromStdString(path.file)).fileName().toStdString() + ")";
    return path.type + " path";
}

void nameAfterItsPath(ArmScenario& scenario, std::string* projectName)
{
    if (!namedByVariPlan(scenario.name)) return;
    const std::string before = scenario.name;
    const auto builtIn = std::find_if(builtInArmScenarios().begin(), builtInArmScenarios().end(),
                                      [&](const ArmScenario& b) { return samePath(b.pathSpec, scenario.pathSpec); });
    scenario.name = builtIn != builtInArmScenarios().end() ? builtIn->name : pathScenarioName(scenario.pathSpec);
    scenario.description = builtIn != builtInArmScenarios().end() ? builtIn->description : describe(scenario.pathSpec);
    if (projectName && *projectName == before) *projectName = scenario.name;
}

}  // namespace variplan
