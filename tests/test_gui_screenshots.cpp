// The screenshot command as a user runs it: every PNG at least 640 x 480 and not blank; and the batch
// job `setup.sh run` runs without a display: its CSVs, summaries and plots, every run successful.
#include <QDir>
#include <QImage>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QStandardPaths>
#include <QtTest>
#include <utility>

class TestGuiScreenshots : public QObject {
    Q_OBJECT
private slots:
    void screenshotsAreWrittenAndNotBlank()
    {
        QTemporaryDir dir;
        QProcess p;
        p.start(VARIPLAN_GUI, {"--screenshot", dir.path()});
        QVERIFY(p.waitForFinished(300000));
        QCOMPARE(p.exitCode(), 0);
        const QStringList files = QDir(dir.path()).entryList({"*.png"});
        for (const char* must : {"window.png", "canvas-arm.png", "canvas-pkm.png", "editor-robot.png", "plot-torques.png"})
            QVERIFY2(files.contains(must), must);
        QVERIFY(files.size() >= 20);
        for (const QString& f : files) {
            const QImage img(QDir(dir.path()).filePath(f));
            QVERIFY2(img.width() >= 640 && img.height() >= 480, qPrintable(f));
            // Not blank: many distinct colours.
            QSet<QRgb> colours;
            for (int y = 0; y < img.height(); y += 7)
                for (int x = 0; x < img.width(); x += 7) colours.insert(img.pixel(x, y));
            QVERIFY2(colours.size() > 20, qPrintable(f + QString(": %1 colours").arg(colours.size())));
        }
    }

    void theBatchJobWritesEveryPlannersPlans()
    {
        QTemporaryDir dir;
        QProcess p;
        p.start(VARIPLAN_GUI, {"--batch", dir.path()});
        QVERIFY(p.waitForFinished(300000));
        const QString out = QString::fromUtf8(p.readAllStandardOutput());
        QVERIFY2(p.exitCode() == 0, qPrintable(out + QString::fromUtf8(p.readAllStandardError())));
        const QDir d(dir.path());
        for (const char* c : {"pkm-line", "pkm-passage"})
            for (const auto& [solver, shown] : {std::pair{"ipopt", "Ipopt"}, {"interior-point", "interior point"}, {"al", "AL"}}) {
                const QString tag = QString("%1-%2").arg(c, solver);
                QVERIFY2(d.exists(tag + "-plan.csv") && d.exists(tag + "-summary.txt"), qPrintable(tag));
                const QRegularExpression line("== " + tag + ": " + shown + " (optimal|acceptable): T = ");
                QVERIFY2(out.contains(line), qPrintable(tag + "\n" + out));
            }
        QVERIFY(d.exists("pkm-line-interior-point-optimum-trajectory.png") && d.exists("pkm-line-interior-point-initial-force.png"));
        for (const char* f : {"arm-circle-newton-joints.csv", "arm-circle-passages-ipopt-plan.csv", "arm-circle-along-path-ipopt-plan.csv"})
            QVERIFY2(d.exists(f), f);
        // One video per plan when ffmpeg is installed (its frames not kept); a line saying why not otherwise.
        if (QStandardPaths::findExecutable("ffmpeg").isEmpty()) {
            QVERIFY2(out.contains("no animations: MP4 and GIF need ffmpeg"), qPrintable(out));
        } else {
            const QStringList videos = d.entryList({"*-animation.mp4"}, QDir::Files);
            QCOMPARE(videos.size(), 9);  // 2 cases x 3 planners, the arm through its passages, along its path x 2
            for (const QString& v : videos) QVERIFY2(QFileInfo(d.filePath(v)).size() > 10000, qPrintable(v));
            QVERIFY(d.entryList({"*-frames"}, QDir::Dirs).isEmpty());
        }
    }
};

QTEST_GUILESS_MAIN(TestGuiScreenshots)
#include "test_gui_screenshots.moc"
