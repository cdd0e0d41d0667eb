#include "io/FiveBarScenario.h"

#include "common/ValidationReport.h"
#include "io/FileIo.h"
#include "io/ScenarioFiles.h"
#include "io/JsonReader.h"
#include "io/ArmScenario.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

namespace variplan {

namespace {
constexpr const char* kFormat = "variplan-five-bar";

QJsonArray pair(double a, double b) { return QJsonArray{a, b}; }
QJsonArray matrix(const Eigen::MatrixXd& m) { return QJsonArray{pair(m(0, 0), m(0, 1)), pair(m(1, 0), m(1, 1))}; }

Eigen::Vector2d pairOr(const JsonReader& r, const char* key, const Eigen::Vector2d& fallback)
{
    if (!r.has(key)) return fallback;
    const auto [a, b] = r.pair(key);
    return {a, b};
}

Eigen::MatrixXd matrixOr(const JsonReader& r, const char* key, const Eigen::MatrixXd& fallback)
{
    if (!r.has(key)) return fallback;
    const QJsonArray rows = r.array(key);
    Eigen::MatrixXd m(2, 2);
    if (rows.size() != 2) r.fail(key, "expected [[a, b], [c, d]]");
    for (int i = 0; i < 2; ++i) {
        const QJsonArray row = rows[i].toArray();
        if (row.size() != 2 || !row[0].isDouble() || !row[1].isDouble()) r.fail(key, "expected [[a, b], [c, d]]");
        m(i, 0) = row[0].toDouble();
        m(i, 1) = row[1].toDouble();
    }
    return m;
}

FiveBar readBar(const JsonReader& r)
{
    FiveBar b;
    const std::string type = r.string("type", "five-bar");
    if (type != "five-bar") r.fail("type", "unknown robot type '" + type + "' (five-bar)");
    b.name = r.string("name", b.name);
    b.baseHalfWidth = r.number("base_half_width", b.baseHalfWidth);
    b.proximalLength = r.number("proximal_length", b.proximalLength);
    b.distalLength = r.number("distal_length", b.distalLength);
    b.proximalMass = r.number("proximal_mass", b.proximalMass);
    b.distalMass = r.number("distal_mass", b.distalMass);
    b.rotorInertia = r.number("rotor_inertia", b.rotorInertia);
    b.endEffectorMass = r.number("end_effector_mass", b.endEffectorMass);
    b.gravity = r.number("gravity", b.gravity);
    if (r.has("working_mode")) try {
        b.elbows = workingModeFromString(r.string("working_mode"));
    } catch (const std::invalid_argument& e) {
        r.fail("working_mode", e.what());
    }
    if (r.has("assembly_mode")) {
        const std::string mode = r.string("assembly_mode");
        if (mode != "+" && mode != "-") r.fail("assembly_mode", "expected \"+\" or \"-\" (the sign of e_1 x e_2), got \"" + mode + "\"");
        b.assembly = mode == "+" ? 1 : -1;
    }
    b.torqueMin = pairOr(r, "torque_min", b.torqueMin);
    b.torqueMax = pairOr(r, "torque_max", b.torqueMax);
    const JsonReader w = r.objectOrEmpty("workspace");
    b.xMin = w.number("x_min", b.xMin);
    b.xMax = w.number("x_max", b.xMax);
    b.yMin = w.number("y_min", b.yMin);
    b.yMax = w.number("y_max", b.yMax);
    w.rejectUnknownKeys();
    r.rejectUnknownKeys();
    return b;
}

TimeEnergySettings readPlanning(const JsonReader& r, TimeEnergySettings s)
{
    s.intervals = r.wholeNumber("intervals", s.intervals);
    s.start = pairOr(r, "start", s.start);
    s.target = pairOr(r, "target", s.target);
    s.hMin = r.number("h_min", s.hMin);
    s.hMax = r.number("h_max", s.hMax);
    s.maxTime = r.number("max_time", s.maxTime);
    s.maxSpeed = r.number("max_speed", s.maxSpeed);
    s.maxAcceleration = r.number("max_acceleration", s.maxAcceleration);
    s.type1Margin = r.number("type1_margin", s.type1Margin);
    s.type2Margin = r.number("type2_margin", s.type2Margin);
    s.initialSpeed = r.number("initial_speed", s.initialSpeed);
    s.initialAcceleration = r.number("initial_acceleration", s.initialAcceleration);
    const JsonReader w = r.objectOrEmpty("weights");
    s.weights.U = matrixOr(w, "U", s.weights.U);
    s.weights.Q = matrixOr(w, "Q", s.weights.Q);
    s.weights.iota = w.number("iota", s.weights.iota);
    s.weights.delta = w.number("delta", s.weights.delta);
    if (w.has("delta_form")) try {
        s.weights.deltaForm = singularityFormFromString(w.string("delta_form"));
    } catch (const std::invalid_argument& e) {
        w.fail("delta_form", e.what());
    }
    w.rejectUnknownKeys();
    if (r.has("passages")) {
        s.passages.clear();
        const QJsonArray list = r.array("passages");
        for (qsizetype i = 0; i < list.size(); ++i) {
            const std::string where = r.field("passages") + "[" + std::to_string(i) + "]";
            if (!list[i].isObject()) throw JsonFieldError(where + ": expected an object");
            const JsonReader pr(list[i].toObject(), where);
            PassagePoint pp(pairOr(pr, "position", Eigen::Vector2d::Zero()));
            if (!pr.has("position")) pr.fail("position", "expected [x, y]");
            pp.tolerance = pr.number("tolerance", pp.tolerance);
            pp.sample = pr.wholeNumber("sample", -1);
            pr.rejectUnknownKeys();
            s.passages.push_back(pp);
        }
    }
    r.rejectUnknownKeys();
    return s;
}

FiveBarPlanningCase readCase(const QJsonObject& json, bool validateValues, JsonIssueCollector& issues)
{
    JsonReader root(json, "");
    if (root.string("format") != kFormat) root.fail("format", std::string("expected \"") + kFormat + "\"");
    if (root.integer("version", -1, -1, 1000000) != 1) root.fail("version", "this build reads version 1");
    FiveBarPlanningCase c = fiveBarCase("five-bar-pick");  // absent fields keep the built-in's
    c.name = root.string("name", "untitled");
    const std::size_t beforeRobot = JsonIssueCollector::recorded();
    c.bar = readBar(root.objectOrEmpty("robot"));
    const std::size_t beforePlanning = JsonIssueCollector::recorded();
    c.settings = readPlanning(root.objectOrEmpty("planning"), c.settings);
    const bool robotRead = beforePlanning == beforeRobot, planningRead = JsonIssueCollector::recorded() == beforePlanning;
    root.rejectUnknownKeys();
    if (validateValues) {
        // Beside the reading's issues, every one, of the sections read cleanly (the points' checks
        // need the robot as typed too).
        ValidationReport r;
        if (robotRead && planningRead) {
            c.collectIssues(r);
        } else if (robotRead) {
            ValidationReport bar;
            c.bar.collectIssues(bar);
            r.merge(bar, "robot.");
        } else if (planningRead) {
            ValidationReport settings;
            c.settings.collectRobotFreeIssues(2, settings);
            r.merge(settings, "planning.");
        }
        recordValueIssues(r, "");
    }
    issues.throwIfAny();
    return c;
}
}  // namespace

FiveBarPlanningCase fiveBarCaseFromJson(const QJsonObject& json, bool validateValues)
{
    return readCollectingIssues([&](JsonIssueCollector& issues) { return readCase(json, validateValues, issues); });
}

QJsonObject fiveBarCaseToJson(const FiveBarPlanningCase& c)
{
    const FiveBar& b = c.bar;
    const QJsonObject robot{
        {"type", "five-bar"}, {"name", QString::fromStdString(b.name)}, {"base_half_width", b.baseHalfWidth},
        {"proximal_length", b.proximalLength}, {"distal_length", b.distalLength}, {"proximal_mass", b.proximalMass},
        {"distal_mass", b.distalMass}, {"rotor_inertia", b.rotorInertia}, {"end_effector_mass", b.endEffectorMass},
        {"gravity", b.gravity}, {"working_mode", QString::fromStdString(workingModeString(b.elbows))},
        {"assembly_mode", b.assembly > 0 ? "+" : "-"},
        {"torque_min", pair(b.torqueMin[0], b.torqueMin[1])}, {"torque_max", pair(b.torqueMax[0], b.torqueMax[1])},
        {"workspace", QJsonObject{{"x_min", b.xMin}, {"x_max", b.xMax}, {"y_min", b.yMin}, {"y_max", b.yMax}}}};
    const TimeEnergySettings& s = c.settings;
    QJsonArray passages;
    for (const PassagePoint& pp : s.passages)
        passages.append(QJsonObject{{"position", pair(pp.position[0], pp.position[1])}, {"tolerance", pp.tolerance}, {"sample", pp.sample}});
    const QJsonObject planning{
        {"intervals", s.intervals}, {"start", pair(s.start[0], s.start[1])}, {"target", pair(s.target[0], s.target[1])},
        {"h_min", s.hMin}, {"h_max", s.hMax}, {"max_time", s.maxTime}, {"max_speed", s.maxSpeed},
        {"max_acceleration", s.maxAcceleration}, {"type1_margin", s.type1Margin}, {"type2_margin", s.type2Margin},
        {"initial_speed", s.initialSpeed}, {"initial_acceleration", s.initialAcceleration},
        {"weights", QJsonObject{{"U", matrix(s.weights.U)}, {"Q", matrix(s.weights.Q)}, {"iota", s.weights.iota},
                                {"delta", s.weights.delta}, {"delta_form", QString::fromStdString(toString(s.weights.deltaForm))}}},
        {"passages", passages}};
    return QJsonObject{{"format", kFormat}, {"version", 1}, {"name", QString::fromStdString(c.name)}, {"robot", robot}, {"planning", planning}};
}

FiveBarPlanningCase loadFiveBarCase(const std::string& nameOrFile)
{
    return loadBuiltInOrFile("five-bar scenario", nameOrFile, fiveBarCaseNames(), {}, [](const std::string& n) { return fiveBarCase(n); },
                             [](const QJsonObject& json) { return fiveBarCaseFromJson(json); });
}

void saveFiveBarCaseFile(const FiveBarPlanningCase& c, const std::string& fileName) { saveScenarioJson(fiveBarCaseToJson(c), fileName); }

}  // namespace variplan
