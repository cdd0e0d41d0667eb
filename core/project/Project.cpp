#include "project/Project.h"

#include "io/FileIo.h"
#include "io/JsonReader.h"
#include "robots/RobotRegistry.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <stdexcept>

namespace variplan {

namespace {
constexpr const char* kFormat = "variplan-project";
}  // namespace

Project::Project()
{
    for (const RegisteredRobot& r : registeredRobots()) cases_.push_back(r.makeDefault());
}

Project::Project(const Project& other)
    : name(other.name), description(other.description), planner(other.planner), results(other.results), active_(other.active_)
{
    for (const auto& c : other.cases_) cases_.push_back(c->clone());
}

Project& Project::operator=(const Project& other)
{
    if (this != &other) {
        Project copy(other);
        *this = std::move(copy);
    }
    return *this;
}

Project::~Project() = default;

Project Project::defaults()
{
    Project p = of(registeredRobots().front().makeDefault());
    p.name = "untitled";
    return p;
}

Project Project::of(std::unique_ptr<RobotCase> c)
{
    Project p;
    p.name = c->caseName();
    p.description = c->caseDescription();
    const std::string kind = c->kind();
    p.setCase(std::move(c));
    p.activate(kind);
    return p;
}

void Project::activate(const std::string& kind)
{
    for (std::size_t i = 0; i < cases_.size(); ++i)
        if (cases_[i]->kind() == kind) {
            active_ = i;
            return;
        }
    throw std::invalid_argument("unknown robot kind '" + kind + "' (" + robotKindList() + ")");
}

RobotCase& Project::robotCase(const std::string& kind)
{
    return const_cast<RobotCase&>(static_cast<const Project&>(*this).robotCase(kind));
}

const RobotCase& Project::robotCase(const std::string& kind) const
{
    for (const auto& c : cases_)
        if (c->kind() == kind) return *c;
    throw std::invalid_argument("unknown robot kind '" + kind + "' (" + robotKindList() + ")");
}

void Project::setCase(std::unique_ptr<RobotCase> c)
{
    for (auto& existing : cases_)
        if (existing->kind() == c->kind()) {
            existing = std::move(c);
            return;
        }
    throw std::invalid_argument("unknown robot kind '" + c->kind() + "' (" + robotKindList() + ")");
}

ValidationReport validateProject(const Project& project)
{
    ValidationReport r;
    project.active().validate(r);
    r.addThrown("planner.", [&] { project.planner.al.validate(); });
    r.addThrown("planner.", [&] { project.planner.interiorPoint.validate(); });
    r.addThrown("planner.", [&] { project.planner.ipopt.validate(); });
    return r;
}

Project projectFromJson(const QJsonObject& json)
{
    try {
        // Type errors and unknown fields are listed together.
        return readCollectingIssues([&](JsonIssueCollector& issues) {
            JsonReader root(json, "");
            if (root.string("format") != kFormat) root.fail("format", std::string("expected \"") + kFormat + "\"");
            const int version = root.integer("version", -1, -1, 1000000);
            if (version != Project::kVersion) root.fail("version", "this build reads version 1");
            Project p;
            p.name = root.string("name", p.name);
            p.description = root.string("description", "");
            const std::string kind = root.string("robot_kind", registeredRobots().front().kind);
            if (!findRobot(kind)) root.fail("robot_kind", "unknown robot kind '" + kind + "' (" + robotKindList() + ")");
            p.activate(kind);
            for (auto& c : p.cases()) c->readSections(root, json);
            p.planner = plannerSettingsFromJson(root.objectOrEmpty("planner"));
            p.results = root.has("results") ? json.value("results").toObject() : QJsonObject();
            (void)root.objectOrEmpty("results");
            root.rejectUnknownKeys();
            issues.throwIfAny();
            return p;
        });
    } catch (const ScenarioError& e) {
        throw;
    } catch (const std::exception& e) {
        throw ScenarioError(e.what());
    }
}

QJsonObject projectToJson(const Project& p)
{
    QJsonObject j{{"format", kFormat},
                  {"version", Project::kVersion},
                  {"name", QString::fromStdString(p.name)},
                  {"description", QString::fromStdString(p.description)},
                  {"robot_kind", QString::fromStdString(p.activeKind())},
                  {"planner", plannerSettingsToJson(p.planner)}};
    for (const auto& c : p.cases()) c->writeSections(j);
    if (!p.results.isEmpty()) j["results"] = p.results;
    return j;
}

std::string projectJsonText(const Project& project)
{
    return QJsonDocument(projectToJson(project)).toJson(QJsonDocument::Indented).toStdString();
}

bool isProjectFile(const std::string& fileName)
{
    if (!QFile::exists(QString::fromStdString(fileName))) return false;
    try {
        return readJsonObjectFile(fileName).value("format").toString() == kFormat;
    } catch (const std::exception&) {
        return false;
    }
}

Project loadProject(const std::string& nameOrFile)
{
    Project p;
    if (isProjectFile(nameOrFile)) {
        try {
            p = projectFromJson(readJsonObjectFile(nameOrFile));
        } catch (const FileFormatError& e) {
            throw ScenarioError(e.what());
        } catch (const std::exception& e) {
            throw ScenarioError(nameOrFile + ": " + e.what());
        }
        const std::string folder = QFileInfo(QString::fromStdString(nameOrFile)).absolutePath().toStdString();
        for (auto& c : p.cases()) c->setBaseDirectory(folder);
    } else {
        p = Project::of(loadRobotCase(nameOrFile));
    }
    if (const ValidationReport r = validateProject(p); !r.ok()) throw ScenarioError(nameOrFile + ": " + r.text());
    return p;
}

void saveProjectFile(const Project& project, const std::string& fileName)
{
    try {
        writeFileAtomically(fileName, projectJsonText(project));
    } catch (const FileFormatError& e) {
        throw ScenarioError(e.what());
    }
}

}  // namespace variplan
