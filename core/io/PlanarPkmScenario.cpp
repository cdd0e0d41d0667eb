#include "io/PlanarPkmScenario.h"

#include "planning/PlanarPkmPlanningRobot.h"

#include "io/ActuatorJson.h"
#include "io/FileIo.h"
#include "io/ScenarioFiles.h"
#include "io/JsonReader.h"
#include "io/ArmScenario.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

namespace variplan {

namespace {
constexpr const char* kFormat = "variplan-planar-pkm";
constexpr const char* kFormerFormat = "variplan-planning";  // its name before 2026-12-23, still read

QJsonArray pair(double a, double b) { return QJsonArray{a, b}; }
QJsonArray matrix(const Eigen::Matrix2d& m) { return QJsonArray{pair(m(0, 0), m(0, 1)), pair(m(1, 0), m(1, 1))}; }

Eigen::Matrix2d readMatrix(const JsonReader& r, const char* key, const Eigen::Matrix2d& fallback)
{
    if (!r.has(key)) { (void)r.objectOrEmpty(key); return fallback; }
    const QJsonArray rows = r.array(key);
    Eigen::Matrix2d m;
    if (rows.size() != 2) r.fail(key, "expected [[a, b], [c, d]]");
    for (int i = 0; i < 2; ++i) {
        const QJsonArray row = rows[i].toArray();
        if (row.size() != 2 || !row[0].isDouble() || !row[1].isDouble()) r.fail(key, "expected [[a, b], [c, d]]");
        m(i, 0) = row[0].toDouble();
        m(i, 1) = row[1].toDouble();
    }
    return m;
}

PlanarPkm readPkm(const JsonReader& r)
{
    PlanarPkm p;
    const std::string type = r.string("type", "planar-pkm");
    if (type != "planar-pkm") r.fail("type", "unknown robot type '" + type + "' (planar-pkm)");
    p.name = r.string("name", p.name);
    p.baseHalfWidth = r.number("R", p.baseHalfWidth);
    p.platformHalfWidth = r.number("r", p.platformHalfWidth);
    p.legLength = r.number("L", p.legLength);
    p.endEffectorMass = r.number("end_effector_mass", p.endEffectorMass);
    p.legMass = r.number("leg_mass", p.legMass);
    p.sliderMass = r.number("slider_mass", p.sliderMass);
    p.gravity = r.number("gravity", p.gravity);
    readActuator(r, p.actuator);
    readFriction(r, p.friction);
    const JsonReader w = r.objectOrEmpty("workspace");
    p.workspace.xMin = w.number("x_min", p.workspace.xMin);
    p.workspace.xMax = w.number("x_max", p.workspace.xMax);
    p.workspace.yMin = w.number("y_min", p.workspace.yMin);
    p.workspace.yMax = w.number("y_max", p.workspace.yMax);
    w.rejectUnknownKeys();
    if (r.has("force_min")) { const auto [a0, a1] = r.pair("force_min"); p.forceMin = {a0, a1}; }
    else (void)r.objectOrEmpty("force_min");
    if (r.has("force_max")) { const auto [a0, a1] = r.pair("force_max"); p.forceMax = {a0, a1}; }
    else (void)r.objectOrEmpty("force_max");
    r.rejectUnknownKeys();
    return p;
}

TimeEnergySettings readSettings(const JsonReader& r)
{
    TimeEnergySettings s;
    s.intervals = r.wholeNumber("intervals", s.intervals);
    if (r.has("start")) { const auto [x, y] = r.pair("start"); s.start = Eigen::Vector2d(x, y); } else (void)r.objectOrEmpty("start");
    if (r.has("target")) { const auto [x, y] = r.pair("target"); s.target = Eigen::Vector2d(x, y); } else (void)r.objectOrEmpty("target");
    s.hMin = r.number("h_min", s.hMin);
    s.hMax = r.number("h_max", s.hMax);
    s.maxTime = r.number("max_time", s.maxTime);
    s.maxSpeed = r.number("max_speed", s.maxSpeed);
    s.maxAcceleration = r.number("max_acceleration", s.maxAcceleration);
    s.type1Margin = r.number("type1_margin", s.type1Margin);
    s.type2Margin = r.number("type2_margin", s.type2Margin);
    if (r.has("type2_condition")) {
        const std::string condition = r.string("type2_condition");
        try {
            s.type2Condition = type2ConditionFromString(condition);
        } catch (const std::invalid_argument& e) {
            r.fail("type2_condition", e.what());
        }
    }
    s.initialSpeed = r.number("initial_speed", s.initialSpeed);
    s.initialAcceleration = r.number("initial_acceleration", s.initialAcceleration);
    const JsonReader w = r.objectOrEmpty("weights");
    s.weights.U = readMatrix(w, "U", s.weights.U);
    s.weights.Q = readMatrix(w, "Q", s.weights.Q);
    s.weights.iota = w.number("iota", s.weights.iota);
    s.weights.delta = w.number("delta", s.weights.delta);
    if (w.has("delta_form")) {
        const std::string form = w.string("delta_form");
        try {
            s.weights.deltaForm = singularityFormFromString(form);
        } catch (const std::invalid_argument& e) {
            w.fail("delta_form", e.what());
        }
    }
    w.rejectUnknownKeys();
    if (r.has("passages")) {
        const QJsonArray list = r.array("passages");
        for (qsizetype i = 0; i < list.size(); ++i) {
            const std::string where = r.field("passages") + "[" + std::to_string(i) + "]";
            if (!list[i].isObject()) throw JsonFieldError(where + ": expected an object");
            JsonReader pr(list[i].toObject(), where);
            PassagePoint pp;
            const auto [x, y] = pr.pair("position");
            pp.position = Eigen::Vector2d(x, y);
            pp.tolerance = pr.number("tolerance", pp.tolerance);
            pp.sample = pr.wholeNumber("sample", -1);
            pr.rejectUnknownKeys();
            s.passages.push_back(pp);
        }
    } else {
        (void)r.objectOrEmpty("passages");
    }
    r.rejectUnknownKeys();
    return s;
}
}  // namespace

namespace {
PlanarPkmPlanningCase readPlanningCase(const QJsonObject& json, bool validateValues, JsonIssueCollector& issues)
{
    JsonReader root(json, "");
    if (const std::string format = root.string("format"); format != kFormat && format != kFormerFormat)
        root.fail("format", std::string("expected \"") + kFormat + "\"");
    const int version = root.integer("version", -1, -1, 1000000);
    if (version != 1) root.fail("version", "this build reads version 1");
    PlanarPkmPlanningCase c;
    c.name = root.string("name", "untitled");
    const std::size_t beforeRobot = JsonIssueCollector::recorded();
    c.pkm = readPkm(root.objectOrEmpty("robot"));  // its value checks: below
    const std::size_t beforePlanning = JsonIssueCollector::recorded();
    c.settings = readSettings(root.objectOrEmpty("planning"));
    const bool robotRead = beforePlanning == beforeRobot, planningRead = JsonIssueCollector::recorded() == beforePlanning;
    root.rejectUnknownKeys();
    if (validateValues) {
        // Every problem at once, of the sections read cleanly: the settings' own beside the robot's
        // (the points' checks need the robot sound and as typed).
        ValidationReport robot, v;
        if (robotRead) c.pkm.collectIssues(robot);
        recordValueIssues(robot, "robot.");
        if (planningRead && robotRead && robot.ok())
            c.settings.collectIssues(PlanarPkmPlanningRobot(c.pkm, c.settings.type1Margin, c.settings.type2Margin), v);
        else if (planningRead)
            c.settings.collectRobotFreeIssues(2, v);
        recordValueIssues(v, "planning.");
    }
    issues.throwIfAny();
    return c;
}
}  // namespace

PlanarPkmPlanningCase planarPkmCaseFromJson(const QJsonObject& json, bool validateValues)
{
    // Type errors and unknown fields are listed together.
    return readCollectingIssues([&](JsonIssueCollector& issues) { return readPlanningCase(json, validateValues, issues); });
}

QJsonObject planarPkmCaseToJson(const PlanarPkmPlanningCase& c)
{
    const PlanarPkm& p = c.pkm;
    const QJsonObject robot{
        {"type", "planar-pkm"}, {"name", QString::fromStdString(p.name)}, {"R", p.baseHalfWidth}, {"r", p.platformHalfWidth},
        {"L", p.legLength}, {"end_effector_mass", p.endEffectorMass}, {"leg_mass", p.legMass},
        {"slider_mass", p.sliderMass}, {"gravity", p.gravity},
        {"actuator", actuatorToJson(p.actuator)},
        {"friction", frictionToJson(p.friction)},
        {"workspace", QJsonObject{{"x_min", p.workspace.xMin}, {"x_max", p.workspace.xMax},
                                  {"y_min", p.workspace.yMin}, {"y_max", p.workspace.yMax}}},
        {"force_min", pair(p.forceMin[0], p.forceMin[1])}, {"force_max", pair(p.forceMax[0], p.forceMax[1])}};
    const TimeEnergySettings& s = c.settings;
    QJsonArray passages;
    for (const PassagePoint& pp : s.passages)
        passages.append(QJsonObject{{"position", pair(pp.position.x(), pp.position.y())}, {"tolerance", pp.tolerance}, {"sample", pp.sample}});
    const QJsonObject planning{
        {"intervals", s.intervals}, {"start", pair(s.start.x(), s.start.y())}, {"target", pair(s.target.x(), s.target.y())},
        {"h_min", s.hMin}, {"h_max", s.hMax}, {"max_time", s.maxTime}, {"max_speed", s.maxSpeed},
        {"max_acceleration", s.maxAcceleration}, {"type1_margin", s.type1Margin}, {"type2_margin", s.type2Margin},
        {"type2_condition", QString::fromStdString(toString(s.type2Condition))},
        {"initial_speed", s.initialSpeed}, {"initial_acceleration", s.initialAcceleration},
        {"weights", QJsonObject{{"U", matrix(s.weights.U)}, {"Q", matrix(s.weights.Q)}, {"iota", s.weights.iota}, {"delta", s.weights.delta},
                                {"delta_form", QString::fromStdString(toString(s.weights.deltaForm))}}},
        {"passages", passages}};
    return QJsonObject{{"format", kFormat}, {"version", 1}, {"name", QString::fromStdString(c.name)}, {"robot", robot}, {"planning", planning}};
}

PlanarPkmPlanningCase loadPlanarPkmCase(const std::string& nameOrFile)
{
    return loadBuiltInOrFile("planning scenario", nameOrFile, seed001CaseNames(), seed001CaseAliases(), [](const std::string& n) { return seed001Case(n); },
                             [](const QJsonObject& json) { return planarPkmCaseFromJson(json); });
}

void savePlanarPkmCaseFile(const PlanarPkmPlanningCase& c, const std::string& fileName) { saveScenarioJson(planarPkmCaseToJson(c), fileName); }

}  // namespace variplan
