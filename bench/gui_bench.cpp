// variplan-gui-bench: what the window costs on top of the core, measured offscreen in one run.
//  1. live-solve overhead: a 10^5-point IK solve started from the window (run thread, progress feed,
//     30 ms drain, final plots) against the same solve headless, both timed here; median of repeats;
//  2. replots during a run that feeds data: replots per second and the most in any 30 ms window;
//  3. drag re-solve latency on a 1000-point drawn path: mouse-move event to repainted canvas.
// Build with -DVARIPLAN_BUILD_BENCHMARKS=ON; run build/bench/variplan-gui-bench [--repeats R].
#include "ArmCanvas.h"
#include "MainWindow.h"
#include "PlotPanel.h"
#include "RunController.h"
#include "WindowDriver.h"
#include "run/ProjectRuns.h"

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <qcustomplot.h>
#include <mutex>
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
}  // namespace

int main(int argc, char** argv)
{
    if (!std::getenv("QT_QPA_PLATFORM")) setenv("QT_QPA_PLATFORM", "offscreen", 1);
    QApplication app(argc, argv);
    int repeats = 5;
    for (int i = 1; i + 1 < argc; ++i)
        if (std::strcmp(argv[i], "--repeats") == 0) repeats = std::max(1, std::atoi(argv[i + 1]));
    Dialogs dialogs;
    MainWindow w(&dialogs);
    w.resize(1600, 1000);
    w.show();
    QApplication::processEvents();

    // 1. Live-solve overhead, 10^5 points, Newton, one worker per core.
    w.document().edit("bench", [](Project& p) {
        p.arm.method = IkMethod::Newton;
        p.arm.pathSpec.count = 100000;
    });
    waitForRuns(w);
    std::vector<double> headless, copying, live, liveSolver;
    for (int r = 0; r < repeats; ++r) {
        // Solver wall times throughout (TrajectoryResult::wallSeconds), so the rows compare the same span.
        const IkRun run = runIk(w.document().project());
        headless.push_back(run.result.wallSeconds);
        // The same solve with a callback that copies each batch as the window's feed does, no GUI.
        std::mutex m;
        LiveIkBatch feed;
        const IkRun fed = runIk(w.document().project(), [&](const ProgressBatch& b) {
            std::lock_guard lock(m);
            if (feed.indices.capacity() < b.total) {  // as the feed: room for the whole path, once
                feed.indices.reserve(b.total);
                feed.records.reserve(b.total);
                feed.joints.reserve(3 * b.total);
            }
            for (std::size_t j = 0; j < b.indices.size(); ++j) {
                feed.indices.push_back(static_cast<int>(b.indices[j]));
                feed.records.push_back(b.record(j));
                const auto q = b.joints(j);
                feed.joints.insert(feed.joints.end(), q.data(), q.data() + q.size());
            }
        });
        copying.push_back(fed.result.wallSeconds);
        QElapsedTimer t;
        t.start();
        runAndWait(w, "solveIk");
        live.push_back(t.nsecsElapsed() * 1e-9);
        liveSolver.push_back(w.lastIk()->result.wallSeconds);
    }
    const double h = median(headless), c = median(copying), l = median(live), ls = median(liveSolver);
    std::printf("1. live 10^5-point IK solve (Newton, %d threads, median of %d)\n"
                "   headless, solver wall time             %8.2f ms\n"
                "   headless, batches copied as the feed   %8.2f ms  (%+.1f %%)\n"
                "   window, solver wall time               %8.2f ms  (%+.1f %%: the GUI thread drains and paints on the same cores)\n"
                "   window, click to plotted               %8.2f ms  (%+.1f %%: thread start, drain ticks, final plots and repaint)\n",
                w.document().project().arm.trajectory.resolvedThreads(), repeats, h * 1e3, c * 1e3, 100 * (c / h - 1),
                ls * 1e3, 100 * (ls / h - 1), l * 1e3, 100 * (l / h - 1));

    // 2. Replots while a run feeds data: the seed solver on 4 x 10^5 points (about 2 s).
    w.document().edit("bench", [](Project& p) {
        p.arm.method = IkMethod::Seed;
        p.arm.pathSpec.count = 400000;
    });
    waitForRuns(w);
    std::vector<double> replotTimes;
    QElapsedTimer clock;
    QCustomPlot* plot = w.plots().panel("Error and iterations")->plot();
    const auto connection = QObject::connect(plot, &QCustomPlot::afterReplot, [&] { replotTimes.push_back(clock.nsecsElapsed() * 1e-9); });
    clock.start();
    runAndWait(w, "solveIk");
    const double runSeconds = clock.nsecsElapsed() * 1e-9;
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

    // 3. Drag re-solve latency: a drawn path of 1000 points, 200 mouse moves.
    w.document().edit("bench", [](Project& p) {
        p.arm.method = IkMethod::Newton;
        p.arm.pathSpec.count = 1000;
        p.arm.pathSpec.type = "polyline";
        p.arm.pathSpec.vertices = {Point2(0.2, 0.6), Point2(0.5, 0.7), Point2(0.7, 0.4), Point2(0.5, 0.2)};
    });
    runAndWait(w, "solveIk");
    widgets::ArmCanvas* canvas = w.armCanvas();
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
    w.document().markSaved();
    return 0;
}
