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

}  // namespace variplan::gui
