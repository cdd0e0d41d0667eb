#include "ScreenshotCommand.h"

#include "ArmCanvas.h"
#include "HexapodCanvas.h"
#include "MainWindow.h"
#include "PkmCanvas.h"
#include "WindowDriver.h"
#include "robots/GoughStewartCase.h"
#include "robots/PlanarPkmCase.h"
#include "robots/SerialArmCase.h"

#include <QApplication>
#include <qcustomplot.h>
#include <QDir>
#include <QDockWidget>
#include <QScrollArea>
#include <QTextStream>
#include <cstdio>

namespace variplan::gui {

namespace {
QString fileName(const QString& title) { return title.toLower().replace(' ', '-').replace('/', '-'); }
}

int writeScreenshots(const QString& directory)
{
    QDir().mkpath(directory);
    Dialogs quiet;  // never asked: no file is opened and nothing is unsaved at the end
    MainWindow w(&quiet);
    w.resize(1600, 1000);
    w.show();
    QApplication::processEvents();
    int failures = 0;
    auto save = [&](QWidget* widget, const QString& name) {
        widget->repaint();
        const QImage image = widget->grab().toImage();
        const QString file = QDir(directory).filePath(name + ".png");
        const bool ok = !image.isNull() && image.save(file);
        std::printf("%s %s (%dx%d)\n", ok ? "wrote" : "FAILED", qPrintable(file), image.width(), image.height());
        failures += ok ? 0 : 1;
    };
    // Arm: solve the circle, plan it with the AL, then compare with Ipopt so every plot has data.
    runAndWait(w, "solveIk");
    runAndWait(w, "compare");
    runAndWait(w, "speedUp");
    runAndWait(w, "study");
    w.showAt(12);
    save(&w, "window");
    w.armCanvas()->resize(900, 700);
    save(w.armCanvas(), "canvas-arm");
    for (QDockWidget* d : w.findChildren<QDockWidget*>()) {
        if (d->widget() && d->widget()->inherits("variplan::widgets::PlotPanel")) continue;
        d->show();
        d->raise();
        // The whole editor, not the part its scroll area shows: taken out of it for the picture.
        auto* scroll = qobject_cast<QScrollArea*>(d->widget());
        QWidget* content = scroll && scroll->widget() ? scroll->takeWidget() : d->widget();
        content->resize(std::max(640, content->sizeHint().width()), std::max(480, content->sizeHint().height()));
        if (scroll) content->show();
        save(content, "editor-" + fileName(d->windowTitle()));
        if (scroll) scroll->setWidget(content);
    }
    for (widgets::PlotPanel* p : w.plots().panels()) {
        if (p->plot()->plottableCount() == 0) continue;  // a panel of another robot (the hexapod's legs): pictured below
        const QString file = QDir(directory).filePath("plot-" + fileName(p->title()) + ".png");
        const bool ok = p->exportPng(file, 900, 600);
        std::printf("%s %s\n", ok ? "wrote" : "FAILED", qPrintable(file));
        failures += ok ? 0 : 1;
    }
    // Arm timed along its path (time-energy, the barrier method): its path speed under the velocity
    // limit curve, its torques at their limits, its studies; then back to the passages for the rest.
    w.document().edit("Plan along the path", [](Project& p) { p.robotCase<SerialArmCase>().planning.timing = ArmTiming::AlongPath; });
    runAndWait(w, "planAl");
    runAndWait(w, "study");  // along the path: iota and the torque limit
    for (const char* panel : {"Timing", "Torques", "Power and energy", "Pareto front", "Sensitivity"}) {
        const QString file = QDir(directory).filePath("plot-arm-along-path-" + fileName(panel) + ".png");
        const bool ok = w.plots().panel(panel)->exportPng(file, 900, 600);
        std::printf("%s %s\n", ok ? "wrote" : "FAILED", qPrintable(file));
        failures += ok ? 0 : 1;
    }
    w.document().edit("Plan through passages", [](Project& p) { p.robotCase<SerialArmCase>().planning.timing = ArmTiming::ThroughPassages; });
    // PKM: switch robots, plan seed001-line, show the machine mid-way.
    w.document().edit("Switch robot", [](Project& p) { p.activate(PlanarPkmCase::kKind); });
    runAndWait(w, "planAl");
    w.showAt(15);
    save(&w, "window-pkm");  // before the canvas is resized for its own picture
    w.pkmCanvas()->resize(900, 700);
    save(w.pkmCanvas(), "canvas-pkm");
    // Gough-Stewart platform: seed001-hexapod planned with Ipopt on 12 intervals, drawn mid-motion
    // with its legs coloured by force, and its leg lengths and forces plotted.
    w.document().edit("Switch robot", [](Project& p) {
        p.activate(GoughStewartCase::kKind);
        p.robotCase<GoughStewartCase>().settings.intervals = 12;
    });
    runAndWait(w, "planIpopt");
    w.showAt(6);
    save(&w, "window-hexapod");
    w.hexapodCanvas()->resize(1000, 760);
    save(w.hexapodCanvas(), "canvas-hexapod");
    for (const char* panel : {"Leg lengths", "Torques", "Manipulability"}) {
        const QString file = QDir(directory).filePath("plot-hexapod-" + fileName(panel) + ".png");
        const bool ok = w.plots().panel(panel)->exportPng(file, 900, 600);
        std::printf("%s %s\n", ok ? "wrote" : "FAILED", qPrintable(file));
        failures += ok ? 0 : 1;
    }
    w.document().markSaved();
    return failures == 0 ? 0 : 1;
}

}  // namespace variplan::gui
