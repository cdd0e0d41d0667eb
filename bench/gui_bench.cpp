// variplan-gui-bench: what the window costs on top of the core, measured offscreen in one run.
//  1. live-solve overhead: a 10^5-point IK solve started from the window (run thread, progress feed,
//     30 ms drain, final plots) against the same solve headless, both timed here; median of repeats;
//  2. replots during a run that feeds data: replots per second and the most in any 30 ms window;
//  3. drag re-solve latency on a 1000-point drawn path: mouse-move event to repainted canvas;
//  4. the hexapod's Plan at N = 30 clicked in the window, click to plotted, against the plan headless.
// Build with -DVARIPLAN_BUILD_BENCHMARKS=ON; run build/bench/variplan-gui-bench [--repeats R].
#include "ArmCanvas.h"
#include "MainWindow.h"
#include "PlotPanel.h"
#include "RunController.h"
#include "WindowDriver.h"
#include "robots/RobotCase.h"
#include "robots/RobotRegistry.h"
#include "run/ProjectRuns.h"

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QThread>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <qcustomplot.h>
#include <map>
#include <mutex>
#include <string>
#include <vector>

using namespace variplan;
using namespace variplan::gui;

namespace {
double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}
double percentile(std::vector<double> v, double p)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
}
double threadCpuMs()
{
    timespec c{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c);
    return c.tv_sec * 1e3 + c.tv_nsec * 1e-6;
}

/// Accounts the GUI thread's CPU per event (receiver class, event type) while `watching`, so the
/// live-solve measurement can say what the window did while the workers ran.
class AccountingApplication : public QApplication {
public:
    using QApplication::QApplication;
    bool watching = false;
    std::map<std::string, double> cpuByEvent;
    bool notify(QObject* receiver, QEvent* event) override
    {
        if (!watching || depth_ > 0) return QApplication::notify(receiver, event);
        // The key first: a receiver may delete itself inside its event.
        const std::string key = std::string(receiver->metaObject()->className()) + " event " + std::to_string(static_cast<int>(event->type()));
        ++depth_;
        const double t0 = threadCpuMs();
        const bool r = QApplication::notify(receiver, event);
        cpuByEvent[key] += threadCpuMs() - t0;
        --depth_;
        return r;
    }

private:
    int depth_ = 0;
};
}  // namespace

int main(int argc, char** argv)
{
    if (!std::getenv("QT_QPA_PLATFORM")) setenv("QT_QPA_PLATFORM", "offscreen", 1);
    AccountingApplication app(argc, argv);
    int repeats = 5;
    int only = 0;  // --part N runs one measurement (for a profiler); 0 runs all four
    for (int i = 1; i + 1 < argc; ++i) {
        if (std::strcmp(argv[i], "--repeats") == 0) repeats = std::max(1, std::atoi(argv[i + 1]));
        if (std::strcmp(argv[i], "--part") == 0) only = std::atoi(argv[i + 1]);
    }
    const auto runs = [only](int part) { return only == 0 || only == part; };
    Dialogs dialogs;
    MainWindow w(&dialogs);
    w.resize(1600, 1000);
    w.show();
    QApplication::processEvents();

    // 1. Live-solve overhead, 10^5 points, Newton: one worker per core (the GUI thread competes
    //    with them for the cores), then one core left to the GUI thread. The headless and the
    //    window's solves alternate, so both see the same machine state.
    const auto cpuMs = threadCpuMs;
    const int cores = std::max(1, QThread::idealThreadCount());
    std::printf("1. live 10^5-point IK solve (Newton), median of %d; solver wall times unless said\n", repeats);
    if (runs(1)) for (const int threads : cores > 1 ? std::vector<int>{cores, cores - 1} : std::vector<int>{1}) {
        w.document().edit("bench", [threads](Project& p) {
            p.active().ikScenario()->method = IkMethod::Newton;
            p.active().ikScenario()->pathSpec.count = 100000;
            p.active().ikScenario()->trajectory.threads = threads;
        });
        waitForRuns(w);
        runAndWait(w, "solveIk");  // the window's buffers exist from here on, as in a session
        std::vector<double> headless, live, liveSolver, guiCpu;
        // The headless solve runs as the CLI's does, on the calling (here the main) thread, and
        // reuses its buffers as the window does.
        IkRun headlessRun;
        for (int r = 0; r < repeats; ++r) {
            runIkInto(w.document().project(), headlessRun);
            headless.push_back(headlessRun.result.wallSeconds);
            double cpuAtStart = 0.0, cpuAtEnd = 0.0;
            const auto k0 = QObject::connect(&w.runs(), &RunController::started, [&] { cpuAtStart = cpuMs(); app.watching = true; });
            const auto k1 = QObject::connect(&w.runs(), &RunController::ikFinished, [&] { cpuAtEnd = cpuMs(); app.watching = false; });
            QElapsedTimer t;
            t.start();
            runAndWait(w, "solveIk");
            live.push_back(t.nsecsElapsed() * 1e-9);
            QObject::disconnect(k0);
            QObject::disconnect(k1);
            liveSolver.push_back(w.lastIk()->result.wallSeconds);
            guiCpu.push_back(cpuAtEnd - cpuAtStart);
        }
        const double h = median(headless), l = median(live), ls = median(liveSolver);
        std::printf("   %d worker%s%s\n"
                    "     headless                         %8.2f ms\n"
                    "     from the window                  %8.2f ms  (%+.1f %%)\n"
                    "     window, click to plotted         %8.2f ms  (thread start, drain ticks, final plots, repaint)\n"
                    "     GUI thread CPU, start to handled %8.2f ms\n",
                    threads, threads > 1 ? "s" : "", threads < cores ? " (a core left to the GUI thread)" : " (one per core)",
                    h * 1e3, ls * 1e3, 100 * (ls / h - 1), l * 1e3, median(guiCpu));
        if (std::getenv("VARIPLAN_BENCH_EVENTS")) {
            for (const auto& [key, ms] : app.cpuByEvent) std::printf("       %-50s %8.2f ms per run\n", key.c_str(), ms / repeats);
            app.cpuByEvent.clear();
        }
    }
    w.document().edit("bench", [](Project& p) { p.active().ikScenario()->trajectory.threads = 0; });

    if (runs(2)) {
        // 2. Replots while a run feeds data: the seed solver on 4 x 10^5 points (about 2 s).
        w.document().edit("bench", [](Project& p) {
            p.active().ikScenario()->method = IkMethod::AdaptiveGain;
            p.active().ikScenario()->pathSpec.count = 400000;
        });
        waitForRuns(w);
        std::vector<double> replotTimes;
        QElapsedTimer clock;
        QCustomPlot* plot = w.plots().panel("Error and iterations")->plot();
        // A replot's instant is its start (the window spaces the starts; a replot's own length varies).
        const auto connection = QObject::connect(plot, &QCustomPlot::beforeReplot, [&] { replotTimes.push_back(clock.nsecsElapsed() * 1e-9); });
        double replotBusy = 0.0, replotStart = 0.0;
        const auto c1 = QObject::connect(plot, &QCustomPlot::beforeReplot, [&] { replotStart = clock.nsecsElapsed() * 1e-9; });
        const auto c2 = QObject::connect(plot, &QCustomPlot::afterReplot, [&] { replotBusy += clock.nsecsElapsed() * 1e-9 - replotStart; });
        timespec cpu0{}, cpu1{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu0);
        clock.start();
        app.watching = true;
        runAndWait(w, "solveIk");
        app.watching = false;
        const double runSeconds = clock.nsecsElapsed() * 1e-9;
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu1);
        QObject::disconnect(c1);
        QObject::disconnect(c2);
        const double guiCpu = (cpu1.tv_sec - cpu0.tv_sec) + 1e-9 * (cpu1.tv_nsec - cpu0.tv_nsec);
        QObject::disconnect(connection);
        int mostIn30ms = 0;
        for (std::size_t i = 0; i < replotTimes.size(); ++i) {
            int n = 0;
            for (std::size_t j = i; j < replotTimes.size() && replotTimes[j] < replotTimes[i] + 0.030; ++j) ++n;
            mostIn30ms = std::max(mostIn30ms, n);
        }
        std::vector<double> gaps;
        for (std::size_t i = 1; i < replotTimes.size(); ++i) gaps.push_back(replotTimes[i] - replotTimes[i - 1]);
        std::printf("2. replots of one plot during a %.2f s run that feeds 4 x 10^5 points\n"
                    "   %zu replots: %.1f per second, at most %d in any 30 ms, median gap %.1f ms, largest gap %.1f ms\n",
                    runSeconds, replotTimes.size(), replotTimes.size() / runSeconds, mostIn30ms, median(gaps) * 1e3,
                    gaps.empty() ? 0.0 : *std::max_element(gaps.begin(), gaps.end()) * 1e3);
        std::printf("   GUI thread CPU %.0f ms (%.1f ms per replot), inside this plot's replot %.0f ms\n", guiCpu * 1e3,
                    replotTimes.empty() ? 0.0 : guiCpu * 1e3 / replotTimes.size(), replotBusy * 1e3);
        if (std::getenv("VARIPLAN_BENCH_EVENTS")) {
            for (const auto& [key, ms] : app.cpuByEvent) std::printf("       %-50s %8.2f ms\n", key.c_str(), ms);
            app.cpuByEvent.clear();
        }
        // What that drawing costs the solve: the same run headless and from the window, alternating
        // (both cores to the workers; the GUI thread replots ~27 times a second beside them).
        std::vector<double> headless, live;
        IkRun headlessRun;
        for (int r = 0; r < 5; ++r) {
            runIkInto(w.document().project(), headlessRun);
            headless.push_back(headlessRun.result.wallSeconds);
            runAndWait(w, "solveIk");
            live.push_back(w.lastIk()->result.wallSeconds);
        }
        std::printf("   the same solve headless %.0f ms, from the window drawing live %.0f ms (%+.1f %%), medians of 5\n",
                    median(headless) * 1e3, median(live) * 1e3, 100 * (median(live) / median(headless) - 1));

    }
    if (runs(3)) {
        // 3. Drag re-solve latency: a drawn path of 1000 points, 200 mouse moves.
        w.document().edit("bench", [](Project& p) {
            p.active().ikScenario()->method = IkMethod::Newton;
            p.active().ikScenario()->pathSpec.count = 1000;
            p.active().ikScenario()->pathSpec.type = "polyline";
            p.active().ikScenario()->pathSpec.vertices = {Point2(0.2, 0.6), Point2(0.5, 0.7), Point2(0.7, 0.4), Point2(0.5, 0.2)};
        });
        runAndWait(w, "solveIk");
        auto* canvas = w.findChild<widgets::ArmCanvas*>();  // the default project: the arm along its path
        const QPointF from = canvas->toScreen({0.5, 0.7});
        QMouseEvent press(QEvent::MouseButtonPress, from, canvas->mapToGlobal(from), Qt::LeftButton, Qt::LeftButton, {});
        QApplication::sendEvent(canvas, &press);
        std::vector<double> latency;
        for (int k = 1; k <= 200; ++k) {
            const QPointF at = from + QPointF(0.5 * k, 0.25 * k);
            QMouseEvent move(QEvent::MouseMove, at, canvas->mapToGlobal(at), Qt::NoButton, Qt::LeftButton, {});
            QElapsedTimer t;
            t.start();
            QApplication::sendEvent(canvas, &move);  // edit, re-solve, plots, synchronous canvas repaint
            latency.push_back(t.nsecsElapsed() * 1e-6);
        }
        QMouseEvent release(QEvent::MouseButtonRelease, from, canvas->mapToGlobal(from), Qt::LeftButton, Qt::NoButton, {});
        QApplication::sendEvent(canvas, &release);
        waitForRuns(w);
        std::printf("3. drag re-solve, 1000-point drawn path, 200 moves: median %.2f ms, 95th percentile %.2f ms, max %.2f ms\n",
                    median(latency), percentile(latency, 0.95), *std::max_element(latency.begin(), latency.end()));
    }
    if (runs(4)) {
        // 4. The hexapod's Plan (N = 30, the default planner) clicked in the window: click to the plan
        //    plotted against the same plan headless (runPlan, what the CLI runs), alternating.
        const std::string hexapod = loadRobotCase("hexapod-lift-and-turn")->kind();  // the robot of that built-in
        w.document().edit("bench", [&](Project& p) {
            p.activate(hexapod);
            p.active().setIntervals(30);
        });
        waitForRuns(w);
        const PlannerKind planner = w.document().project().planner.solver;
        std::vector<double> headless, click, solver;
        for (int r = 0; r < repeats; ++r) {
            const PlanRun run = runPlan(w.document().project(), planner);
            headless.push_back(run.result.seconds);
            QElapsedTimer t;
            t.start();
            runAndWait(w, "plan");
            QApplication::processEvents();  // the plots' and canvas' repaint
            click.push_back(t.nsecsElapsed() * 1e-9);
            solver.push_back(w.lastPlan(planner)->result.seconds);
        }
        std::printf("4. the hexapod's Plan (hexapod-lift-and-turn, N = 30, %s), median of %d\n"
                    "     headless (runPlan)               %8.1f ms\n"
                    "     from the window (solver)         %8.1f ms\n"
                    "     window, click to plotted         %8.1f ms\n",
                    toString(planner).c_str(), repeats, median(headless) * 1e3, median(solver) * 1e3,
                    median(click) * 1e3);
    }
    w.document().markSaved();
    return 0;
}
