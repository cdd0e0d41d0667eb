// variplan: the workbench window. `--batch DIR` runs the main job headless, `--screenshot DIR`
// writes the screenshots; both work without a display (offscreen platform).
#include "BatchJob.h"
#include "MainWindow.h"
#include "ScreenshotCommand.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QLocale>
#include <QStandardPaths>
#include <cstdlib>
#include <cstring>

int main(int argc, char** argv)
{
    // Decide the platform before QApplication exists: the headless modes need no display.
    bool headless = false;
    for (int i = 1; i < argc; ++i)
        headless |= std::strcmp(argv[i], "--batch") == 0 || std::strcmp(argv[i], "--screenshot") == 0 ||
                    std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0 || std::strcmp(argv[i], "--version") == 0 ||
                    std::strcmp(argv[i], "-v") == 0;  // help and version print, they need no display either
    if (headless && !std::getenv("QT_QPA_PLATFORM")) setenv("QT_QPA_PLATFORM", "offscreen", 1);
    QLocale::setDefault(QLocale::c());  // numbers read and written with '.', whatever the desktop's locale
    QApplication app(argc, argv);
    QApplication::setApplicationName("VariPlan");
    QApplication::setOrganizationName("VariPlan");
    QApplication::setApplicationVersion(VARIPLAN_VERSION);
    QCommandLineParser p;
    p.setApplicationDescription("VariPlan: trajectory planning workbench (seed 000 IK, seed 001 time-energy planning).");
    p.addHelpOption();
    p.addVersionOption();
    p.addPositionalArgument("PROJECT", "Project, scenario or planning file, or a built-in name, to open.", "[PROJECT]");
    p.addOptions({{"batch", "Run the main job headless: CSVs, summaries, plot PNGs and (with ffmpeg) an MP4 per plan into DIR.", "DIR"},
                  {"screenshot", "Write the window's screenshots (PNG) into DIR, offscreen, and quit.", "DIR"}});
    p.process(app);
    if (p.isSet("batch")) return variplan::gui::runBatchJob(p.value("batch"));
    if (p.isSet("screenshot")) return variplan::gui::writeScreenshots(p.value("screenshot"));
    variplan::gui::MainWindow window(nullptr, QStandardPaths::writableLocation(QStandardPaths::AppDataLocation));
    window.show();
    window.offerRecovery();
    window.start(p.positionalArguments().isEmpty() ? QString() : p.positionalArguments().front());
    return app.exec();
}
