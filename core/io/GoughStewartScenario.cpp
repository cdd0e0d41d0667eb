#include "io/GoughStewartScenario.h"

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
constexpr const char* kFormat = "variplan-gough-stewart";
constexpr const char* kFormerFormat = "variplan-hexapod";  // its name before 2026-12-23, still read

template <class V>
QJsonArray toArray(const V& v)
{
    QJsonArray a;
    for (Eigen::Index i = 0; i < v.size(); ++i) a.append(v[i]);
    return a;
}

QJsonArray toRows(const Eigen::MatrixXd& m)
{
    QJsonArray rows;
    for (Eigen::Index i = 0; i < m.rows(); ++i) rows.append(toArray(Eigen::VectorXd(m.row(i).transpose())));
    return rows;
}

/// An array of n numbers at `key` (or a nested array's entry), naming the field on error.
Eigen::VectorXd numbers(const QJsonValue& value, int n, const std::string& field)
{
    if (!value.isArray() || value.toArray().size() != n)
        throw JsonFieldError(field + ": expected an array of " + std::to_string(n) + " numbers");
    const QJsonArray a = value.toArray();
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) {
        if (!a[i].isDouble()) throw JsonFieldError(field + "[" + std::to_string(i) + "]: expected a number");
        v[i] = a[i].toDouble();
    }
    return v;
}

Eigen::VectorXd vectorOr(const JsonReader& r, const char* key, const Eigen::VectorXd& fallback)
{
    return r.has(key) ? numbers(r.raw(key), static_cast<int>(fallback.size()), r.field(key)) : fallback;
}

std::array<Eigen::Vector3d, 6> pointsOr(const JsonReader& r, const char* key, const std::array<Eigen::Vector3d, 6>& fallback)
{
    if (!r.has(key)) return fallback;
    const QJsonArray a = r.array(key);
    if (a.size() != 6) r.fail(key, "expected six [x, y, z] points");
    std::array<Eigen::Vector3d, 6> p;
    for (int i = 0; i < 6; ++i) p[i] = numbers(a[i], 3, r.field(key) + "[" + std::to_string(i) + "]");
    return p;
}

Eigen::Matrix3d inertiaOr(const JsonReader& r, const char* key, const Eigen::Matrix3d& fallback)
{
    if (!r.has(key)) return fallback;
    const QJsonArray a = r.array(key);
    if (a.size() != 3) r.fail(key, "expected [[3 numbers] x 3]");
    Eigen::Matrix3d m;
    for (int i = 0; i < 3; ++i) m.row(i) = numbers(a[i], 3, r.field(key) + "[" + std::to_string(i) + "]").transpose();
    return m;
}

/// A weight matrix: a number (times the identity) or six rows of six.
Eigen::MatrixXd weightOr(const JsonReader& r, const char* key, const Eigen::MatrixXd& fallback)
{
    if (!r.has(key)) return fallback;
    const QJsonValue v = r.raw(key);
    if (v.isDouble()) return v.toDouble() * Eigen::MatrixXd::Identity(6, 6);
    if (!v.isArray() || v.toArray().size() != 6) r.fail(key, "expected a number or [[6 numbers] x 6]");
    const QJsonArray rows = v.toArray();
    Eigen::MatrixXd m(6, 6);
    for (int i = 0; i < 6; ++i) m.row(i) = numbers(rows[i], 6, r.field(key) + "[" + std::to_string(i) + "]").transpose();
    return m;
}

/// POSE: six numbers, or { "position": [3], "zyz": [3] } in the paper's angles.
Eigen::VectorXd poseFrom(const QJsonValue& value, const std::string& field)
{
    if (value.isArray()) return numbers(value, 6, field);
    if (!value.isObject())
        throw JsonFieldError(field + ": expected [x, y, z, roll, pitch, yaw] or {\"position\": [x, y, z], \"zyz\": [phi, theta, psi]}");
    JsonReader r(value.toObject(), field);
    const Eigen::Vector3d p = numbers(r.array("position"), 3, r.field("position"));
    const Eigen::Vector3d zyz = numbers(r.array("zyz"), 3, r.field("zyz"));
    r.rejectUnknownKeys();
    Vector6d q;
    q << p, rollPitchYawFromRotation(rotationFromZyz(zyz));
    return q;
}

Eigen::VectorXd poseOr(const JsonReader& r, const char* key, const Eigen::VectorXd& fallback)
{
    return r.has(key) ? poseFrom(r.raw(key), r.field(key)) : fallback;
}

GoughStewart readHexapod(const JsonReader& r)
{
    GoughStewart h = GoughStewart::seed001();
    const std::string type = r.string("type", "gough-stewart");
    if (type != "gough-stewart") r.fail("type", "unknown robot type '" + type + "' (gough-stewart)");
    h.name = r.string("name", h.name);
    h.basePoints = pointsOr(r, "base_points", h.basePoints);
    h.platformPoints = pointsOr(r, "platform_points", h.platformPoints);
    h.platformMass = r.number("platform_mass", h.platformMass);
    h.platformCentreOfMass = vectorOr(r, "platform_centre_of_mass", h.platformCentreOfMass);
    h.platformInertia = inertiaOr(r, "platform_inertia", h.platformInertia);
    h.cylinderMass = r.number("cylinder_mass", h.cylinderMass);
    h.cylinderOffset = r.number("cylinder_offset", h.cylinderOffset);
    h.pistonMass = r.number("piston_mass", h.pistonMass);
    h.pistonOffset = r.number("piston_offset", h.pistonOffset);
    h.gravity = r.number("gravity", h.gravity);
    h.legMin = r.number("leg_min", h.legMin);
    h.legMax = r.number("leg_max", h.legMax);
    readActuator(r, h.actuator);
    readFriction(r, h.friction);
    h.forceMin = vectorOr(r, "force_min", h.forceMin);
    h.forceMax = vectorOr(r, "force_max", h.forceMax);
    h.poseMin = vectorOr(r, "pose_min", h.poseMin);
    h.poseMax = vectorOr(r, "pose_max", h.poseMax);
    h.homePose = poseOr(r, "home_pose", h.homePose);
    r.rejectUnknownKeys();
    return h;
}

void readSettings(const JsonReader& r, GoughStewartPlanningCase& c)
{
    TimeEnergySettings& s = c.settings;
    s.intervals = r.wholeNumber("intervals", s.intervals);
    s.start = poseOr(r, "start", s.start);
    s.target = poseOr(r, "target", s.target);
    s.hMin = r.number("h_min", s.hMin);
    s.hMax = r.number("h_max", s.hMax);
    s.maxTime = r.number("max_time", s.maxTime);
    s.maxSpeed = r.number("max_speed", s.maxSpeed);
    s.maxAcceleration = r.number("max_acceleration", s.maxAcceleration);
    c.singularityMargin = r.number("singularity_margin", c.singularityMargin);
    s.initialSpeed = r.number("initial_speed", s.initialSpeed);
    s.initialAcceleration = r.number("initial_acceleration", s.initialAcceleration);
    const JsonReader w = r.objectOrEmpty("weights");
    s.weights.U = weightOr(w, "U", s.weights.U);
    s.weights.Q = weightOr(w, "Q", s.weights.Q);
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
        s.passages.clear();
        const QJsonArray list = r.array("passages");
        for (qsizetype i = 0; i < list.size(); ++i) {
            const std::string where = r.field("passages") + "[" + std::to_string(i) + "]";
            if (!list[i].isObject()) throw JsonFieldError(where + ": expected an object");
            JsonReader pr(list[i].toObject(), where);
            PassagePoint pp;
            if (!pr.has("position")) pr.fail("position", "missing (a pose is required)");
            pp.position = poseOr(pr, "position", Vector6d::Zero());
            pp.tolerance = pr.number("tolerance", pp.tolerance);
            if (pr.has("tolerances")) pp.tolerances = numbers(pr.raw("tolerances"), 6, pr.field("tolerances"));
            pp.sample = pr.wholeNumber("sample", -1);
            pr.rejectUnknownKeys();
            s.passages.push_back(pp);
        }
    }
    r.rejectUnknownKeys();
}

GoughStewartPlanningCase readCase(const QJsonObject& json, bool validateValues, JsonIssueCollector& issues)
{
    JsonReader root(json, "");
    if (const std::string format = root.string("format"); format != kFormat && format != kFormerFormat)
        root.fail("format", std::string("expected \"") + kFormat + "\"");
    const int version = root.integer("version", -1, -1, 1000000);
    if (version != 1) root.fail("version", "this build reads version 1");
    GoughStewartPlanningCase c = goughStewartCase("hexapod-lift-and-turn");
    c.name = root.string("name", "untitled");
    c.hexapod = readHexapod(root.objectOrEmpty("robot"));
    readSettings(root.objectOrEmpty("planning"), c);
    root.rejectUnknownKeys();
    issues.throwIfAny();
    if (validateValues) {
        ValidationReport report;
        c.collectIssues(report);
        if (!report.ok()) throw JsonFieldError(report.text());
    }
    return c;
}
}  // namespace

bool isGoughStewartJson(const QJsonObject& json)
{
    const QString format = json.value("format").toString();
    return format == kFormat || format == kFormerFormat;
}

GoughStewartPlanningCase goughStewartCaseFromJson(const QJsonObject& json, bool validateValues)
{
    return readCollectingIssues([&](JsonIssueCollector& issues) { return readCase(json, validateValues, issues); });
}

QJsonObject goughStewartCaseToJson(const GoughStewartPlanningCase& c)
{
    const GoughStewart& h = c.hexapod;
    QJsonArray base, platform;
    for (int i = 0; i < 6; ++i) {
        base.append(toArray(h.basePoints[i]));
        platform.append(toArray(h.platformPoints[i]));
    }
    const QJsonObject robot{
        {"type", "gough-stewart"}, {"name", QString::fromStdString(h.name)}, {"base_points", base}, {"platform_points", platform},
        {"platform_mass", h.platformMass}, {"platform_centre_of_mass", toArray(h.platformCentreOfMass)},
        {"platform_inertia", toRows(h.platformInertia)}, {"cylinder_mass", h.cylinderMass}, {"cylinder_offset", h.cylinderOffset},
        {"piston_mass", h.pistonMass}, {"piston_offset", h.pistonOffset}, {"gravity", h.gravity}, {"leg_min", h.legMin},
        {"leg_max", h.legMax},
        {"actuator", actuatorToJson(h.actuator)},
        {"friction", frictionToJson(h.friction)},
        {"force_min", toArray(h.forceMin)}, {"force_max", toArray(h.forceMax)}, {"pose_min", toArray(h.poseMin)},
        {"pose_max", toArray(h.poseMax)}, {"home_pose", toArray(h.homePose)}};
    const TimeEnergySettings& s = c.settings;
    QJsonArray passages;
    for (const PassagePoint& pp : s.passages) {
        QJsonObject o{{"position", toArray(pp.position)}, {"tolerance", pp.tolerance}, {"sample", pp.sample}};
        if (pp.tolerances.size() > 0) o.insert("tolerances", toArray(pp.tolerances));
        passages.append(o);
    }
    const QJsonObject planning{
        {"intervals", s.intervals}, {"start", toArray(s.start)}, {"target", toArray(s.target)}, {"h_min", s.hMin},
        {"h_max", s.hMax}, {"max_time", s.maxTime}, {"max_speed", s.maxSpeed}, {"max_acceleration", s.maxAcceleration},
        {"singularity_margin", c.singularityMargin}, {"initial_speed", s.initialSpeed},
        {"initial_acceleration", s.initialAcceleration},
        {"weights", QJsonObject{{"U", toRows(s.weights.U)}, {"Q", toRows(s.weights.Q)}, {"iota", s.weights.iota}, {"delta", s.weights.delta},
                                {"delta_form", QString::fromStdString(toString(s.weights.deltaForm))}}},
        {"passages", passages}};
    return QJsonObject{{"format", kFormat}, {"version", 1}, {"name", QString::fromStdString(c.name)}, {"robot", robot}, {"planning", planning}};
}

GoughStewartPlanningCase loadGoughStewartCase(const std::string& nameOrFile)
{
    return loadBuiltInOrFile("hexapod scenario", nameOrFile, goughStewartCaseNames(), goughStewartCaseAliases(), [](const std::string& n) { return goughStewartCase(n); },
                             [](const QJsonObject& json) { return goughStewartCaseFromJson(json); });
}

void saveGoughStewartCaseFile(const GoughStewartPlanningCase& c, const std::string& fileName) { saveScenarioJson(goughStewartCaseToJson(c), fileName); }

}  // namespace variplan
