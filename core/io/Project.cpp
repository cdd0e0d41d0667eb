#include "io/Project.h"

#include "io/FileIo.h"
#include "io/JsonReader.h"
#include "io/PlanningScenario.h"
#include "io/HexapodScenario.h"
#include "planning/PkmPlanningRobot.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <cmath>
#include <functional>
#include <stdexcept>

namespace variplan {

namespace {
constexpr const char* kFormat = "variplan-project";

/// Runs a nested reader and prefixes its field names with the section's key.
template <class F>
auto inSection(const std::string& section, F&& read)
{
    const JsonIssueCollector::Section prefix(section + ".");
    try {
        return read();
    } catch (const std::exception& e) {
        throw JsonFieldError(section + "." + e.what());
    }
}

ArmPlanningOptions readArmPlanning(const JsonReader& r)
{
    ArmPlanningOptions o;
    o.intervals = r.integer("intervals", o.intervals, 2, 100000);
    o.passages = r.integer("passages", o.passages, 0, 100000);
    if (r.has("passage_indices")) {
        const QJsonArray a = r.array("passage_indices");
        for (qsizetype i = 0; i < a.size(); ++i) {
            if (!a[i].isDouble() || a[i].toDouble() < 0 || a[i].toDouble() != std::floor(a[i].toDouble()))
                r.fail("passage_indices", "entry " + std::to_string(i) + " is not a path index (an integer >= 0)");
            o.passageIndices.push_back(static_cast<std::size_t>(a[i].toDouble()));
        }
    }
    o.passageTolerance = r.number("passage_tolerance", o.passageTolerance);
    o.torqueLimit = r.number("torque_limit", o.torqueLimit);
    o.u = r.number("u", o.u);
    o.q = r.number("q", o.q);
    o.iota = r.number("iota", o.iota);
    o.hMin = r.number("h_min", o.hMin);
    o.hMax = r.number("h_max", o.hMax);
    o.maxTime = r.number("max_time", o.maxTime);
    o.initialSpeed = r.number("initial_speed", o.initialSpeed);
    o.initialAcceleration = r.number("initial_acceleration", o.initialAcceleration);
    o.maxJointSpeed = r.number("max_joint_speed", o.maxJointSpeed);
    o.maxJointAcceleration = r.number("max_joint_acceleration", o.maxJointAcceleration);
    o.reachabilityOnly = r.boolean("reachability_only", o.reachabilityOnly);
    if (r.has("timing")) try {
        o.timing = armTimingFromString(r.string("timing", toString(o.timing)));
    } catch (const std::invalid_argument& e) {
        r.fail("timing", e.what());
    }
    if (r.has("path_objective")) try {
        o.pathObjective = pathObjectiveFromString(r.string("path_objective", toString(o.pathObjective)));
    } catch (const std::invalid_argument& e) {
        r.fail("path_objective", e.what());
    }
    r.rejectUnknownKeys();
    return o;
}

QJsonObject armPlanningToJson(const ArmPlanningOptions& o)
{
    QJsonArray indices;
    for (std::size_t i : o.passageIndices) indices.append(static_cast<double>(i));
    QJsonObject j{{"intervals", o.intervals}, {"passages", o.passages}, {"passage_tolerance", o.passageTolerance},
                  {"torque_limit", o.torqueLimit}, {"u", o.u}, {"q", o.q}, {"iota", o.iota}, {"h_min", o.hMin},
                  {"h_max", o.hMax}, {"max_time", o.maxTime}, {"initial_speed", o.initialSpeed},
                  {"initial_acceleration", o.initialAcceleration}, {"max_joint_speed", o.maxJointSpeed},
                  {"max_joint_acceleration", o.maxJointAcceleration}, {"timing", QString::fromStdString(toString(o.timing))},
                  {"path_objective", QString::fromStdString(toString(o.pathObjective))}, {"reachability_only", o.reachabilityOnly}};
    if (!indices.isEmpty()) j["passage_indices"] = indices;
    return j;
}

PlannerSettings readPlanner(const JsonReader& r)
{
    PlannerSettings s;
    const std::string solver = r.string("solver", toString(s.solver));
    try {
        s.solver = plannerKindFromString(solver);
    } catch (const std::invalid_argument& e) {
        r.fail("solver", e.what());
    }
    const JsonReader a = r.objectOrEmpty("al");
    AugmentedLagrangianOptions& al = s.al;
    al.initialPenalty = a.number("initial_penalty", al.initialPenalty);
    al.penaltyIncrease = a.number("penalty_increase", al.penaltyIncrease);
    al.maxPenalty = a.number("max_penalty", al.maxPenalty);
    al.feasibilityTolerance = a.number("feasibility_tolerance", al.feasibilityTolerance);
    al.optimalityTolerance = a.number("optimality_tolerance", al.optimalityTolerance);
    al.maxOuterIterations = a.integer("max_outer_iterations", al.maxOuterIterations, -1000000, 1000000);
    al.inner.maxIterations = a.integer("max_inner_iterations", al.inner.maxIterations, -1000000, 100000000);
    al.inner.memory = a.integer("lbfgs_memory", al.inner.memory, -1000, 1000);
    al.stagewiseMaxIterations = a.integer("max_stagewise_iterations", al.stagewiseMaxIterations, -1000000, 100000000);
    al.maxTotalInnerIterations = a.integer("max_total_inner_iterations", al.maxTotalInnerIterations, -1000000, 1000000000);
    al.continuationIntervals = a.integer("continuation_intervals", al.continuationIntervals, -1000000, 100000000);
    const std::string innerName = a.string("inner", toString(al.innerSolver));
    try {
        al.innerSolver = innerSolverFromString(innerName);
    } catch (const std::invalid_argument& e) {
        a.fail("inner", e.what());
    }
    const std::string pre = a.string("preconditioner", toString(al.preconditioner));
    try {
        al.preconditioner = preconditionerFromString(pre);
    } catch (const std::invalid_argument& e) {
        a.fail("preconditioner", e.what());
    }
    a.rejectUnknownKeys();
    const JsonReader i = r.objectOrEmpty("ipopt");
    IpoptOptions& ip = s.ipopt;
    ip.tolerance = i.number("tolerance", ip.tolerance);
    ip.constraintTolerance = i.number("constraint_tolerance", ip.constraintTolerance);
    ip.maxIterations = i.integer("max_iterations", ip.maxIterations, -1000000, 100000000);
    ip.limitedMemoryHessian = i.boolean("limited_memory_hessian", ip.limitedMemoryHessian);
    i.rejectUnknownKeys();
    r.rejectUnknownKeys();
    return s;
}

QJsonObject plannerToJson(const PlannerSettings& s)
{
    const AugmentedLagrangianOptions& al = s.al;
    const IpoptOptions& ip = s.ipopt;
    return {{"solver", QString::fromStdString(toString(s.solver))},
            {"al", QJsonObject{{"initial_penalty", al.initialPenalty}, {"penalty_increase", al.penaltyIncrease},
                               {"max_penalty", al.maxPenalty}, {"feasibility_tolerance", al.feasibilityTolerance},
                               {"optimality_tolerance", al.optimalityTolerance},
                               {"max_outer_iterations", al.maxOuterIterations},
                               {"inner", QString::fromStdString(toString(al.innerSolver))},
                               {"max_stagewise_iterations", al.stagewiseMaxIterations},
                               {"max_total_inner_iterations", al.maxTotalInnerIterations},
                               {"continuation_intervals", al.continuationIntervals},
                               {"max_inner_iterations", al.inner.maxIterations}, {"lbfgs_memory", al.inner.memory},
                               {"preconditioner", QString::fromStdString(toString(al.preconditioner))}}},
            {"ipopt", QJsonObject{{"tolerance", ip.tolerance}, {"constraint_tolerance", ip.constraintTolerance},
                                  {"max_iterations", ip.maxIterations},
                                  {"limited_memory_hessian", ip.limitedMemoryHessian}}}};
}

/// Runs a throwing check whose message starts with its field's key, recording it under prefix + key.
void keyedCheck(ValidationReport& r, const std::string& prefix, const std::function<void()>& check)
{
    try {
        check();
    } catch (const std::invalid_argument& e) {
        const std::string m = e.what();
        r.add(prefix + m.substr(0, m.find_first_of(" :")), prefix + m);
    }
}

}  // namespace

std::string toString(ProjectRobot r)
{
    return r == ProjectRobot::SerialArm ? "serial-arm" : r == ProjectRobot::Pkm ? "planar-pkm" : "gough-stewart";
}
std::string activeCaseName(const Project& p)
{
    switch (p.robot) {
    case ProjectRobot::SerialArm: return p.arm.name;
    case ProjectRobot::Pkm: return p.pkm.name;
    case ProjectRobot::Hexapod: return p.hexapod.name;
    }
    return p.arm.name;
}

int& activeIntervals(Project& p)
{
    switch (p.robot) {
    case ProjectRobot::SerialArm: return p.armPlanning.intervals;
    case ProjectRobot::Pkm: return p.pkm.settings.intervals;
    case ProjectRobot::Hexapod: return p.hexapod.settings.intervals;
    }
    return p.armPlanning.intervals;
}

int activeIntervals(const Project& p)
{
    return activeIntervals(const_cast<Project&>(p));  // the same field, read only
}

std::string toString(PlannerKind k) { return k == PlannerKind::AugmentedLagrangian ? "al" : "ipopt"; }
PlannerKind plannerKindFromString(const std::string& name)
{
    if (name == "al") return PlannerKind::AugmentedLagrangian;
    if (name == "ipopt") return PlannerKind::Ipopt;
    throw std::invalid_argument("unknown planner '" + name + "' (al, ipopt)");
}
std::string toString(AugmentedLagrangianOptions::Preconditioner p)
{
    using P = AugmentedLagrangianOptions::Preconditioner;
    return p == P::Newton ? "newton" : (p == P::Diagonal ? "diagonal" : "none");
}
AugmentedLagrangianOptions::Preconditioner preconditionerFromString(const std::string& name)
{
    using P = AugmentedLagrangianOptions::Preconditioner;
    if (name == "newton") return P::Newton;
    if (name == "diagonal") return P::Diagonal;
    if (name == "none") return P::None;
    throw std::invalid_argument("unknown preconditioner '" + name + "' (newton, diagonal, none)");
}

Project Project::defaults()
{
    Project p = fromScenario(loadScenario("seed000-circle"));
    p.name = "untitled";
    return p;
}

Project Project::fromScenario(const Scenario& s)
{
    Project p;
    p.name = s.name;
    p.description = s.description;
    p.robot = ProjectRobot::SerialArm;
    p.arm = s;
    return p;
}

Project Project::fromPlanningCase(const PlanningCase& c)
{
    Project p;
    p.name = c.name;
    p.robot = ProjectRobot::Pkm;
    p.arm = loadScenario("seed000-circle");
    p.pkm = c;
    return p;
}

Project Project::fromHexapodCase(const HexapodPlanningCase& c)
{
    Project p;
    p.name = c.name;
    p.robot = ProjectRobot::Hexapod;
    p.arm = loadScenario("seed000-circle");
    p.hexapod = c;
    return p;
}

ValidationReport validateProject(const Project& project)
{
    ValidationReport r;
    if (project.robot == ProjectRobot::SerialArm) {
        const Scenario& s = project.arm;
        ValidationReport arm;
        s.arm.collectIssues(arm);
        r.merge(arm, "arm.robot.");
        const PathSpec& p = s.pathSpec;
        if (!(p.size > 0) && (p.type == "square" || p.type == "lozenge" || p.type == "circle"))
            r.add("arm.path.size", "arm.path.size: must be > 0 m");
        if (p.type == "polyline" && p.vertices.size() < 2)
            r.add("arm.path.vertices", "arm.path.vertices: a drawn path needs at least 2 waypoints");
        if (p.type == "line" && (p.from - p.to).norm() == 0.0) r.add("arm.path.to", "arm.path.to: must differ from arm.path.from");
        if (p.type != "csv" && p.type != "polyline" && p.count < 2) r.add("arm.path.points", "arm.path.points: must be >= 2");
        if (p.count > static_cast<std::size_t>(kMaxPathPoints))
            r.add("arm.path.points", "arm.path.points: must be <= " + std::to_string(kMaxPathPoints));
        // These options name their field first in the message ("solver.seed.decrement_factor must be > 1").
        keyedCheck(r, "arm.", [&] { s.seed.validate(); });
        keyedCheck(r, "arm.", [&] { s.newton.validate(); });
        keyedCheck(r, "arm.", [&] { s.trajectory.validate(); });
        ValidationReport planning;
        project.armPlanning.collectIssues(planning);
        r.merge(planning, "arm_planning.");
    } else if (project.robot == ProjectRobot::Hexapod) {
        ValidationReport hexapod;
        project.hexapod.collectIssues(hexapod);
        r.merge(hexapod, "hexapod.");
    } else {
        ValidationReport pkm;
        project.pkm.pkm.collectIssues(pkm);
        r.merge(pkm, "pkm.robot.");
        if (pkm.ok()) {
            const PkmPlanningRobot robot(project.pkm.pkm, project.pkm.settings.type1Margin, project.pkm.settings.type2Margin);
            ValidationReport planning;
            project.pkm.settings.collectIssues(robot, planning);
            r.merge(planning, "pkm.planning.");
        }
    }
    keyedCheck(r, "planner.", [&] { project.planner.al.validate(); });
    keyedCheck(r, "planner.", [&] { project.planner.ipopt.validate(); });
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
            const std::string kind = root.string("robot_kind", "serial-arm");
            if (kind == "serial-arm") p.robot = ProjectRobot::SerialArm;
            else if (kind == "planar-pkm") p.robot = ProjectRobot::Pkm;
            else if (kind == "gough-stewart") p.robot = ProjectRobot::Hexapod;
            else root.fail("robot_kind", "unknown robot kind '" + kind + "' (serial-arm, planar-pkm, gough-stewart)");
            if (root.has("arm")) {
                (void)root.object("arm");  // marks the key as read; the scenario reader checks its inside
                p.arm = inSection("arm", [&] { return scenarioFromJson(json.value("arm").toObject(), false); });
            }
            else p.arm = loadScenario("seed000-circle");
            p.armPlanning = readArmPlanning(root.objectOrEmpty("arm_planning"));
            if (root.has("pkm")) {
                (void)root.object("pkm");
                p.pkm = inSection("pkm", [&] { return planningCaseFromJson(json.value("pkm").toObject(), false); });
            }
            if (root.has("hexapod")) {
                (void)root.object("hexapod");
                p.hexapod = inSection("hexapod", [&] { return hexapodCaseFromJson(json.value("hexapod").toObject(), false); });
            }
            p.planner = readPlanner(root.objectOrEmpty("planner"));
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
                  {"robot_kind", QString::fromStdString(toString(p.robot))},
                  {"arm", scenarioToJson(p.arm)},
                  {"arm_planning", armPlanningToJson(p.armPlanning)},
                  {"pkm", planningCaseToJson(p.pkm)},
                  {"hexapod", hexapodCaseToJson(p.hexapod)},
                  {"planner", plannerToJson(p.planner)}};
    if (!p.results.isEmpty()) j["results"] = p.results;
    return j;
}

std::string projectJsonText(const Project& project)
{
    return QJsonDocument(projectToJson(project)).toJson(QJsonDocument::Indented).toStdString();
}

namespace {
/// The built-in seed001-hexapod or a variplan-hexapod file.
bool isHexapodScenario(const std::string& nameOrFile)
{
    for (const auto& n : hexapodCaseNames())
        if (n == nameOrFile) return true;
    if (!QFile::exists(QString::fromStdString(nameOrFile))) return false;
    try {
        return isHexapodJson(readJsonObjectFile(nameOrFile));
    } catch (const std::exception&) {
        return false;
    }
}
}  // namespace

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
        p.arm.baseDirectory = QFileInfo(QString::fromStdString(nameOrFile)).absolutePath().toStdString();
    } else if (isArmScenario(nameOrFile)) {
        p = Project::fromScenario(loadScenario(nameOrFile));
    } else if (isHexapodScenario(nameOrFile)) {
        p = Project::fromHexapodCase(loadHexapodCase(nameOrFile));
    } else {
        p = Project::fromPlanningCase(loadPlanningCase(nameOrFile));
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
