#include "WindowDriver.h"

#include <QAction>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QThread>

namespace variplan::gui {

bool waitForRuns(MainWindow& window, int timeoutMs)
{
    QElapsedTimer t;
    t.start();
    while (window.runs().isRunning() && t.elapsed() < timeoutMs) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
        QThread::msleep(1);
    }
    QCoreApplication::processEvents();
    return !window.runs().isRunning();
}

bool runAndWait(MainWindow& window, const QString& action, int timeoutMs)
{
    QAction* a = window.action(action);
    if (!a || !a->isEnabled()) return false;
    a->trigger();
    return waitForRuns(window, timeoutMs);
}

bool runDefaultStudies(MainWindow& window, int timeoutMs)
{
    const std::vector<StudyParameterSpec> parameters = window.document().project().active().studyParameters();
    for (std::size_t i = 0; i < std::min<std::size_t>(2, parameters.size()); ++i) {
        StudySettings s;
        s.parameter = parameters[i].id;
        s.values = parameters[i].values;
        if (!window.runStudy(s) || !waitForRuns(window, timeoutMs)) return false;
    }
    return true;
}

}  // namespace variplan::gui
