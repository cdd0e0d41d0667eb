// File > Export animation (issue 24 item 5): the robot moving along the shown plan in real time,
// frame k at t = k / fps, drawn by the window's own canvas; PNG frames always, MP4 and GIF through
// ffmpeg when it is installed, and the menu and the dialog say when it is not.

#include "AnimationDialog.h"
#include "AnimationExport.h"
#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "PlanarPkmCanvas.h"
#include "WindowDriver.h"
#include "robots/PlanarPkmCase.h"
#include "run/ProjectRuns.h"

#include <QAction>
#include <QCheckBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <set>

using namespace variplan;
using namespace variplan::gui;

namespace {

QStringList framesIn(const QString& dir)
{
    return QDir(dir).entryList({"frame-*.png"}, QDir::Files, QDir::Name);
}

/// Pixels that differ by more than a shade in any channel.
int differingPixels(const QImage& a, const QImage& b)
{
    const QImage x = a.convertToFormat(QImage::Format_RGB32), y = b.convertToFormat(QImage::Format_RGB32);
    if (x.size() != y.size()) return x.width() * x.height();
    int n = 0;
    for (int r = 0; r < x.height(); ++r)
        for (int c = 0; c < x.width(); ++c) {
            const QRgb p = x.pixel(c, r), q = y.pixel(c, r);
            if (std::abs(qRed(p) - qRed(q)) > 8 || std::abs(qGreen(p) - qGreen(q)) > 8 || std::abs(qBlue(p) - qBlue(q)) > 8) ++n;
        }
    return n;
}

/// The end effector at time t from the plan CSV's own columns (x, y, vx, vy, ax, ay at the
/// samples; constant acceleration on each interval): independent of the exporter's interpolation.
QPointF eeAtFromCsv(const std::string& csv, double t)
{
    QStringList lines = QString::fromStdString(csv).split('\n', Qt::SkipEmptyParts);
    const QStringList header = lines.takeFirst().split(',');
    auto col = [&](const char* n) { return header.indexOf(n); };
    std::vector<std::vector<double>> rows;
    for (const QString& l : lines) {
        std::vector<double> r;
        for (const QString& f : l.split(',')) r.push_back(f.toDouble());
        rows.push_back(r);
    }
    std::size_t k = 0;
    while (k + 1 < rows.size() && rows[k + 1][col("t")] <= t) ++k;
    const auto& r = rows[k];
    const double tau = k + 1 < rows.size() ? std::min(t - r[col("t")], r[col("h")]) : 0.0;
    return {r[col("x")] + r[col("vx")] * tau + 0.5 * r[col("ax")] * tau * tau,
            r[col("y")] + r[col("vy")] * tau + 0.5 * r[col("ay")] * tau * tau};
}

/// Keeps PATH as it was (a test hides ffmpeg by emptying it).
struct PathGuard {
    QByteArray path = qgetenv("PATH");
    ~PathGuard() { qputenv("PATH", path); }
};

}  // namespace

class TestGuiAnimation : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void framesShowTheRobotAtTheirTimeAsTheCanvasDrawsIt()
    {
        QTemporaryDir dir;
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        QVERIFY(runAndWait(w, "planInteriorPoint"));
        const auto run = w.shownRun();
        QVERIFY(run && run->succeeded());
        AnimationSettings s;
        s.fps = 10.0;
        s.size = QSize(320, 240);
        s.directory = dir.path();
        s.stem = "line";
        s.mp4 = s.gif = !ffmpegProgram().isEmpty();
        d.animationAnswer = s;
        w.action("exportAnimation")->trigger();
        // The dialog was offered the plan's travel time and a name after the case and solver.
        QCOMPARE(d.offeredPlanSeconds, run->travelTime);
        QCOMPARE(d.offeredAnimation.stem, QString("pkm-line-interior-point-animation"));
        QVERIFY2(d.errors.isEmpty(), qPrintable(d.errors.join("; ")));

        // Real time: frame k at k / fps, the last one at the travel time itself (the end pose).
        const QStringList frames = framesIn(dir.filePath("line-frames"));
        const int expected = static_cast<int>(std::ceil(run->travelTime * s.fps)) + 1;
        QCOMPARE(frames.size(), expected);
        const QImage first(dir.filePath("line-frames/" + frames.first()));
        const QImage last(dir.filePath("line-frames/" + frames.last()));
        QCOMPARE(first.size(), s.size);
        QCOMPARE(last.size(), s.size);
        std::set<QRgb> colours;
        for (int y = 0; y < first.height(); y += 3)
            for (int x = 0; x < first.width(); x += 3) colours.insert(first.pixel(x, y));
        QVERIFY2(colours.size() > 20, "a blank frame");
        QVERIFY2(differingPixels(first, last) > 200, "the robot did not move between the first and the last frame");

        // Frame k is the canvas drawn with the end effector where the plan has it at k / fps.
        auto* canvas = qobject_cast<widgets::PlanarPkmCanvas*>(w.canvas());
        QVERIFY(canvas);
        const std::string csv = planCsvText(w.document().project(), *run);
        for (int k : {0, expected / 2, expected - 1}) {
            const double t = std::min(k / s.fps, run->travelTime);
            const QImage exported(dir.filePath("line-frames/" + frames[k]));
            QImage drawn, other;
            {
                CanvasAtSize at(w.activeRobot(), s.size);
                canvas->setPose(eeAtFromCsv(csv, t));
                drawn = at.frame(animationCaption(w.document().project(), run.get(), t));
                canvas->setPose(eeAtFromCsv(csv, t + 0.25));
                other = at.frame(animationCaption(w.document().project(), run.get(), t));
            }
            const int off = differingPixels(exported, drawn);
            QVERIFY2(off < 20, qPrintable(QString("frame %1: %2 pixels differ from the canvas drawn at t = %3 s").arg(k).arg(off).arg(t)));
            // The comparison can tell: a quarter of a second later the robot is elsewhere.
            if (k < expected - 3) QVERIFY(differingPixels(exported, other) > 100);
        }
        // The window's canvas has its size back.
        QVERIFY(w.canvas()->size() != s.size);

        if (!ffmpegProgram().isEmpty()) {
            QVERIFY(QFileInfo(dir.filePath("line.mp4")).size() > 1000);
            QVERIFY(QFileInfo(dir.filePath("line.gif")).size() > 1000);
            QVERIFY(!QFile::exists(dir.filePath("line.mp4.part")));
        }
        QVERIFY2(w.statusSummary().contains("frames"), qPrintable(w.statusSummary()));
        w.document().markSaved();
    }

    void withoutFfmpegTheMenuAndTheDialogSaySoAndFramesAreStillWritten()
    {
        PathGuard keep;
        QTemporaryDir empty, dir;
        qputenv("PATH", empty.path().toLocal8Bit());  // no ffmpeg on it
        QVERIFY(ffmpegProgram().isEmpty());
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        QMenu* file = w.menuBar()->findChild<QMenu*>();
        QVERIFY(file);
        emit file->aboutToShow();
        QVERIFY2(w.action("exportAnimation")->text().contains("no ffmpeg"), qPrintable(w.action("exportAnimation")->text()));

        AnimationSettings defaults;
        defaults.directory = dir.path();
        AnimationDialog dialog(defaults, 1.2);
        auto* mp4 = dialog.findChild<QCheckBox*>("animationMp4");
        auto* note = dialog.findChild<QLabel*>("animationFfmpegNote");
        QVERIFY(mp4 && note);
        QVERIFY(!mp4->isEnabled() && !mp4->isChecked());
        QVERIFY(note->text().contains("apt-get install ffmpeg"));
        QVERIFY(!dialog.settings().mp4 && !dialog.settings().gif);

        useSmallPkm(w);
        QVERIFY(runAndWait(w, "planIpopt"));
        AnimationSettings s = dialog.settings();
        s.fps = 5.0;
        s.size = QSize(200, 150);
        s.stem = "plain";
        d.animationAnswer = s;
        w.action("exportAnimation")->trigger();
        QVERIFY2(d.errors.isEmpty(), qPrintable(d.errors.join("; ")));
        QCOMPARE(framesIn(dir.filePath("plain-frames")).size(), static_cast<int>(std::ceil(w.shownRun()->travelTime * 5.0)) + 1);
        QVERIFY(!QFile::exists(dir.filePath("plain.mp4")));
        w.document().markSaved();
    }

    void theDialogCountsTheFramesAsTheUserTypes()
    {
        AnimationSettings defaults;
        defaults.directory = QDir::tempPath();
        AnimationDialog dialog(defaults, 2.0);  // a plan of 2 s
        auto* fps = dialog.findChild<QDoubleSpinBox*>("animationFps");
        auto* frames = dialog.findChild<QLabel*>("animationFrames");
        QVERIFY(fps && frames);
        QVERIFY(!dialog.findChild<QDoubleSpinBox*>("animationPathSeconds")->isVisibleTo(&dialog));  // real time: no duration asked
        fps->selectAll();
        QTest::keyClicks(fps, "12");
        QCOMPARE(dialog.settings().fps, 12.0);
        QVERIFY2(frames->text().startsWith("25 frames of 960 x 720"), qPrintable(frames->text()));  // 0, 1/12, ..., 2 s
    }

    void theArmAlongItsIkPathWithoutAPlan()
    {
        QTemporaryDir dir;
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        QVERIFY(runAndWait(w, "solveIk"));
        QVERIFY(w.lastIk() && !w.shownRun());
        AnimationSettings s;
        s.fps = 5.0;
        s.pathSeconds = 2.0;
        s.size = QSize(240, 180);
        s.directory = dir.path();
        s.stem = "path";
        s.mp4 = s.gif = false;
        d.animationAnswer = s;
        w.action("exportAnimation")->trigger();
        QVERIFY2(d.errors.isEmpty(), qPrintable(d.errors.join("; ")));
        QCOMPARE(d.offeredPlanSeconds, 0.0);  // the dialog asks for the path's duration
        const QStringList frames = framesIn(dir.filePath("path-frames"));
        QCOMPARE(frames.size(), 11);
        // The first frame is the arm at the first path point, as the canvas draws it there.
        QImage drawn;
        {
            CanvasAtSize at(w.activeRobot(), s.size);
            w.activeRobot().showIkPoint(w.document().project(), *w.lastIk(), 0);
            drawn = at.frame(animationCaption(w.document().project(), nullptr, 0.0, 0));
        }
        QVERIFY(differingPixels(QImage(dir.filePath("path-frames/" + frames.first())), drawn) < 20);
        QVERIFY(differingPixels(QImage(dir.filePath("path-frames/" + frames.first())),
                                QImage(dir.filePath("path-frames/" + frames[5]))) > 100);
    }

    void nothingToAnimateSaysWhy()
    {
        ScriptedDialogs d;
        MainWindow w(&d);
        w.show();
        useSmallPkm(w);
        d.animationAnswer = AnimationSettings{};
        w.action("exportAnimation")->trigger();
        QCOMPARE(d.errors.size(), 1);
        QVERIFY2(d.errors.front().contains("plan first"), qPrintable(d.errors.front()));
        QCOMPARE(d.offeredPlanSeconds, -1.0);  // no dialog before the reason
        w.document().markSaved();
    }
};

QTEST_MAIN(TestGuiAnimation)
#include "test_gui_animation.moc"
