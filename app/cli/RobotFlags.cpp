#include "cli/RobotFlags.h"

#include "cli/CliError.h"
#include "robots/RobotRegistry.h"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace variplan::cli {

namespace {
struct DeclaredFlag {
    FlagSpec spec;                     ///< the first declaration; helps that differ are joined
    std::vector<std::string> robots;   ///< the titles of the robots that take it
};

/// Every registered robot's flags in the registry's order, first declarations first (collected
/// once: each robot's default case is built to ask it).
const std::vector<DeclaredFlag>& declaredFlags()
{
    static const std::vector<DeclaredFlag> flags = [] {
        std::vector<DeclaredFlag> out;
        for (const RegisteredRobot& r : registeredRobots()) {
            const std::unique_ptr<RobotCase> robot = r.makeDefault();
            for (const FlagSpec& f : robot->flags()) {
                auto it = std::find_if(out.begin(), out.end(), [&](const DeclaredFlag& d) { return d.spec.name == f.name; });
                if (it == out.end()) {
                    out.push_back({f, {robot->title()}});
                    continue;
                }
                it->robots.push_back(robot->title());
                if (it->spec.help.find(f.help) == std::string::npos) it->spec.help += "\n" + f.help;
            }
        }
        return out;
    }();
    return flags;
}

bool isOneOf(const std::string& name, std::initializer_list<const char*> list)
{
    return std::any_of(list.begin(), list.end(), [&](const char* n) { return name == n; });
}

/// "the planar PKM and the Gough-Stewart platform".
std::string joined(const std::vector<std::string>& titles)
{
    std::string out;
    for (std::size_t i = 0; i < titles.size(); ++i) out += (i == 0 ? "" : i + 1 == titles.size() ? " and " : ", ") + titles[i];
    return out;
}
}  // namespace

std::string robotScenarioHelp()
{
    std::string out;
    for (const RegisteredRobot& r : registeredRobots()) {
        const std::vector<std::string> names = r.builtInNames();
        std::string list;
        for (std::size_t i = 0; i < names.size(); ++i) list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
        out += "  " + r.makeDefault()->title() + ": " + list + (names.empty() ? "a " : ", or a ") + r.fileFormat + " file\n";
    }
    return out;
}

QList<QCommandLineOption> robotFlagOptions(std::initializer_list<const char*> commandFlags)
{
    QList<QCommandLineOption> out;
    for (const DeclaredFlag& d : declaredFlags()) {
        if (isOneOf(d.spec.name, commandFlags)) continue;
        const QString name = QString::fromStdString(d.spec.name), help = QString::fromStdString(d.spec.help);
        if (d.spec.valueName.empty()) out.append(QCommandLineOption(name, help));
        else out.append(QCommandLineOption(name, help, QString::fromStdString(d.spec.valueName)));
    }
    return out;
}

void applyRobotFlags(const QCommandLineParser& p, Project& project, std::initializer_list<const char*> commandFlags)
{
    RobotCase& robot = project.active();
    const std::vector<FlagSpec> own = robot.flags();
    FlagValues set;
    for (const DeclaredFlag& d : declaredFlags()) {
        const QString name = QString::fromStdString(d.spec.name);
        if (isOneOf(d.spec.name, commandFlags) || !p.isSet(name)) continue;
        if (std::none_of(own.begin(), own.end(), [&](const FlagSpec& f) { return f.name == d.spec.name; }))
            throw CliError("--" + d.spec.name + ": applies to " + joined(d.robots) + " only, not to " + robot.title());
        set[d.spec.name] = p.value(name).toStdString();
    }
    FlagValues presence;
    for (const char* flag : commandFlags)  // only their presence matters to a robot
        if (p.isSet(flag)) presence[flag] = "";
    const Project before = project;
    FlagValues all = set;
    all.insert(presence.begin(), presence.end());
    try {
        robot.applyFlags(all);
    } catch (const std::invalid_argument& e) {
        throw CliError(e.what());
    }
    // A value out of range that a flag set is named by the flag ("--iota -1: ... must be >= 0"; it
    // named the project's key alone, which the user never typed): each flag applied alone finds it.
    if (validateProject(project).ok()) return;
    const ValidationReport had = validateProject(before);
    for (const auto& [name, value] : set) {
        Project alone = before;
        FlagValues one = presence;
        one[name] = value;
        alone.active().applyFlags(one);
        const ValidationReport found = validateProject(alone);
        for (const FieldIssue& issue : found.issues())
            if (std::none_of(had.issues().begin(), had.issues().end(), [&](const FieldIssue& i) { return i.key == issue.key; }))
                throw CliError("--" + name + " " + value + ": " + issue.message);
    }
}

}  // namespace variplan::cli
