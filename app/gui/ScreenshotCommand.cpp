#include "ScreenshotCommand.h"

#include "AnimationDialog.h"
#include "StudyDialog.h"
#include "UserGuide.h"

#include "MainWindow.h"
#include "WindowDriver.h"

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
    auto savePlot = [&](const QString& panel, const QString& name) {
        const QString file = QDir(directory).filePath(name + ".png");
        const bool ok = w.plots().panel(panel)->exportPng(file, 900, 600);
        std::printf("%s %s\n", ok ? "wrote" : "FAILED", qPrintable(file));
        failures += ok ? 0 : 1;
    };
    // Each robot as its workbench shows it off (RobotWorkbench::showcase); the first, the default
    // project's, with its editors and every plot too.
    bool first = true;
    for (const auto& robot : w.robots()) {
        const RobotWorkbench::Showcase show = robot->showcase();
        const std::string kind = robot->kind();
        w.document().edit("Switch robot", [&](Project& p) {
            p.activate(kind);
            if (show.intervals > 0) p.active().setIntervals(show.intervals);
        });
        if (hasIkPath(w.document().project())) runAndWait(w, "solveIk");
        runAndWait(w, show.run);
        if (show.studies) {
            if (hasIkPath(w.document().project())) runAndWait(w, "speedUp");
            runDefaultStudies(w);
        }
        w.showAt(show.sample);
        const QString stem = robot->shortName();
        save(&w, first ? QString("window") : "window-" + stem);  // before the canvas is resized for its own picture
        w.canvas()->resize(show.canvasSize);
        save(w.canvas(), "canvas-" + stem);
        if (first) {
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
            for (widgets::PlotPanel* p : w.plots().panels())
                if (p->plot()->plottableCount() > 0) savePlot(p->title(), "plot-" + fileName(p->title()));  // (another robot's: below)
        }
        for (const QString& panel : show.plots) savePlot(panel, "plot-" + stem + "-" + fileName(panel));
        for (const RobotWorkbench::Showcase::Variant& v : show.variants) {
            const Project before = w.document().project();
            w.document().edit(v.name, [&](Project& p) { p.active().applyFlags(v.flags); });
            runAndWait(w, v.run);
            if (show.studies) runDefaultStudies(w);
            for (const QString& panel : v.plots) savePlot(panel, "plot-" + stem + "-" + v.name + "-" + fileName(panel));
            w.document().edit("Back", [&](Project& p) { p = before; });
        }
        first = false;
    }
    // Help > User guide, and File > Export animation's dialog (as the PKM's plan would open it).
    w.action("userGuide")->trigger();
    if (auto* guide = w.findChild<UserGuide*>()) {
        QApplication::processEvents();
        save(guide, "help-user-guide");
        guide->close();
    }
    AnimationSettings animation;
    animation.directory = QDir::homePath();
    animation.stem = "pkm-line-interior-point-animation";
    AnimationDialog dialog(animation, 1.1221, &w);
    dialog.resize(640, 480);  // the pictures' least size (tests/test_gui_screenshots.cpp)
    dialog.show();
    QApplication::processEvents();
    save(&dialog, "dialog-export-animation");
    dialog.close();
    // Run > Run study's question, as the robot shown last (the five-bar) asks it.
    StudySettings study;
    study.parameter = "ee-mass";
    study.values = {0.25, 0.5, 1.0, 2.0};
    StudyDialog studyDialog(w.document().project().active().studyParameters(), study, &w);
    studyDialog.resize(640, 480);
    studyDialog.show();
    QApplication::processEvents();
    save(&studyDialog, "dialog-run-study");
    w.document().markSaved();
    return failures == 0 ? 0 : 1;
}

}  // namespace variplan::gui
