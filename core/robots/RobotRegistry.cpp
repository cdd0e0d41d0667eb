#include "robots/RobotRegistry.h"

#include "io/FileIo.h"
#include "io/FiveBarScenario.h"
#include "io/GoughStewartScenario.h"
#include "io/PlanarPkmScenario.h"
#include "io/ArmScenario.h"
#include "robots/FiveBarCase.h"
#include "robots/GoughStewartCase.h"
#include "robots/PlanarPkmCase.h"
#include "robots/SerialArmCase.h"

#include <QFile>
#include <algorithm>

namespace variplan {

const std::vector<RegisteredRobot>& registeredRobots()
{
    static const std::vector<RegisteredRobot> robots{
        {SerialArmCase::kKind, "variplan-serial-arm", "variplan-scenario", [] { return std::make_unique<SerialArmCase>(); },
         armScenarioNames, [] { return armScenarioAliases(); }, [](const std::string& n) { return std::make_unique<SerialArmCase>(loadArmScenario(n)); },
         [](const RobotCase& c, const std::string& f) { saveArmScenarioFile(static_cast<const SerialArmCase&>(c).scenario, f); }},
        {PlanarPkmCase::kKind, "variplan-planar-pkm", "variplan-planning", [] { return std::make_unique<PlanarPkmCase>(); },
         seed001CaseNames, [] { return seed001CaseAliases(); }, [](const std::string& n) { return std::make_unique<PlanarPkmCase>(loadPlanarPkmCase(n)); },
         [](const RobotCase& c, const std::string& f) { savePlanarPkmCaseFile(static_cast<const PlanarPkmCase&>(c), f); }},
        {GoughStewartCase::kKind, "variplan-gough-stewart", "variplan-hexapod", [] { return std::make_unique<GoughStewartCase>(); },
         goughStewartCaseNames, [] { return goughStewartCaseAliases(); }, [](const std::string& n) { return std::make_unique<GoughStewartCase>(loadGoughStewartCase(n)); },
         [](const RobotCase& c, const std::string& f) { saveGoughStewartCaseFile(static_cast<const GoughStewartCase&>(c), f); }},
        {FiveBarCase::kKind, "variplan-five-bar", "", [] { return std::make_unique<FiveBarCase>(); },
         fiveBarCaseNames, [] { return std::vector<std::pair<std::string, std::string>>{}; }, [](const std::string& n) { return std::make_unique<FiveBarCase>(loadFiveBarCase(n)); },
         [](const RobotCase& c, const std::string& f) { saveFiveBarCaseFile(static_cast<const FiveBarCase&>(c), f); }},
    };
    return robots;
}

const RegisteredRobot* findRobot(const std::string& kind)
{
    for (const RegisteredRobot& r : registeredRobots())
        if (r.kind == kind) return &r;
    return nullptr;
}

const RegisteredRobot* robotWithBuiltIn(const std::string& name)
{
    for (const RegisteredRobot& r : registeredRobots()) {
        for (const std::string& n : r.builtInNames())
            if (n == name) return &r;
        for (const auto& alias : r.builtInAliases())
            if (alias.first == name) return &r;
    }
    return nullptr;
}

std::string robotKindList()
{
    std::string out;
    for (const RegisteredRobot& r : registeredRobots()) out += (out.empty() ? "" : ", ") + r.kind;
    return out;
}

std::unique_ptr<RobotCase> loadRobotCase(const std::string& nameOrFile)
{
    if (const RegisteredRobot* r = robotWithBuiltIn(nameOrFile)) return r->load(nameOrFile);
    std::string builtIns;
    for (const RegisteredRobot& r : registeredRobots())
        for (const std::string& n : r.builtInNames()) builtIns += (builtIns.empty() ? "" : ", ") + n;
    if (!QFile::exists(QString::fromStdString(nameOrFile)))
        throw ScenarioError("scenario '" + nameOrFile + "': no such file and no built-in of that name (built-ins: " + builtIns + ")");
    QJsonObject json;
    try {
        json = readJsonObjectFile(nameOrFile);
    } catch (const std::exception& e) {
        throw ScenarioError(e.what());
    }
    const std::string format = json.value("format").toString().toStdString();
    std::string formats;
    for (const RegisteredRobot& r : registeredRobots()) {
        if (r.fileFormat == format || (!r.formerFileFormat.empty() && r.formerFileFormat == format)) return r.load(nameOrFile);
        formats += (formats.empty() ? "\"" : "\", \"") + r.fileFormat;
    }
    throw ScenarioError(nameOrFile + ": format: expected " + formats + "\" or \"variplan-project\"" +
                        (format.empty() ? "" : ", got \"" + format + "\""));
}

}  // namespace variplan
