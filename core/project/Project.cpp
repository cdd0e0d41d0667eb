#include "project/Project.h"

#include "io/FileIo.h"
#include "io/JsonReader.h"
#include "robots/RobotRegistry.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QRegularExpression>
#include <algorithm>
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
    // Its own, not its first robot's: a new project saved with the five-bar active described the arm's circle.
    p.description.clear();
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

ValidationReport validateOtherRobots(const Project& project, const std::string& run)
{
    const std::string kind = run.empty() ? project.activeKind() : run;
    ValidationReport r;
    for (const auto& c : project.cases())
        if (c->kind() != kind) c->validate(r);
    return r;
}

std::string otherRobotsProblems(const Project& project, const std::string& run)
{
    const ValidationReport r = validateOtherRobots(project, run);
    if (r.ok()) return {};
    // The robot the first problem is of: its key starts with one of the robot's sections.
    std::string robot;
    for (const auto& c : project.cases())
        for (const std::string& section : c->sections())
            if (robot.empty() && r.issues().front().key.rfind(section + ".", 0) == 0) robot = c->title();
    const std::size_t more = r.issues().size() - 1;
    return (robot.empty() ? std::string() : robot + ": ") + r.issues().front().message +
           (more == 0 ? std::string() : " (and " + std::to_string(more) + " more in the robots not run)");
}

const std::vector<std::pair<std::string, std::string>>& formerSectionNames()
{
    // Once: the robots' cases are built for it (their default cases read built-in files).
    static const std::vector<std::pair<std::string, std::string>> names = [] {
        std::vector<std::pair<std::string, std::string>> out;
        const Project robots;
        for (const auto& c : robots.cases()) {
            const std::vector<std::string> now = c->sections(), before = c->formerSections();
            for (std::size_t i = 0; i < std::min(now.size(), before.size()); ++i) out.emplace_back(before[i], now[i]);
        }
        // Longest current name first: a section named after another with a suffix is replaced before it.
        std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.second.size() > b.second.size(); });
        return out;
    }();
    return names;
}

namespace {
/// A version 1 document with its robots' sections under their current names.
QJsonObject withCurrentSectionNames(const QJsonObject& json)
{
    QJsonObject out = json;
    for (const auto& [before, now] : formerSectionNames()) {
        const QString from = QString::fromStdString(before), to = QString::fromStdString(now);
        if (out.contains(from) && !out.contains(to)) {
            out.insert(to, out.value(from));
            out.remove(from);
        }
    }
    return out;
}

/// An error message about a version 1 document, with the sections named as that file names them.
std::string withFormerSectionNames(const std::string& message)
{
    QString text = QString::fromStdString(message);
    for (const auto& [before, now] : formerSectionNames())
        text.replace(QRegularExpression("(?<![\\w-])" + QRegularExpression::escape(QString::fromStdString(now)) + "(?=[.:\\[])"),
                     QString::fromStdString(before));
    return text.toStdString();
}
}  // namespace

Project projectFromJson(const QJsonObject& json)
{
    try {
        // Type errors and unknown fields are listed together.
        return readCollectingIssues([&](JsonIssueCollector& issues) {
            const JsonReader header(json, "");
            if (header.string("format") != kFormat) header.fail("format", std::string("expected \"") + kFormat + "\"");
            const int version = header.integer("version", -1, -1, 1000000);
            if (version != 1 && version != Project::kVersion) header.fail("version", "this build reads versions 1 and 2");
            Project p;
            const QJsonObject document = version == 1 ? withCurrentSectionNames(json) : json;
            JsonReader root(document, "");
            (void)root.string("format");
            (void)root.integer("version", -1, -1, 1000000);
            p.name = root.string("name", p.name);
            p.description = root.string("description", "");
            const std::string kind = root.string("robot_kind", registeredRobots().front().kind);
            if (!findRobot(kind)) root.fail("robot_kind", "unknown robot kind '" + kind + "' (" + robotKindList() + ")");
            p.activate(kind);
            for (auto& c : p.cases()) c->readSections(root, document);
            p.planner = plannerSettingsFromJson(root.objectOrEmpty("planner"));
            p.results = root.has("results") ? document.value("results").toObject() : QJsonObject();
            (void)root.objectOrEmpty("results");
            root.rejectUnknownKeys();
            issues.throwIfAny();
            return p;
        });
    } catch (const std::exception& e) {
        // A version 1 file is told of its fields by the names it has.
        const std::string text = json.value("version").toInt() == 1 ? withFormerSectionNames(e.what()) : std::string(e.what());
        throw ScenarioError(text);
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
    Project p = readProject(nameOrFile);
    if (const ValidationReport r = validateProject(p); !r.ok()) throw ScenarioError(nameOrFile + ": " + r.text());
    return p;
}

Project readProject(const std::string& nameOrFile)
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
