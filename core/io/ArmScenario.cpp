#include "io/ArmScenario.h"
#include "io/ScenarioFiles.h"

#include "io/FileIo.h"
#include "io/JsonReader.h"
#include "path/PathShapes.h"

#include <limits>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

// Q_INIT_RESOURCE names a global function: called outside any namespace.
static void initialiseScenarioResources() { Q_INIT_RESOURCE(scenarios); }

namespace variplan {

std::string toString(IkMethod m) { return m == IkMethod::AdaptiveGain ? "adaptive-gain" : "newton"; }

IkMethod ikMethodFromString(const std::string& name)
{
    if (name == "adaptive-gain" || name == "seed") return IkMethod::AdaptiveGain;  // "seed": its former name
    if (name == "newton") return IkMethod::Newton;
    throw std::invalid_argument("unknown method '" + name + "' (adaptive-gain, newton)");
}

namespace {

constexpr const char* kFormat = "variplan-serial-arm";
constexpr const char* kFormerFormat = "variplan-scenario";  // its name before 2026-12-23, still read

QJsonArray toArray(const Point2& p) { return QJsonArray{p.x(), p.y()}; }
Point2 toPoint(std::pair<double, double> p) { return {p.first, p.second}; }

/// Runs a parse step, turning std::invalid_argument from the model's own validation into a field error.
template <class F>
void withField(const std::string& prefix, F&& f)
{
    try {
        f();
    } catch (const std::invalid_argument& e) {
        throw JsonFieldError(prefix + e.what());
    }
}

SerialArm readArm(const JsonReader& r)
{
    const std::string type = r.string("type", "serial-arm");
    if (type != "serial-arm") r.fail("type", "unknown robot type '" + type + "' (serial-arm)");
    SerialArm arm;
    arm.name = r.string("name", "arm");
    const QJsonArray links = r.array("links");
    if (links.size() < 2) r.fail("links", "a serial arm needs at least 2 links");
    if (static_cast<std::size_t>(links.size()) > kMaxLinks) r.fail("links", "at most " + std::to_string(kMaxLinks) + " links");
    for (qsizetype i = 0; i < links.size(); ++i) {
        const std::string where = r.field("links") + "[" + std::to_string(i) + "]";
        if (!links[i].isObject()) throw JsonFieldError(where + ": expected an object");
        JsonReader l(links[i].toObject(), where);
        ArmLink link;
        link.length = l.number("length", 0.5);
        link.mass = l.number("mass", 2.0);
        link.comDistance = l.number("com", link.length / 2.0);
        link.inertia = l.number("inertia", link.mass * link.length * link.length / 12.0);
        link.jointMin = l.number("joint_min", link.jointMin);
        link.jointMax = l.number("joint_max", link.jointMax);
        l.rejectUnknownKeys();
        arm.links.push_back(link);
    }
    const QJsonArray q0 = r.array("initial_configuration");
    arm.initialConfiguration.resize(static_cast<Eigen::Index>(q0.size()));
    for (qsizetype i = 0; i < q0.size(); ++i) {
        if (!q0[i].isDouble())
            throw JsonFieldError(r.field("initial_configuration") + "[" + std::to_string(i) +
                                 "]: expected a number (rad)");
        arm.initialConfiguration[static_cast<Eigen::Index>(i)] = q0[i].toDouble();
    }
    arm.payloadMass = r.number("payload_mass", 0.0);
    arm.gravity = r.number("gravity", 9.81);
    r.rejectUnknownKeys();
    return arm;
}

PathSpec readPath(const JsonReader& r, bool validateValues)
{
    PathSpec p;
    p.type = r.string("type");
    // A scenario file's count is checked here; a project's by its validation (SerialArmCase::validateIk),
    // so a project the window saved with 5e6 points (marked, kept) is read back and its autosave
    // recovered (the whole file was refused).
    const int maxPoints = validateValues ? kMaxPathPoints : std::numeric_limits<int>::max();
    p.count = static_cast<std::size_t>(r.integer("points", 1000, 0, maxPoints));
    if (p.type == "square" || p.type == "lozenge") {
        p.centre = toPoint(r.pair("centre"));
        p.size = r.positive("side", 0.25);
        if (validateValues && !shapeWithinPathRange(p.centre, p.size)) r.fail("side", "the shape reaches beyond ±1e6 m (its centre and side)");
    } else if (p.type == "circle") {
        p.centre = toPoint(r.pair("centre"));
        p.size = r.positive("radius", 0.2);
        p.startAngle = r.number("start_angle", 0.0);
        if (validateValues && !shapeWithinPathRange(p.centre, p.size)) r.fail("radius", "the circle reaches beyond ±1e6 m (its centre and radius)");
    } else if (p.type == "line") {
        p.from = toPoint(r.pair("from"));
        p.to = toPoint(r.pair("to"));
        if (validateValues && !(withinPathRange(p.from) && withinPathRange(p.to))) r.fail(withinPathRange(p.from) ? "to" : "from", "must lie within ±1e6 m");
    } else if (p.type == "polyline") {
        const QJsonArray v = r.array("vertices");
        if (v.isEmpty()) r.fail("vertices", "needs at least one [x, y] point");
        for (qsizetype i = 0; i < v.size(); ++i) {
            const QJsonArray xy = v[i].toArray();
            if (!v[i].isArray() || xy.size() != 2 || !xy[0].isDouble() || !xy[1].isDouble())
                throw JsonFieldError(r.field("vertices") + "[" + std::to_string(i) + "]: expected [x, y] in metres");
            p.vertices.emplace_back(xy[0].toDouble(), xy[1].toDouble());
            if (validateValues && !withinPathRange(p.vertices.back()))  // a project's: its validation marks it
                throw JsonFieldError(r.field("vertices") + "[" + std::to_string(i) + "]: must lie within ±1e6 m (x and y in metres)");
        }
        p.closed = r.boolean("closed", false);
        p.count = static_cast<std::size_t>(r.integer("points", 0, 0, maxPoints));
    } else if (p.type == "csv") {
        p.file = r.string("file");
        p.closed = r.boolean("closed", false);
        p.count = static_cast<std::size_t>(r.integer("points", 0, 0, maxPoints));
    } else {
        r.fail("type", "unknown path type '" + p.type + "' (square, lozenge, circle, line, polyline, csv)");
    }
    if (p.count == 0 && p.type != "polyline" && p.type != "csv") r.fail("points", "must be >= 1");
    if (p.count == 1 && (p.type == "line" || (p.type == "polyline" && !p.closed)))
        r.fail("points", "an open path needs >= 2 points");
    r.rejectUnknownKeys();
    return p;
}

template <class E>
E readEnum(const JsonReader& r, const char* key, std::initializer_list<std::pair<const char*, E>> names, E fallback)
{
    if (!r.has(key)) { (void)r.string(key, ""); return fallback; }
    const std::string s = r.string(key);
    std::string all;
    for (const auto& [n, e] : names) {
        if (s == n) return e;
        all += (all.empty() ? "" : ", ") + std::string(n);
    }
    r.fail(key, "unknown value '" + s + "' (" + all + ")");
}

void readSolver(const JsonReader& r, ArmScenario& s, bool validate)
{
    // "seed" is the adaptive-gain descent's former name, for the method and its section: still read.
    s.method = readEnum(r, "method", {{"adaptive-gain", IkMethod::AdaptiveGain}, {"seed", IkMethod::AdaptiveGain}, {"newton", IkMethod::Newton}},
                        IkMethod::AdaptiveGain);
    const char* section = r.has("seed") && !r.has("adaptive_gain") ? "seed" : "adaptive_gain";
    const JsonReader seed = r.objectOrEmpty(section);
    AdaptiveGainOptions& so = s.adaptiveGain;
    so.objective = readEnum(seed, "objective", {{"distance", DescentObjective::Distance},
                                                {"squared-error", DescentObjective::SquaredError}}, so.objective);
    so.initialGain = seed.number("initial_gain", so.initialGain);
    so.decrementFactor = seed.number("decrement_factor", so.decrementFactor);
    so.maxError = seed.number("max_error", so.maxError);
    so.maxIterations = seed.integer("max_iterations", so.maxIterations, 1, 1000000000);
    so.gainPolicy = readEnum(seed, "gain_policy", {{"reset", GainPolicy::ResetPerPoint},
                                                   {"carry", GainPolicy::CarryOver}}, so.gainPolicy);
    so.overshootPolicy = readEnum(seed, "overshoot", {{"keep", OvershootPolicy::Keep},
                                                      {"reject", OvershootPolicy::Reject}}, so.overshootPolicy);
    if (seed.has("criterion"))
        withField(seed.field("criterion") + ": ", [&] { so.criterion = secondaryCriterionFromString(seed.string("criterion")); });
    so.criterionWeight = seed.number("criterion_weight", so.criterionWeight);
    so.criterionTolerance = seed.number("criterion_tolerance", so.criterionTolerance);
    seed.rejectUnknownKeys();
    if (validate) withField(r.field(section) + ": ", [&] { so.validate(); });

    const JsonReader nw = r.objectOrEmpty("newton");
    NewtonSolverOptions& no = s.newton;
    no.tolerance = nw.number("tolerance", no.tolerance);
    no.maxIterations = nw.integer("max_iterations", no.maxIterations, 1, 100000000);
    no.dampingBias = nw.number("damping_bias", no.dampingBias);
    if (nw.has("criterion"))
        withField(nw.field("criterion") + ": ", [&] { no.criterion = secondaryCriterionFromString(nw.string("criterion")); });
    no.criterionWeight = nw.number("criterion_weight", no.criterionWeight);
    no.criterionTolerance = nw.number("criterion_tolerance", no.criterionTolerance);
    nw.rejectUnknownKeys();
    if (validate) withField(r.field("newton") + ": ", [&] { no.validate(); });
    r.rejectUnknownKeys();
}

void readTrajectory(const JsonReader& r, ArmScenario& s)
{
    PathIkOptions& t = s.trajectory;
    t.threads = r.integer("threads", 0, 0, 1024);
    t.scheme = readEnum(r, "scheme", {{"chunked", WorkSharing::Chunked},
                                      {"point-by-point", WorkSharing::PointByPoint}, {"seed-dynamic", WorkSharing::PointByPoint}}, t.scheme);
    const std::string ws = r.string("warm_start", "auto");
    if (ws == "auto") s.warmStartAuto = true;
    else {
        s.warmStartAuto = false;
        withField(r.field("warm_start") + ": ", [&] { t.warmStart = warmStartFromString(ws); });
    }
    t.chunkSize = r.integer("chunk_size", t.chunkSize, 1, 100000000);
    t.anchorStride = r.integer("anchor_stride", t.anchorStride, 1, 100000000);
    t.reportInterval = r.integer("report_interval", t.reportInterval, 1, 100000000);
    t.iterationBudgetPerPoint = r.integer("iteration_budget_per_point", t.iterationBudgetPerPoint, 1, 1000000000);
    r.rejectUnknownKeys();
}

}  // namespace

namespace {
ArmScenario readScenario(const QJsonObject& json, bool validateValues, JsonIssueCollector& issues)
{
    JsonReader root(json, "");
    const std::string format = root.string("format");
    if (format != kFormat && format != kFormerFormat) root.fail("format", "expected \"" + std::string(kFormat) + "\"");
    const int version = root.integer("version", -1, -1, 1000000);
    if (version == -1) root.fail("version", "missing");
    if (version > ArmScenario::kVersion)
        root.fail("version", "file is version " + std::to_string(version) + ", this build reads up to " +
                                 std::to_string(ArmScenario::kVersion));
    if (version < 1) root.fail("version", "must be >= 1");
    ArmScenario s;
    s.name = root.string("name", "untitled");
    s.description = root.string("description", "");
    const std::size_t beforeRobot = JsonIssueCollector::recorded();
    s.arm = readArm(root.object("robot"));  // its value checks: below
    const bool robotRead = JsonIssueCollector::recorded() == beforeRobot;
    s.pathSpec = readPath(root.object("path"), validateValues);
    const bool readCleanly = JsonIssueCollector::recorded() == beforeRobot;
    // The arm's value checks beside the reading's issues (only its first was named), then the solver's,
    // whose first one stops the load after those recorded.
    if (validateValues && robotRead) {
        ValidationReport v;
        s.arm.collectIssues(v);
        recordValueIssues(v, "robot.");
    }
    readSolver(root.objectOrEmpty("solver"), s, validateValues && readCleanly);
    readTrajectory(root.objectOrEmpty("trajectory"), s);
    root.rejectUnknownKeys();
    issues.throwIfAny();
    return s;
}
}  // namespace

ArmScenario armScenarioFromJson(const QJsonObject& json, bool validateValues)
{
    // Type errors and unknown fields are listed together.
    return readCollectingIssues([&](JsonIssueCollector& issues) { return readScenario(json, validateValues, issues); });
}

QJsonObject armScenarioToJson(const ArmScenario& s)
{
    QJsonArray links;
    for (const ArmLink& l : s.arm.links)
        links.append(QJsonObject{{"length", l.length}, {"mass", l.mass}, {"com", l.comDistance},
                                 {"inertia", l.inertia}, {"joint_min", l.jointMin}, {"joint_max", l.jointMax}});
    QJsonArray q0;
    for (Eigen::Index i = 0; i < s.arm.initialConfiguration.size(); ++i) q0.append(s.arm.initialConfiguration[i]);
    const QJsonObject robot{{"type", "serial-arm"}, {"name", QString::fromStdString(s.arm.name)},
                            {"links", links}, {"initial_configuration", q0},
                            {"payload_mass", s.arm.payloadMass}, {"gravity", s.arm.gravity}};

    const PathSpec& p = s.pathSpec;
    QJsonObject path{{"type", QString::fromStdString(p.type)}};
    if (p.count > 0) path["points"] = static_cast<double>(p.count);
    if (p.type == "square" || p.type == "lozenge") { path["centre"] = toArray(p.centre); path["side"] = p.size; }
    else if (p.type == "circle") { path["centre"] = toArray(p.centre); path["radius"] = p.size; path["start_angle"] = p.startAngle; }
    else if (p.type == "line") { path["from"] = toArray(p.from); path["to"] = toArray(p.to); }
    else if (p.type == "polyline") {
        QJsonArray v;
        for (const auto& pt : p.vertices) v.append(toArray(pt));
        path["vertices"] = v;
        path["closed"] = p.closed;
    } else if (p.type == "csv") { path["file"] = QString::fromStdString(p.file); path["closed"] = p.closed; }

    const AdaptiveGainOptions& so = s.adaptiveGain;
    const QJsonObject seed{
        {"objective", so.objective == DescentObjective::Distance ? "distance" : "squared-error"},
        {"initial_gain", so.initialGain}, {"decrement_factor", so.decrementFactor},
        {"max_error", so.maxError}, {"max_iterations", so.maxIterations},
        {"gain_policy", so.gainPolicy == GainPolicy::CarryOver ? "carry" : "reset"},
        {"overshoot", so.overshootPolicy == OvershootPolicy::Keep ? "keep" : "reject"},
        {"criterion", QString::fromStdString(toString(so.criterion))}, {"criterion_weight", so.criterionWeight},
        {"criterion_tolerance", so.criterionTolerance}};
    const NewtonSolverOptions& no = s.newton;
    const QJsonObject newton{{"tolerance", no.tolerance}, {"max_iterations", no.maxIterations},
                             {"damping_bias", no.dampingBias},
                             {"criterion", QString::fromStdString(toString(no.criterion))},
                             {"criterion_weight", no.criterionWeight},
                             {"criterion_tolerance", no.criterionTolerance}};
    const QJsonObject solver{{"method", QString::fromStdString(toString(s.method))}, {"adaptive_gain", seed}, {"newton", newton}};
    const QJsonObject trajectory{
        {"threads", s.trajectory.threads},
        {"scheme", QString::fromStdString(toString(s.trajectory.scheme))},
        {"warm_start", s.warmStartAuto ? QString("auto") : QString::fromStdString(toString(s.trajectory.warmStart))},
        {"chunk_size", s.trajectory.chunkSize},
        {"anchor_stride", s.trajectory.anchorStride}, {"report_interval", s.trajectory.reportInterval},
        {"iteration_budget_per_point", s.trajectory.iterationBudgetPerPoint}};
    return QJsonObject{{"format", kFormat}, {"version", ArmScenario::kVersion},
                       {"name", QString::fromStdString(s.name)},
                       {"description", QString::fromStdString(s.description)},
                       {"robot", robot}, {"path", path}, {"solver", solver}, {"trajectory", trajectory}};
}

Path ArmScenario::buildPath() const
{
    const PathSpec& p = pathSpec;
    Path path;
    try {
        if (p.type == "square") path = squarePath(p.centre, p.size, p.count);
        else if (p.type == "lozenge") path = lozengePath(p.centre, p.size, p.count);
        else if (p.type == "circle") path = circlePath(p.centre, p.size, p.count, p.startAngle);
        else if (p.type == "line") path = linePath(p.from, p.to, p.count);
        else if (p.type == "polyline" || p.type == "csv") {
            std::vector<Point2> vertices = p.vertices;
            if (p.type == "csv") {
                const QString file = QDir(QString::fromStdString(baseDirectory)).filePath(QString::fromStdString(p.file));
                vertices = loadPathCsv(file.toStdString()).points;
            }
            path = p.count > 0 ? polylinePath(vertices, p.count, p.closed) : Path{p.type, vertices, p.closed};
        } else throw ScenarioError("path.type: unknown path type '" + p.type + "'");
    } catch (const std::invalid_argument& e) {
        throw ScenarioError(e.what());
    }
    // Every shape's points, whatever made them (a circle of radius 1e300 m is finite and crashed the IK).
    for (std::size_t i = 0; i < path.points.size(); ++i)
        if (!withinPathRange(path.points[i]))
            throw ScenarioError("path: point " + std::to_string(i) + " lies beyond ±1e6 m or is not finite (the path's size or position)");
    path.name = name;
    return path;
}

std::unique_ptr<IkSolver> ArmScenario::makeSolver() const
{
    if (method == IkMethod::AdaptiveGain) return std::make_unique<AdaptiveGainDescent>(adaptiveGain);
    return std::make_unique<NewtonSolver>(newton);
}

PathIkOptions ArmScenario::resolvedTrajectory() const
{
    PathIkOptions t = trajectory;
    if (warmStartAuto)
        t.warmStart = method == IkMethod::AdaptiveGain ? WarmStart::InitialConfiguration : WarmStart::PreviousPoint;
    return t;
}

ArmScenario loadArmScenarioFile(const std::string& fileName)
{
    try {
        ArmScenario s = armScenarioFromJson(readJsonObjectFile(fileName));
        const bool resource = fileName.rfind(":/", 0) == 0;
        s.baseDirectory = resource ? std::string() : QFileInfo(QString::fromStdString(fileName)).absolutePath().toStdString();
        return s;
    } catch (const FileFormatError& e) {
        throw ScenarioError(e.what());
    } catch (const std::exception& e) {
        throw ScenarioError(fileName + ": " + e.what());
    }
}

void saveArmScenarioFile(const ArmScenario& scenario, const std::string& fileName) { saveScenarioJson(armScenarioToJson(scenario), fileName); }

namespace {
/// ":/scenarios", registered first: the resource lives in a static library, whose registration a
/// linker drops unless something calls it (resources/scenarios.qrc).
QString builtinScenarioFolder()
{
    static const bool registered = [] {
        initialiseScenarioResources();
        return true;
    }();
    (void)registered;
    return QStringLiteral(":/scenarios");
}
}  // namespace

const std::vector<std::pair<std::string, std::string>>& armScenarioAliases()
{
    static const std::vector<std::pair<std::string, std::string>> aliases{
        {"seed000-square", "arm-square"}, {"seed000-lozenge", "arm-lozenge"}, {"seed000-circle", "arm-circle"}};
    return aliases;
}

namespace {
/// The built-in a name or an alias stands for (the name itself otherwise).
std::string armBuiltInName(const std::string& name)
{
    for (const auto& [alias, canonical] : armScenarioAliases())
        if (name == alias) return canonical;
    return name;
}
}  // namespace

std::vector<std::string> armScenarioNames()
{
    std::vector<std::string> names;
    for (const QString& f : QDir(builtinScenarioFolder()).entryList({"*.json"}, QDir::Files, QDir::Name))
        names.push_back(QFileInfo(f).completeBaseName().toStdString());
    return names;
}

const std::vector<ArmScenario>& builtInArmScenarios()
{
    // Initialised once, on first use (thread-safe: a function-local static).
    static const std::vector<ArmScenario> all = [] {
        std::vector<ArmScenario> v;
        for (const std::string& name : armScenarioNames()) v.push_back(loadArmScenario(name));
        return v;
    }();
    return all;
}

bool isArmScenario(const std::string& nameOrFile)
{
    if (QFile::exists(builtinScenarioFolder() + "/" + QString::fromStdString(armBuiltInName(nameOrFile)) + ".json")) return true;
    if (!QFile::exists(QString::fromStdString(nameOrFile))) return false;
    try {
        const QString format = readJsonObjectFile(nameOrFile).value("format").toString();
        return format == kFormat || format == kFormerFormat;
    } catch (const std::exception&) {
        return false;
    }
}

ArmScenario loadArmScenario(const std::string& nameOrFile)
{
    const QString builtin = builtinScenarioFolder() + "/" + QString::fromStdString(armBuiltInName(nameOrFile)) + ".json";
    if (QFile::exists(builtin)) return loadArmScenarioFile(builtin.toStdString());
    if (!QFile::exists(QString::fromStdString(nameOrFile))) {
        std::string known;
        for (const auto& n : armScenarioNames()) known += (known.empty() ? "" : ", ") + n;
        throw ScenarioError("scenario '" + nameOrFile + "': no such file and no built-in of that name (built-ins: " +
                            known + ")");
    }
    return loadArmScenarioFile(nameOrFile);
}

}  // namespace variplan
