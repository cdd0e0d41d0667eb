#include "run/ProjectRuns.h"

#include "io/PlanCsv.h"
#include "io/TextFormat.h"
#include "model/Kinematics.h"
#include "planning/ArmPlanningCase.h"
#include "planning/AugmentedLagrangian.h"
#include "planning/Continuation.h"
#include "planning/InjectedFault.h"
#include "planning/IpoptSolver.h"

#include <algorithm>
#include <stdexcept>

namespace variplan {

IkRun runIk(const Project& project, const ProgressCallback& progress, const CancelToken* cancel)
{
    IkRun run;
    runIkInto(project, run, progress, cancel);
    return run;
}

void runIkInto(const Project& project, IkRun& run, const ProgressCallback& progress, const CancelToken* cancel)
{
    TrajectorySolver trajectory;
    runIkInto(project, run, trajectory, progress, cancel);
}

void runIkInto(const Project& project, IkRun& run, TrajectorySolver& trajectory, const ProgressCallback& progress,
               const CancelToken* cancel)
{
    const Scenario& s = project.arm;
    run.path = s.buildPath();
    const auto solver = s.makeSolver();
    run.solverName = solver->name();
    run.options = s.resolvedTrajectory();
    trajectory.solveInto(s.arm, run.path, *solver, run.options, run.result, progress, cancel);
}

bool ikMatchesProject(const IkRun& ik, const Project& project, std::string* why)
{
    auto fail = [&](const std::string& reason) {
        if (why) *why = reason;
        return false;
    };
    const Path path = project.arm.buildPath();
    if (path.points != ik.path.points) return fail("the IK was solved along another path");
    const SerialArm& arm = project.arm.arm;
    if (ik.result.joints.rows() != arm.dof()) return fail("the IK was solved for an arm with another number of joints");
    for (std::size_t i = 0; i < ik.result.size(); ++i) {
        const PointRecord& rec = ik.result.points[i];
        if (rec.status == IkStatus::NotSolved) continue;
        // The same arm puts the configuration where the IK found it (its recorded error); another arm does not.
        const Point2 x = forwardKinematics(arm, ik.result.joints.col(static_cast<Eigen::Index>(i)));
        if ((x - path.points[i]).norm() > 2.0 * rec.error + 1e-9) return fail("the IK was solved for another arm (point " + std::to_string(i) + " is off its path point)");
    }
    return true;
}

namespace {
/// Refuses an IK of another path or arm than the project's (runPlan, initialSolutionRun).
void requireMatchingIk(const IkRun& ik, const Project& project)
{
    std::string why;
    if (!ikMatchesProject(ik, project, &why)) throw std::invalid_argument(why + ": solve the IK of this path first");
}

std::shared_ptr<const TimeEnergyProblem> robotProblem(const Project& project, const TrajectoryResult* ik,
                                                      std::vector<std::size_t>* passagePathIndices)
{
    if (project.robot == ProjectRobot::Pkm)
        return std::make_shared<PkmTimeEnergyProblem>(project.pkm.pkm, project.pkm.settings);
    if (project.robot == ProjectRobot::Hexapod)
        return std::make_shared<TimeEnergyProblem>(project.hexapod.robot(), project.hexapod.settings);
    if (!ik) throw std::invalid_argument("the arm is planned along its IK path: solve the IK first");
    const ArmPlanningCase c = armPlanningAlongIkPath(project.arm.arm, *ik, project.armPlanning);
    if (passagePathIndices) *passagePathIndices = c.passagePathIndices;
    return std::make_shared<TimeEnergyProblem>(c.robot, c.settings);
}
}  // namespace

std::shared_ptr<const TimeEnergyProblem> buildPlanningProblem(const Project& project, const TrajectoryResult* ik,
                                                              std::vector<std::size_t>* passagePathIndices)
{
    auto problem = robotProblem(project, ik, passagePathIndices);
    // The error path's test hook (InjectedFault.h): off unless the environment names a stage.
    if (const std::optional<int> stage = injectedNanHessianStage()) return withNanHessianAtStage(*problem, *stage);
    return problem;
}

namespace {
/// Cost, work and peak force of run.samples (cumulative columns: the last sample holds the totals).
void summariseSamples(PlanRun& run)
{
    run.cost = run.samples.back().cost;
    run.work = run.samples.back().work;
    for (const PlannedSample& s : run.samples) run.peakForce = std::max(run.peakForce, s.tau.cwiseAbs().maxCoeff());
}

/// The run's samples and what the summary reports of them, for run.result.z (solved or not).
void describeTrajectory(const Project& project, const IkRun* ik, PlanRun& run)
{
    const TimeEnergyProblem& problem = *run.problem;
    run.samples = problem.samples(run.result.z);
    run.travelTime = problem.travelTime(run.result.z);
    summariseSamples(run);
    if (project.robot == ProjectRobot::SerialArm) run.pathOffset = pathDeviation(project.arm.arm, ik->path, run.samples);
}

PathTimingSettings pathTimingSettings(const Project& project, PlannerKind solver)
{
    const ArmPlanningOptions& o = project.armPlanning;
    o.validate();
    const int dof = project.arm.arm.dof();
    PathTimingSettings s;
    s.objective = o.pathObjective;
    s.limits.torqueLower = Eigen::VectorXd::Constant(dof, -o.torqueLimit);
    s.limits.torqueUpper = Eigen::VectorXd::Constant(dof, o.torqueLimit);
    s.limits.maxJointSpeed = o.maxJointSpeed;
    s.limits.maxJointAcceleration = o.maxJointAcceleration;
    s.U = o.u * Eigen::MatrixXd::Identity(dof, dof);
    s.iota = o.iota;
    s.solver = o.reachabilityOnly ? PathSolver::Reachability : solver == PlannerKind::Ipopt ? PathSolver::Ipopt : PathSolver::Barrier;
    s.ipopt = project.planner.ipopt;
    return s;
}

/// The arm timed along its IK path: the samples are the path points, so the offset from the path
/// is the end effector's distance from each point.
PlanRun planAlongPath(const Project& project, PlannerKind solver, const IkRun& ik, const CancelToken* cancel)
{
    PlanRun run;
    run.robot = project.robot;
    run.solver = solver;
    auto timing = std::make_shared<PathTiming>(timeArmAlongPath(project.arm.arm, ik.path, ik.result, pathTimingSettings(project, solver), cancel));
    run.result = timing->result;
    run.samples = timing->samples;
    run.travelTime = timing->travelTime;
    summariseSamples(run);
    for (std::size_t i = 0; i < run.samples.size(); ++i)
        run.pathOffset = std::max(run.pathOffset, (forwardKinematics(project.arm.arm, run.samples[i].p) - ik.path.points[i]).norm());
    run.pathTiming = std::move(timing);
    return run;
}
}  // namespace

PlanRun runPlan(const Project& project, PlannerKind solver, const IkRun* ik, const PlanProgressCallback& progress,
                const CancelToken* cancel, const Eigen::VectorXd* warmStart)
{
    PlanRun run;
    run.robot = project.robot;
    run.solver = solver;
    IkRun own;
    if (project.robot == ProjectRobot::SerialArm && !ik) {
        own = runIk(project, {}, cancel);
        ik = &own;
    } else if (project.robot == ProjectRobot::SerialArm) {
        requireMatchingIk(*ik, project);
    }
    if (project.robot == ProjectRobot::SerialArm && project.armPlanning.timing == ArmTiming::AlongPath)
        return planAlongPath(project, solver, *ik, cancel);
    run.problem = buildPlanningProblem(project, ik ? &ik->result : nullptr, &run.passagePathIndices);
    const TimeEnergyProblem& problem = *run.problem;
    if (solver == PlannerKind::Ipopt) {
        IpoptOptions o = project.planner.ipopt;
        o.progress = progress;
        o.cancel = cancel;
        run.result = solveWithIpopt(problem, o);
    } else {
        AugmentedLagrangianOptions o = project.planner.al;
        o.describe = [&problem](const Eigen::VectorXd& z, OuterIterationRecord& rec) {
            rec.travelTime = problem.travelTime(z);
            rec.cost = problem.cost(z);
            rec.work = problem.work(z);
        };
        o.progress = progress;
        o.cancel = cancel;
        if (warmStart && warmStart->size() == problem.variableCount()) {
            o.start = *warmStart;
            run.warmStarted = true;
        }
        run.result = solveTimeEnergy(problem, o);
    }
    describeTrajectory(project, ik, run);
    return run;
}

namespace {
/// Largest violation of the equality rows and of the inequality rows and variable bounds at z.
void violations(const NlpProblem& problem, const Eigen::VectorXd& z, double& equality, double& inequality)
{
    Eigen::VectorXd g, gl, gu, xl, xu;
    problem.constraints(z, g);
    problem.constraintBounds(gl, gu);
    problem.variableBounds(xl, xu);
    equality = inequality = 0.0;
    for (Eigen::Index i = 0; i < g.size(); ++i) {
        const double v = std::max({0.0, gl[i] - g[i], g[i] - gu[i]});
        (gl[i] == gu[i] ? equality : inequality) = std::max(gl[i] == gu[i] ? equality : inequality, v);
    }
    for (Eigen::Index i = 0; i < z.size(); ++i) inequality = std::max({inequality, xl[i] - z[i], z[i] - xu[i]});
}
}  // namespace

PlanRun initialSolutionRun(const Project& project, const IkRun* ik)
{
    if (project.robot == ProjectRobot::SerialArm && project.armPlanning.timing == ArmTiming::AlongPath)
        throw std::invalid_argument("arm_planning.timing: along the path there is no kinematic initial solution to show "
                                    "(the timing starts from a fraction of the time-optimal profile)");
    PlanRun run;
    run.robot = project.robot;
    IkRun own;
    if (project.robot == ProjectRobot::SerialArm && !ik) {
        own = runIk(project);
        ik = &own;
    } else if (project.robot == ProjectRobot::SerialArm) {
        requireMatchingIk(*ik, project);
    }
    run.problem = buildPlanningProblem(project, ik ? &ik->result : nullptr, &run.passagePathIndices);
    const TimeEnergyProblem& problem = *run.problem;
    run.result.z = problem.initialPoint();
    run.result.objective = problem.objective(run.result.z);
    violations(problem, run.result.z, run.result.equalityViolation, run.result.inequalityViolation);
    run.result.method = "kinematic initial solution (trapezoidal profile, seed 001 Fig. 7): not optimised";
    run.result.message = run.result.method;
    describeTrajectory(project, ik, run);
    return run;
}

std::string solverLabel(const PlanRun& run)
{
    // Along the arm's path: what timed it (the barrier method in the AL's place, Ipopt, or TOPP-RA alone).
    return run.alongPath() ? toString(run.pathTiming->solver) : toString(run.solver);
}

std::string planCsvText(const Project& project, const PlanRun& run)
{
    if (run.robot == ProjectRobot::Pkm)
        return pkmPlanCsvText(*run.problem, project.pkm.pkm, run.result.z);
    if (run.robot == ProjectRobot::Hexapod) return hexapodPlanCsvText(*run.problem, project.hexapod.hexapod, run.result.z);
    if (run.alongPath()) return jointPlanCsvText(run.samples, project.arm.arm);
    return jointPlanCsvText(*run.problem, project.arm.arm, run.result.z);
}

std::string planSummaryText(const Project& project, const PlanRun& run, const IkRun* ik)
{
    const PlanResult& r = run.result;
    const std::string solver = solverLabel(run);
    std::string out;
    if (run.alongPath()) {
        const ArmPlanningOptions& o = project.armPlanning;
        const PathTiming& t = *run.pathTiming;
        out += format("scenario      %s: %d-joint arm timed along its IK path (%zu points, %.4f m), %s,\n"
                      "              |tau| <= %g N m, joint speed <= %s, acceleration <= %s, weights U = %g I, iota = %g\n",
                      project.arm.name.c_str(), project.arm.arm.dof(), run.samples.size(), t.grid->joints.s[t.grid->knots() - 1],
                      toString(o.pathObjective).c_str(), o.torqueLimit,
                      o.maxJointSpeed > 0 ? format("%g rad/s", o.maxJointSpeed).c_str() : "(none)",
                      o.maxJointAcceleration > 0 ? format("%g rad/s^2", o.maxJointAcceleration).c_str() : "(none)", o.u, o.iota);
        out += format("joint path    the IK's, smoothed (largest change %.2e rad) and put back on the path (%.1e m)\n",
                      t.grid->smoothingChange, t.grid->smoothingError);
        if (t.timeOptimal.feasible)
            out += format("time-optimal  %.6f s by TOPP-RA reachability (the start and check of the solve)\n", pathTravelTime(*t.grid, t.timeOptimal.b));
    } else if (run.robot == ProjectRobot::SerialArm) {
        const ArmPlanningOptions& o = project.armPlanning;
        out += format("scenario      %s: %d-joint arm in joint space along its IK path (%zu points, %zu solved), N = %d,\n"
                      "              %zu passage configurations (tolerance %g rad), |tau| <= %g N m, weights U = %g I, Q = %g I, iota = %g\n",
                      project.arm.name.c_str(), project.arm.arm.dof(), ik ? ik->result.size() : 0,
                      ik ? ik->result.solvedCount() : 0, o.intervals, run.passagePathIndices.size(), o.passageTolerance,
                      o.torqueLimit, o.u, o.q, o.iota);
    } else if (run.robot == ProjectRobot::Hexapod) {
        const HexapodPlanningCase& c = project.hexapod;
        const TimeEnergyWeights& w = c.settings.weights;
        out += format("scenario      %s: 6-leg Gough-Stewart platform in pose coordinates, N = %d, platform %.1f kg, %zu passage poses,\n"
                      "              singularity margin %g, weights U = %g I, Q = %g I, iota = %g, delta = %g\n",
                      c.name.c_str(), c.settings.intervals, c.hexapod.platformMass, c.settings.passages.size(), c.singularityMargin,
                      w.U(0, 0), w.Q(0, 0), w.iota, w.delta);
    } else {
        const PlanningCase& c = project.pkm;
        const TimeEnergyWeights& w = c.settings.weights;
        out += format("scenario      %s, N = %d, EE mass %.1f kg, weights U = %g I, Q = %g I, iota = %g, delta = %g\n",
                      c.name.c_str(), c.settings.intervals, c.pkm.endEffectorMass, w.U(0, 0), w.Q(0, 0), w.iota, w.delta);
    }
    const bool al = run.solver == PlannerKind::AugmentedLagrangian && !run.alongPath();
    const std::string iterations = std::to_string(r.iterations) +
                                   (al ? " outer, " + std::to_string(r.innerIterations) + " inner" : "") + " (" + r.method + ")";
    const char* rates = run.robot == ProjectRobot::SerialArm ? "qd^T Q qd" : run.robot == ProjectRobot::Hexapod ? "pose_d^T Q pose_d" : "v^T Q v";
    // Along a fixed path the Q term, sum q'^T Q q' sqrt(b) ds, is concave in b: left out (PathTimingProblem.h).
    const std::string costTerms = run.alongPath() ? "sum h tau^T U tau; no Q term along a fixed path"
                                                  : std::string("sum h tau^T U tau + integral of ") + rates + " dt";
    out += format("solver        %s: %s (%s)\n"
                  "travel time   %.6f s\n"
                  "cost          %.6f (weighted, not joules: %s)\n"
                  "work          %.6f J (actuator work, integral of |tau . actuator velocity| dt)\n"
                  "objective     %.9g\n"
                  "violation     equality %.2e, inequality %.2e\n",
                  solver.c_str(), toString(r.status).c_str(), r.message.c_str(), run.travelTime, run.cost, costTerms.c_str(), run.work,
                  r.objective, r.equalityViolation, r.inequalityViolation);
    if (run.alongPath())
        out += format("peak torque   %.3f N m\n"
                      "path offset   %.2e m (largest distance of the end effector from its path point)\n",
                      run.peakForce, run.pathOffset);
    else if (run.robot == ProjectRobot::SerialArm)
        out += format("peak torque   %.3f N m\n"
                      "path offset   %.4f m (largest distance of the end effector at a sample from the path)\n",
                      run.peakForce, run.pathOffset);
    else
        out += format("peak force    %.3f N%s\n", run.peakForce, run.robot == ProjectRobot::Hexapod ? " (largest leg force)" : "");
    out += format("iterations    %s\nwall time     %.3f s\n", iterations.c_str(), r.seconds);
    return out;
}

std::string planStatusLine(const PlanRun& run)
{
    // A plan that did not succeed says why (the solver's message: "non-finite force Hessian at stage 3 ...").
    return format("%s %s: T = %.4f s, work %.3f J, cost %.5g, violation %.1e, %.2f s%s%s", solverLabel(run).c_str(),
                  toString(run.result.status).c_str(), run.travelTime, run.work, run.cost,
                  std::max(run.result.equalityViolation, run.result.inequalityViolation), run.result.seconds,
                  run.warmStarted ? format(" (warm start, %d inner iterations)", run.result.innerIterations).c_str() : "",
                  run.succeeded() ? "" : (" -- " + run.result.message).c_str());
}

std::string ikStatusLine(const IkRun& run)
{
    const TrajectoryResult& r = run.result;
    return format("IK %s: %zu/%zu solved, %zu unreachable, worst error %.2e m, %d threads, %.2f ms%s", run.solverName.c_str(),
                  r.solvedCount(), r.size(), r.count(IkStatus::Unreachable), r.worstError(), r.threads, r.wallSeconds * 1e3,
                  r.cancelled ? " (cancelled: partial)" : r.budgetExhausted ? " (iteration budget spent: partial)" : "");
}

}  // namespace variplan
