#include "BatchJob.h"

#include "AnimationExport.h"
#include "ProjectDocument.h"
#include "robots/RobotWorkbench.h"

#include "PlotPanel.h"
#include "io/FileIo.h"
#include "io/JointCsv.h"
#include "project/Project.h"
#include "run/ProjectRuns.h"

#include <QDir>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <qcustomplot.h>

namespace variplan::gui {

namespace {
struct Series {
    explicit Series(QString n) : name(std::move(n)) {}
    QString name;
    QVector<double> x, y;
    bool scatter = false;
};

const QColor kColours[] = {QColor(31, 119, 180), QColor(255, 127, 14), QColor(44, 160, 44), QColor(214, 39, 40)};

bool savePlot(const QString& file, const QString& title, const QString& x, const QString& y, const std::vector<Series>& series)
{
    widgets::PlotPanel panel(title, x, y);
    for (std::size_t i = 0; i < series.size(); ++i) {
        panel.graph(static_cast<int>(i), series[i].name, kColours[i % 4], false, series[i].scatter);
        panel.setData(static_cast<int>(i), series[i].x, series[i].y);
    }
    panel.plot()->rescaleAxes();
    // A margin above and below the data: a peak (a torque at its limit) is not drawn on the frame.
    const QCPRange range = panel.plot()->yAxis->range();
    const double pad = 0.05 * std::max(range.size(), 1e-9);
    panel.plot()->yAxis->setRange(range.lower - pad, range.upper + pad);
    const bool ok = panel.exportPng(file, 900, 600);
    std::printf("  %s %s\n", ok ? "plot" : "FAILED plot", qPrintable(file));
    return ok;
}

/// Khoukhi et al.'s (2005) figures for one set of samples (the optimum, or the initial trapezoidal solution).
bool pkmFigures(const QString& base, const QString& what, const std::vector<PlannedSample>& s)
{
    Series path("end effector"), vx("vx"), vy("vy"), speed("|v|"), f1("F1"), f2("F2"), work("actuator work");
    for (const PlannedSample& p : s) {
        path.x << p.p[0]; path.y << p.p[1];
        vx.x << p.t; vx.y << p.w[0];
        vy.x << p.t; vy.y << p.w[1];
        speed.x << p.t; speed.y << p.w.norm();
        f1.x << p.t; f1.y << p.tau[0];
        f2.x << p.t; f2.y << p.tau[1];
        work.x << p.t; work.y << p.work;
    }
    path.scatter = true;
    bool ok = savePlot(base + "-trajectory.png", "Trajectory (" + what + ")", "x [m]", "y [m]", {path});
    ok &= savePlot(base + "-velocity.png", "Velocity (" + what + ")", "time [s]", "velocity [m/s]", {vx, vy, speed});
    ok &= savePlot(base + "-force.png", "Actuator forces (" + what + ")", "time [s]", "force [N]", {f1, f2});
    ok &= savePlot(base + "-energy.png", "Actuator work (" + what + ")", "time [s]", "work [J]", {work});
    return ok;
}
/// The arm timed along its path: its path speed under the velocity limit curve and TOPP-RA's
/// time-optimal profile, and its joint torques over time.
bool pathTimingFigures(const QString& base, const PlanRun& run)
{
    const PathTiming& t = *run.pathTiming;
    Series speed("path speed"), limit("velocity limit curve"), fastest("time-optimal (TOPP-RA)");
    for (int i = 0; i < t.grid->knots(); ++i) {
        const double s = t.grid->joints.s[i];
        speed.x << s; speed.y << std::sqrt(std::max(run.result.z[i], 0.0));
        if (std::isfinite(t.timeOptimal.maximumVelocity[i])) { limit.x << s; limit.y << std::sqrt(t.timeOptimal.maximumVelocity[i]); }
        if (t.timeOptimal.feasible) { fastest.x << s; fastest.y << std::sqrt(std::max(t.timeOptimal.b[i], 0.0)); }
    }
    std::vector<Series> torques;
    for (int j = 0; j < t.grid->dof(); ++j) {
        torques.emplace_back(QString("tau%1").arg(j + 1));
        for (const PlannedSample& p : run.samples) { torques.back().x << p.t; torques.back().y << p.tau[j]; }
    }
    bool ok = savePlot(base + "-path-speed.png", "Path speed along the path", "path length s [m]", "path speed [m/s]", {speed, limit, fastest});
    ok &= savePlot(base + "-torques.png", "Joint torques along the path", "time [s]", "torque [N m]", torques);
    return ok;
}

/// Each plan as a video (when ffmpeg is installed), drawn by the robot's own canvas as the window
/// shows it: a document and workbenches of its own, offscreen.
class PlanAnimations {
public:
    explicit PlanAnimations(const QDir& out) : out_(out), robots_(makeRobotWorkbenches(doc_)) {}
    bool enabled() const { return !ffmpegProgram().isEmpty(); }
    bool write(const Project& project, const PlanRun& run, const std::string& tag)
    {
        for (const auto& robot : robots_) {
            if (robot->kind() != run.robot) continue;
            doc_.reset(project, {});
            robot->show(project);
            robot->drawPlan(&run, project);
            AnimationSettings s;
            s.directory = out_.absolutePath();
            s.stem = QString::fromStdString(tag) + "-animation";
            s.size = QSize(800, 600);
            s.keepFrames = false;
            const AnimationResult r = exportAnimation(*robot, project, &run, nullptr, s);
            std::printf("  %s %s\n", r.ok ? "animation" : "FAILED animation", qPrintable(r.ok ? r.videos.join(", ") : r.message));
            return r.ok;
        }
        return false;
    }

private:
    QDir out_;
    ProjectDocument doc_;
    std::vector<std::unique_ptr<RobotWorkbench>> robots_;
};

}  // namespace

int runBatchJob(const QString& directory)
{
    QDir().mkpath(directory);
    const QDir out(directory);
    PlanAnimations animations(out);
    if (!animations.enabled()) std::printf("== no animations: %s\n", qPrintable(ffmpegMissingNote()));
    auto path = [&](const QString& name) { return out.filePath(name).toStdString(); };
    bool ok = true;
    for (const char* shape : {"square", "lozenge", "circle"}) {
        const std::string name = std::string("arm-") + shape;
        for (const IkMethod method : {IkMethod::AdaptiveGain, IkMethod::Newton}) {
            Project p = loadProject(name);
            ArmScenario& scenario = *p.active().ikScenario();  // the parallel variational-IK paper's arm: planned along its IK path
            scenario.method = method;
            const IkRun run = runIk(p);
            const std::string tag = name + "-" + toString(method);
            writeFileAtomically(path(QString::fromStdString(tag + "-joints.csv")), jointCsvText(run.path, run.result));
            writeFileAtomically(path(QString::fromStdString(tag + "-summary.txt")), ikStatusLine(run) + "\n");
            std::printf("== %s: %s\n", tag.c_str(), ikStatusLine(run).c_str());
            std::vector<Series> joints;
            Series error("error");
            for (int d = 0; d < scenario.arm.dof(); ++d) {
                Series q(QString("q%1").arg(d + 1));
                for (Eigen::Index i = 0; i < run.result.joints.cols(); ++i) {
                    q.x << static_cast<double>(i);
                    q.y << run.result.joints(d, i) * 180.0 / std::numbers::pi;
                }
                joints.push_back(q);
            }
            for (std::size_t i = 0; i < run.result.size(); ++i) {
                error.x << static_cast<double>(i);
                error.y << run.result.points[i].error * 1e3;
            }
            error.scatter = true;
            const QString base = out.filePath(QString::fromStdString(tag));
            ok &= savePlot(base + "-joint-angles.png", QString::fromStdString("Joint angles along " + name + " (" + toString(method) + ")"),
                           "path point", "joint angle [deg]", joints);
            ok &= savePlot(base + "-errors.png", QString::fromStdString("IK error along " + name + " (" + toString(method) + ")"),
                           "path point", "error [mm]", {error});
        }
    }
    auto plan = [&](const Project& p, PlannerKind solver, const std::string& tag, bool figures) {
        const PlanRun run = runPlan(p, solver);
        writeFileAtomically(path(QString::fromStdString(tag + "-plan.csv")), planCsvText(p, run));
        writeFileAtomically(path(QString::fromStdString(tag + "-summary.txt")), planSummaryText(p, run, nullptr));
        std::printf("== %s: %s\n", tag.c_str(), planStatusLine(run).c_str());
        ok &= run.succeeded();
        const QString base = out.filePath(QString::fromStdString(tag));
        if (run.alongPath()) ok &= pathTimingFigures(base, run);
        if (animations.enabled() && run.succeeded()) ok &= animations.write(p, run, tag);
        if (figures) {
            ok &= pkmFigures(base + "-optimum", "optimum", run.samples);
            ok &= pkmFigures(base + "-initial", "initial trapezoidal solution", run.problem->samples(run.problem->initialPoint()));
        }
    };
    for (const char* c : {"pkm-line", "pkm-passage"})
        for (PlannerKind solver : {PlannerKind::Ipopt, PlannerKind::InteriorPoint, PlannerKind::AugmentedLagrangian})
            plan(loadProject(c), solver, std::string(c) + "-" + toString(solver), std::string(c) == "pkm-line");
    plan(loadProject("arm-circle"), PlannerKind::Ipopt, "arm-circle-passages-ipopt", false);
    // The circle's own timing (the end effector on the path): VariPlan's barrier method and Ipopt.
    Project along = loadProject("arm-circle");
    along.active().applyFlags({{"timing", "path"}});  // as `variplan-cli plan --timing path`
    for (PlannerKind solver : {PlannerKind::AugmentedLagrangian, PlannerKind::Ipopt})
        plan(along, solver, "arm-circle-along-path-" + toString(solver), false);
    std::printf("== CSVs, summaries, plot PNGs%s in %s\n", animations.enabled() ? " and animations (MP4)" : "", qPrintable(out.absolutePath()));
    return ok ? 0 : 1;
}

}  // namespace variplan::gui
