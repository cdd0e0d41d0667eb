// Fuzz target: random LEGAL projects, planned. The input bytes are choices, not a file: the robot,
// every declared boolean and enumerated option (project/ProjectOptions.h) free, the physical and weight
// parameters each within its documented range, the solver. The property is the option matrix's
// (tests/test_option_matrix.cpp) over the whole space: the plan succeeds or ends with an honest,
// specific status (iteration limit, infeasible), never a numeric breakdown -- no Failed status, no
// non-finite value in the iterate, the objective or the plan's forces. N and the iteration budgets
// are small so an execution takes milliseconds to a second.

#include "FuzzChecks.h"

#include "project/ProjectOptions.h"
#include "run/ProjectRuns.h"
#include "robots/GoughStewartCase.h"
#include "robots/RobotRegistry.h"
#include "robots/PlanarPkmCase.h"
#include "robots/SerialArmCase.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace variplan::fuzz {

namespace {
/// Reads the input as a stream of choices; past its end every choice is 0 (the first value).
class Choices {
public:
    explicit Choices(std::string_view bytes) : bytes_(bytes) {}
    unsigned byte() { return next_ < bytes_.size() ? static_cast<unsigned char>(bytes_[next_++]) : 0u; }
    std::size_t pick(std::size_t count) { return byte() % count; }
    /// Uniform in [lo, hi] on 16 bits.
    double uniform(double lo, double hi)
    {
        const unsigned v = byte() << 8 | byte();
        return lo + (hi - lo) * v / 65535.0;
    }
    /// Log-uniform in [lo, hi] (lo > 0): the scales a physical parameter spans.
    double logUniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }

private:
    std::string_view bytes_;
    std::size_t next_ = 0;
};

/// The physical parameters of a parallel machine's section, each within its documented range.
QJsonObject withMachineParameters(QJsonObject doc, const std::string& section, Choices& in)
{
    const std::string robot = section + ".robot.";
    doc = withField(doc, robot + "friction.viscous", in.uniform(0.0, 50.0));
    doc = withField(doc, robot + "friction.coulomb", in.uniform(0.0, 20.0));
    doc = withField(doc, robot + "friction.smoothing", in.logUniform(1e-5, 1e-1));
    doc = withField(doc, robot + "actuator.pitch", in.logUniform(1e-3, 0.1));
    doc = withField(doc, robot + "actuator.gear_ratio", in.logUniform(0.1, 10.0));
    doc = withField(doc, robot + "actuator.screw_inertia", in.logUniform(1e-7, 1e-3));
    doc = withField(doc, robot + "actuator.motor_inertia", in.logUniform(1e-7, 1e-3));
    doc = withField(doc, robot + "actuator.screw_damping", in.uniform(0.0, 1e-3));
    doc = withField(doc, robot + "actuator.motor_damping", in.uniform(0.0, 1e-3));
    const std::string planning = section + ".planning.";
    doc = withField(doc, planning + "weights.iota", in.logUniform(1e-2, 10.0));
    doc = withField(doc, planning + "weights.delta", in.pick(2) ? in.logUniform(1e-4, 1e-1) : 0.0);
    return doc;
}
}  // namespace

bool fuzzLegalOptions(std::string_view input)
{
    Choices in(input);
    const std::string robot = registeredRobots()[in.pick(registeredRobots().size())].kind;
    Project base = Project::defaults();
    base.activate(robot);
    if (base.isActive<PlanarPkmCase>())
        base.setCase(std::make_unique<PlanarPkmCase>(seed001Case(in.pick(2) ? "seed001-passage" : "seed001-line")));
    base.robotCase<PlanarPkmCase>().settings.intervals = 4 + static_cast<int>(in.pick(7));
    base.robotCase<GoughStewartCase>().settings.intervals = 3 + static_cast<int>(in.pick(2));
    base.robotCase<SerialArmCase>().planning.intervals = 6 + static_cast<int>(in.pick(7));
    base.robotCase<SerialArmCase>().planning.passages = static_cast<int>(in.pick(5));  // fewer than the intervals, as the format requires
    base.planner.al.maxTotalInnerIterations = 400;
    base.planner.ipopt.maxIterations = 100;
    QJsonObject doc = projectToJson(base);
    for (const ProjectOption& o : projectOptions(base.active())) {
        if (in.pick(2))
            for (const auto& [key, v] : o.alongside) doc = withField(doc, key, v);
        doc = withField(doc, o.key, o.values[in.pick(o.values.size())]);
    }
    if (robot == PlanarPkmCase::kKind) doc = withMachineParameters(doc, "planar-pkm", in);
    if (robot == GoughStewartCase::kKind) doc = withMachineParameters(doc, "gough-stewart", in);
    if (robot == SerialArmCase::kKind) {
        // A shorter path and a per-point budget: some legal IK settings take 20 s on 1000 points.
        doc = withField(doc, "serial-arm.path.points", 100);
        doc = withField(doc, "serial-arm.trajectory.iteration_budget_per_point", 5000);
        doc = withField(doc, "serial-arm-planning.torque_limit", in.logUniform(20.0, 500.0));
        doc = withField(doc, "serial-arm-planning.iota", in.logUniform(1e-2, 10.0));
    }
    // A legal document: a rejection or an exception anywhere below is a finding, not a bad input.
    Project project;
    std::optional<IkRun> ik;
    PlanRun run;
    try {
        project = projectFromJson(doc);
        if (const ValidationReport r = validateProject(project); !r.ok()) throw PropertyViolation("a legal document is refused: " + r.text());
        if (robot == SerialArmCase::kKind) {
            ik = runIk(project);
            if (ik->result.count(IkStatus::Converged) != ik->result.size()) return true;  // an honest IK status
        }
        run = runPlan(project, project.planner.solver, ik ? &*ik : nullptr);
    } catch (const PropertyViolation&) {
        throw;
    } catch (const std::exception& e) {
        throw PropertyViolation(std::string("a legal document threw: ") + e.what() + "\n" + QJsonDocument(doc).toJson().toStdString());
    }
    const PlannerKind solver = project.planner.solver;
    const PlanResult& r = run.result;
    const std::string what = robot + " / " + toString(solver) + ": " + toString(r.status) + " (" + r.message + ")";
    if (std::getenv("VARIPLAN_FUZZ_VERBOSE"))  // what each input planned (to find a slow or failing one)
        std::fprintf(stderr, "%s, %.3f s\n%s\n", what.c_str(), r.seconds, QJsonDocument(doc).toJson(QJsonDocument::Compact).constData());
    const bool honest = r.status == PlanStatus::Optimal || r.status == PlanStatus::Acceptable || r.status == PlanStatus::MaxIterations ||
                        r.status == PlanStatus::Infeasible;
    if (!honest) throw PropertyViolation("not an honest status: " + what);
    if (!r.z.allFinite() || !std::isfinite(r.objective)) throw PropertyViolation("a non-finite iterate or objective: " + what);
    for (const PlannedSample& s : run.samples)
        if (!s.tau.allFinite()) throw PropertyViolation("non-finite forces in the plan: " + what);
    return true;
}

}  // namespace variplan::fuzz
