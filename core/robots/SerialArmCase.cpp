#include "robots/SerialArmCase.h"

#include "io/PlanCsv.h"
#include "io/TextFormat.h"
#include "model/Kinematics.h"
#include "robots/TimeEnergyPlanning.h"

#include <QJsonArray>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace variplan {

SerialArmCase::SerialArmCase() : scenario(loadArmScenario("arm-circle")) {}

// ---------------------------------------------------------------------------------------------
// The document: "serial-arm" is a variplan-serial-arm object, "serial-arm-planning" the planning settings.

namespace {
ArmPlanningOptions readArmPlanning(const JsonReader& r)
{
    ArmPlanningOptions o;
    o.intervals = r.wholeNumber("intervals", o.intervals);
    o.passages = r.wholeNumber("passages", o.passages);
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
}  // namespace

void SerialArmCase::readSections(const JsonReader& root, const QJsonObject& json)
{
    if (root.has("serial-arm")) {
        (void)root.object("serial-arm");  // marks the key as read; the scenario reader checks its inside
        scenario = readSection("serial-arm", [&] { return armScenarioFromJson(json.value("serial-arm").toObject(), false); });
    }
    planning = readArmPlanning(root.objectOrEmpty("serial-arm-planning"));
}

void SerialArmCase::writeSections(QJsonObject& root) const
{
    root["serial-arm"] = armScenarioToJson(scenario);
    root["serial-arm-planning"] = armPlanningToJson(planning);
}

void SerialArmCase::validate(ValidationReport& r) const
{
    validateIk(r);
    ValidationReport plan;
    planning.collectIssues(plan);
    r.merge(plan, "serial-arm-planning.");
}

void SerialArmCase::validateIk(ValidationReport& r) const
{
    const ArmScenario& s = scenario;
    ValidationReport arm;
    s.arm.collectIssues(arm);
    r.merge(arm, "serial-arm.robot.");
    const PathSpec& p = s.pathSpec;
    if (!(p.size > 0) && (p.type == "square" || p.type == "lozenge" || p.type == "circle"))
        r.add("serial-arm.path.size", "serial-arm.path.size: must be > 0 m");
    if (p.type == "polyline" && p.vertices.size() < 2)
        r.add("serial-arm.path.vertices", "serial-arm.path.vertices: a drawn path needs at least 2 waypoints");
    if (p.type == "line" && (p.from - p.to).norm() == 0.0) r.add("serial-arm.path.to", "serial-arm.path.to: must differ from serial-arm.path.from");
    if (p.type != "csv" && p.type != "polyline" && p.count < 2) r.add("serial-arm.path.points", "serial-arm.path.points: must be >= 2");
    // A drawn or read path resampled to one point (0 keeps its points as they are): as its file's reader refuses it.
    if ((p.type == "csv" || p.type == "polyline") && !p.closed && p.count == 1)
        r.add("serial-arm.path.points", "serial-arm.path.points: an open path needs >= 2 points (0: its points as they are)");
    if (p.count > static_cast<std::size_t>(kMaxPathPoints))
        r.add("serial-arm.path.points", "serial-arm.path.points: must be <= " + std::to_string(kMaxPathPoints));
    // Where a shape lies (its size, centre, ends or waypoints): within ±1e6 m (beyond, NaN points crashed the IK).
    const auto within = [&](const Point2& x, const std::string& field) {
        if (!withinPathRange(x)) r.add("serial-arm.path." + field, "serial-arm.path." + field + ": must lie within ±1e6 m");
    };
    if (p.type == "square" || p.type == "lozenge" || p.type == "circle") {
        within(p.centre, "centre");
        // Where the shape reaches, not its centre and size apart (a circle of 9e5 m about x = 9e5 m passed).
        if (withinPathRange(p.centre) && p.size > 0 && !shapeWithinPathRange(p.centre, p.size))
            r.add("serial-arm.path.size", "serial-arm.path.size: the shape reaches beyond ±1e6 m (its centre and size)");
    }
    if (p.type == "line") {
        within(p.from, "from");
        within(p.to, "to");
    }
    if (p.type == "polyline")
        for (std::size_t i = 0; i < p.vertices.size(); ++i) within(p.vertices[i], "vertices[" + std::to_string(i) + "]");
    // These options name their field first in the message ("solver.adaptive_gain.decrement_factor must be > 1").
    r.addThrown("serial-arm.", [&] { s.adaptiveGain.validate(); });
    r.addThrown("serial-arm.", [&] { s.newton.validate(); });
    r.addThrown("serial-arm.", [&] { s.trajectory.validate(); });
}

// ---------------------------------------------------------------------------------------------
// The IK path and the plan.

bool SerialArmCase::ikMatches(const IkRun& ik, std::string* why) const
{
    auto fail = [&](const std::string& reason) {
        if (why) *why = reason;
        return false;
    };
    // Inputs that stop an IK (a drawn path of one point, a count beyond any memory) have none of
    // their own: the one on screen is then of the inputs before (and its path is not built here,
    // where a throw on every refresh of the window closed it).
    ValidationReport inputs;
    validateIk(inputs);
    if (!inputs.ok()) return fail("the IK's inputs are not valid: " + inputs.issues().front().message);
    Path path;
    try {
        path = scenario.buildPath();
    } catch (const std::exception& e) {
        return fail(std::string("the path cannot be built: ") + e.what());
    }
    if (path.points != ik.path.points) return fail("the IK was solved along another path");
    if (!ik.inputs.empty() && ik.inputs != ikInputsFingerprint(scenario))
        return fail("the IK was solved for another arm or IK set-up (link lengths, joint limits, start configuration or method)");
    const SerialArm& arm = scenario.arm;
    if (ik.result.joints.rows() != arm.dof()) return fail("the IK was solved for an arm with another number of joints");
    for (std::size_t i = 0; i < ik.result.size(); ++i) {
        const PointRecord& rec = ik.result.points[i];
        if (rec.status == IkStatus::NotSolved) continue;
        // The same arm puts the configuration where the IK found it (its recorded error); another arm does not.
        const Point2 x = forwardKinematics(arm, ik.result.joints.col(static_cast<Eigen::Index>(i)));
        if ((x - path.points[i]).norm() > 2.0 * rec.error + 1e-9)
            return fail("the IK was solved for another arm (point " + std::to_string(i) + " is off its path point)");
    }
    return true;
}

namespace {
/// The solved path to plan along: `given` (refused when it is of another path or arm), or solved here.
const IkRun& ikPath(const SerialArmCase& arm, const IkRun* given, IkRun& own, const CancelToken* cancel)
{
    if (given) {
        std::string why;
        if (!arm.ikMatches(*given, &why)) throw std::invalid_argument(why + ": solve the IK of this path first");
        return *given;
    }
    PathIkSolver trajectory;
    solveIkPath(arm.scenario, own, trajectory, {}, cancel);
    return own;
}

PathTimingSettings pathTimingSettings(const SerialArmCase& arm, const PlanContext& context)
{
    const ArmPlanningOptions& o = arm.planning;
    o.validate();
    const int dof = arm.scenario.arm.dof();
    PathTimingSettings s;
    s.objective = o.pathObjective;
    s.limits.torqueLower = Eigen::VectorXd::Constant(dof, -o.torqueLimit);
    s.limits.torqueUpper = Eigen::VectorXd::Constant(dof, o.torqueLimit);
    s.limits.maxJointSpeed = o.maxJointSpeed;
    s.limits.maxJointAcceleration = o.maxJointAcceleration;
    s.U = o.u * Eigen::MatrixXd::Identity(dof, dof);
    s.iota = o.iota;
    s.solver = o.reachabilityOnly ? PathSolver::Reachability
               : context.solver == PlannerKind::Ipopt ? PathSolver::Ipopt
                                                      : PathSolver::Barrier;
    s.ipopt = context.planner->ipopt;
    return s;
}
}  // namespace

std::shared_ptr<const TimeEnergyProblem> SerialArmCase::planningProblem(const PathIkResult* ik,
                                                                        std::vector<std::size_t>* passagePathIndices) const
{
    if (!ik) throw std::invalid_argument("the arm is planned along its IK path: solve the IK first");
    const ArmPlanningCase c = armPlanningAlongIkPath(scenario.arm, *ik, planning);
    if (passagePathIndices) *passagePathIndices = c.passagePathIndices;
    return asPlanned(std::make_shared<TimeEnergyProblem>(c.robot, c.settings));
}

PlanRun SerialArmCase::plan(const PlanContext& context) const
{
    IkRun own;
    const IkRun& ik = ikPath(*this, context.ik, own, context.cancel);
    if (planning.timing == ArmTiming::AlongPath) {
        // The samples are the path points, so the offset from the path is the end effector's
        // distance from each point.
        PlanRun run;
        run.robot = kind();
        run.solver = context.solver;
        auto timing = std::make_shared<PathTiming>(
            timeArmAlongPath(scenario.arm, ik.path, ik.result, pathTimingSettings(*this, context), context.cancel));
        run.result = timing->result;
        run.samples = timing->samples;
        run.travelTime = timing->travelTime;
        summariseSamples(run);
        for (std::size_t i = 0; i < run.samples.size(); ++i)
            run.pathOffset = std::max(run.pathOffset, (forwardKinematics(scenario.arm, run.samples[i].p) - ik.path.points[i]).norm());
        run.pathTiming = std::move(timing);
        return run;
    }
    std::vector<std::size_t> passages;
    PlanRun run = planTimeEnergy(kind(), planningProblem(&ik.result, &passages), context);
    run.passagePathIndices = std::move(passages);
    run.pathOffset = pathDeviation(scenario.arm, ik.path, run.samples);
    return run;
}

PlanRun SerialArmCase::initialSolution(const IkRun* given) const
{
    if (planning.timing == ArmTiming::AlongPath)
        throw std::invalid_argument("serial-arm-planning.timing: along the path there is no kinematic initial solution to show "
                                    "(the timing starts from a fraction of the time-optimal profile)");
    IkRun own;
    const IkRun& ik = ikPath(*this, given, own, nullptr);
    std::vector<std::size_t> passages;
    PlanRun run = initialSolutionPlan(kind(), planningProblem(&ik.result, &passages));
    run.passagePathIndices = std::move(passages);
    run.pathOffset = pathDeviation(scenario.arm, ik.path, run.samples);
    return run;
}

std::string SerialArmCase::planCsv(const PlanRun& run) const
{
    if (run.alongPath()) return jointPlanCsvText(run.samples, scenario.arm);
    return jointPlanCsvText(*run.problem, scenario.arm, run.result.z);
}

std::string SerialArmCase::plannerName(PlannerKind kind) const
{
    if (planning.timing != ArmTiming::AlongPath) return displayName(kind);
    // As pathTimingSettings chooses (above).
    if (planning.reachabilityOnly) return "TOPP-RA";
    return kind == PlannerKind::Ipopt ? "Ipopt" : "barrier";
}

std::string SerialArmCase::summaryCase(const PlanRun& run, const IkRun* ik) const
{
    const ArmPlanningOptions& o = planning;
    if (!run.alongPath())
        return format("scenario      %s: %d-joint arm in joint space along its IK path (%zu points, %zu solved), N = %d,\n"
                      "              %zu passage configuration%s (tolerance %g rad), |tau| <= %g N m, weights U = %g I, Q = %g I, iota = %g\n",
                      scenario.name.c_str(), scenario.arm.dof(), ik ? ik->result.size() : 0, ik ? ik->result.solvedCount() : 0,
                      o.intervals, run.passagePathIndices.size(), run.passagePathIndices.size() == 1 ? "" : "s", o.passageTolerance,
                      o.torqueLimit, o.u, o.q, o.iota);
    const PathTiming& t = *run.pathTiming;
    std::string out = format("scenario      %s: %d-joint arm timed along its IK path (%zu points, %.4f m), %s,\n"
                             "              |tau| <= %g N m, joint speed <= %s, acceleration <= %s, weights U = %g I, iota = %g\n",
                             scenario.name.c_str(), scenario.arm.dof(), run.samples.size(), t.grid->joints.s[t.grid->knots() - 1],
                             toString(o.pathObjective).c_str(), o.torqueLimit,
                             o.maxJointSpeed > 0 ? format("%g rad/s", o.maxJointSpeed).c_str() : "(none)",
                             o.maxJointAcceleration > 0 ? format("%g rad/s^2", o.maxJointAcceleration).c_str() : "(none)", o.u, o.iota);
    out += format("joint path    the IK's, smoothed (largest change %.2e rad) and put back on the path (%.1e m)\n",
                  t.grid->smoothingChange, t.grid->smoothingError);
    if (t.timeOptimal.feasible)
        out += format("time-optimal  %.6f s by TOPP-RA reachability (the start and check of the solve)\n", pathTravelTime(*t.grid, t.timeOptimal.b));
    return out;
}

std::string SerialArmCase::summaryCostTerms(const PlanRun& run) const
{
    // Along a fixed path the Q term, sum q'^T Q q' sqrt(b) ds, is concave in b: left out (PathTimingProblem.h).
    return run.alongPath() ? "sum h tau^T U tau; no Q term along a fixed path" : "sum h tau^T U tau + integral of qd^T Q qd dt";
}

std::string SerialArmCase::summaryForces(const PlanRun& run) const
{
    if (run.alongPath())
        return format("peak torque   %s N m\n"
                      "path offset   %.2e m (largest distance of the end effector from its path point)\n",
                      fixedOrExponent(run.peakForce, 3).c_str(), run.pathOffset);
    return format("peak torque   %s N m\n"
                  "path offset   %.4f m (largest distance of the end effector at a sample from the path)\n",
                  fixedOrExponent(run.peakForce, 3).c_str(), run.pathOffset);
}

// ---------------------------------------------------------------------------------------------
// Options under test, command-line flags, studies.

std::vector<ProjectOption> SerialArmCase::options() const
{
    const std::vector<QJsonValue> criteria = optionNames({"none", "joint-centre", "manipulability", "potential-energy"});
    const std::pair<std::string, QJsonValue> seed{"serial-arm.solver.method", QJsonValue("adaptive-gain")};
    const std::pair<std::string, QJsonValue> alongPath{"serial-arm-planning.timing", QJsonValue("path")};
    return {
        {"serial-arm.solver.method", optionNames({"adaptive-gain", "newton"})},
        {"serial-arm.solver.adaptive_gain.objective", optionNames({"distance", "squared-error"}), {seed}},
        {"serial-arm.solver.adaptive_gain.gain_policy", optionNames({"reset", "carry"}), {seed}},
        {"serial-arm.solver.adaptive_gain.overshoot", optionNames({"keep", "reject"}), {seed}},
        {"serial-arm.solver.adaptive_gain.criterion", criteria, {seed}},
        {"serial-arm.solver.newton.criterion", criteria, {{"serial-arm.solver.method", QJsonValue("newton")}}},
        {"serial-arm.trajectory.scheme", optionNames({"chunked", "point-by-point"})},
        {"serial-arm.trajectory.warm_start", optionNames({"auto", "previous", "initial"})},
        {"serial-arm-planning.timing", optionNames({"passages", "path"})},
        {"serial-arm-planning.path_objective", optionNames({"time-energy", "time-optimal"}), {alongPath}},
        {"serial-arm-planning.reachability_only", booleanOption(),
         {alongPath, {"serial-arm-planning.path_objective", QJsonValue("time-optimal")}}},
    };
}

std::vector<OptionExemption> SerialArmCase::optionExemptions() const
{
    return {
        {"serial-arm.format", "the section's kind"},
        {"serial-arm.name", "free text"},
        {"serial-arm.description", "free text"},
        {"serial-arm.robot.type", "fixed per section"},
        {"serial-arm.robot.name", "free text"},
        {"serial-arm.path.type", "the path's shape, each with fields of its own (test_paths, test_io cover every shape)"},
        {"serial-arm.path.closed", "polyline and csv paths only; test_paths covers it"},
        {"serial-arm.path.file", "a file name"},
    };
}

std::vector<FlagSpec> SerialArmCase::flags() const
{
    return {
        {"u", "Weight U on the actuator forces or torques (times identity, default 1e-4).", "W"},
        {"q", "Weight Q on the velocity (times identity, default 1).", "W"},
        {"iota", "Weight on time (default 1).", "W"},
        {"ee-mass", "Arm: its payload mass in kg.", "KG"},
        {"passages", "Arm: intermediate IK configurations to pass (default 4).", "M"},
        {"passage-tolerance", "Arm: tolerance on each passage configuration, rad (default 1e-3).", "RAD"},
        {"torque-limit", "Arm: joint torque limit, N m (default 100).", "NM"},
        {"timing", "Arm: passages (a joint-space motion through --passages IK configurations, default) or path (the IK\n"
                   "path itself timed: the end effector stays on it; al = VariPlan's barrier method, ipopt = Ipopt, on the\n"
                   "convex time-energy problem).", "passages|path"},
        {"path-objective", "Arm along the path (implies --timing path): time-energy (min sum h (iota + tau^T U tau), default)\n"
                           "or time-optimal (min T).", "time-energy|time-optimal"},
        {"reachability-only", "Arm along the path, time-optimal (implies both): TOPP-RA's two passes alone, no optimisation\n"
                              "(the fast mode; its greedy pass is slightly slower than the optimum where a path has corners).", ""},
        {"max-joint-speed", "Arm: bound on every joint's speed, rad/s (default 0: none).", "RAD_S"},
        {"max-joint-acceleration", "Arm: bound on every joint's acceleration, rad/s^2 (default 0: none).", "RAD_S2"},
    };
}

void SerialArmCase::applyFlags(const FlagValues& set)
{
    ArmPlanningOptions& o = planning;
    if (flagSet(set, "passages")) {
        o.passages = flagInteger(set, "passages", 0, 100000, o.passages);
        o.passageIndices.clear();
    }
    if (flagSet(set, "passage-tolerance")) o.passageTolerance = flagNumber(set, "passage-tolerance");
    if (flagSet(set, "torque-limit")) o.torqueLimit = flagNumber(set, "torque-limit");
    if (flagSet(set, "u")) o.u = flagNumber(set, "u");
    if (flagSet(set, "q")) o.q = flagNumber(set, "q");
    if (flagSet(set, "iota")) o.iota = flagNumber(set, "iota");
    if (flagSet(set, "ee-mass")) scenario.arm.payloadMass = flagNumber(set, "ee-mass");
    if (flagSet(set, "max-joint-speed")) o.maxJointSpeed = flagNumber(set, "max-joint-speed");
    if (flagSet(set, "max-joint-acceleration")) o.maxJointAcceleration = flagNumber(set, "max-joint-acceleration");
    if (flagSet(set, "timing")) try {
        o.timing = armTimingFromString(set.at("timing"));
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string("--timing: ") + e.what());
    }
    if (flagSet(set, "path-objective")) try {
        o.pathObjective = pathObjectiveFromString(set.at("path-objective"));
        if (!flagSet(set, "timing")) o.timing = ArmTiming::AlongPath;  // the objective only means something along the path
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(std::string("--path-objective: ") + e.what());
    }
    if (flagSet(set, "reachability-only")) {
        if (flagSet(set, "solver")) throw std::invalid_argument("--reachability-only: TOPP-RA's passes alone, no solver: leave out --solver");
        o.reachabilityOnly = true;
        if (!flagSet(set, "path-objective")) o.pathObjective = PathObjective::TimeOptimal;
        if (!flagSet(set, "timing")) o.timing = ArmTiming::AlongPath;
    }
    if (o.timing == ArmTiming::AlongPath)
        for (const char* flag : {"intervals", "passages", "passage-tolerance", "q", "inner", "continuation", "preconditioner",
                                 "history", "cold-start"})
            if (flagSet(set, flag))
                throw std::invalid_argument(std::string("--") + flag + ": plans through passages only; along the path the path points are "
                                            "the grid (and the timing has no N, passages, Q weight or AL options)");
}

std::vector<StudyParameterSpec> SerialArmCase::studyParameters() const
{
    // The sensitivity shown first: the torque limit along the path (what bounds the timing there),
    // the payload through passages; both apply to either timing. The payload range is 0 .. 4 kg.
    const StudyParameterSpec torque{"torque-limit", "joint torque limit [N m]", {50.0, 60.0, 80.0, 100.0, 120.0, 150.0}};
    const StudyParameterSpec payload{"ee-mass", "payload mass [kg]", {0.0, 0.5, 1.0, 2.0, 3.0, 4.0}};
    if (planning.timing == ArmTiming::AlongPath) return {timeWeightStudy(), torque, payload};
    return {timeWeightStudy(), payload, torque};
}

void SerialArmCase::setStudyParameter(const std::string& id, double v)
{
    if (id == "iota") planning.iota = v;
    else if (id == "ee-mass") scenario.arm.payloadMass = v;
    else if (id == "torque-limit") planning.torqueLimit = v;
    else throw std::invalid_argument("study parameter " + id + " does not apply to the serial arm (iota, ee-mass, torque-limit)");
}

}  // namespace variplan
