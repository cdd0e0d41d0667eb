#include "AnimationExport.h"

#include "CanvasView.h"
#include "planning/PlannedMotion.h"

#include <QDir>
#include <QFile>
#include <QPainter>
#include <QProcess>
#include <QStandardPaths>
#include <algorithm>
#include <cmath>

namespace variplan::gui {

namespace {

/// Runs ffmpeg on the frames into `target` through a temporary file, so a failed encode leaves an
/// earlier video of the same name as it was. Returns an empty string or what failed.
QString encode(const QString& ffmpeg, const QString& frames, double fps, const QStringList& filter, const QString& format,
               const QString& target)
{
    const QString partial = target + ".part";
    QStringList args = {"-hide_banner", "-loglevel", "error", "-y", "-framerate", QString::number(fps, 'g', 10), "-i",
                        QDir(frames).filePath("frame-%05d.png")};
    args << filter << "-f" << format << partial;
    QProcess p;
    p.start(ffmpeg, args);
    // A minute is far beyond any plan's frames (hundreds) at the sizes a dialog offers.
    if (!p.waitForFinished(120000) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
        const QString why = QString::fromLocal8Bit(p.readAllStandardError()).trimmed();
        p.kill();
        QFile::remove(partial);
        return QObject::tr("ffmpeg failed on %1: %2").arg(QFileInfo(target).fileName(), why.isEmpty() ? p.errorString() : why);
    }
    QFile::remove(target);
    if (!QFile::rename(partial, target)) return QObject::tr("could not write %1").arg(target);
    return {};
}

}  // namespace

QString ffmpegProgram() { return QStandardPaths::findExecutable("ffmpeg"); }

QString ffmpegMissingNote()
{
    return ffmpegProgram().isEmpty() ? QObject::tr("MP4 and GIF need ffmpeg, which is not installed (apt-get install ffmpeg)")
                                     : QString();
}

int animationFrames(const PlanRun* plan, const AnimationSettings& s)
{
    const double seconds = plan && !plan->samples.empty() ? plan->samples.back().t : s.pathSeconds;
    return animationFrameCount(seconds, s.fps);
}

QString animationCaption(const Project& project, const PlanRun* plan, double t, int pathPoint)
{
    const QString robot = QString::fromStdString(project.active().title());
    if (plan) return QObject::tr("%1, %2 plan: t = %3 s").arg(robot, QString::fromStdString(solverDisplayName(*plan))).arg(t, 0, 'f', 3);
    return QObject::tr("%1 along its IK path: point %2").arg(robot).arg(pathPoint);
}

struct CanvasAtSize::SavedView {
    widgets::CanvasView::View view;
};

CanvasAtSize::CanvasAtSize(RobotWorkbench& robot, QSize size) : robot_(robot), size_(size)
{
    QWidget* canvas = robot_.canvas();
    oldSize_ = canvas->size();
    if (auto* view = qobject_cast<widgets::CanvasView*>(canvas)) view_ = std::make_unique<SavedView>(SavedView{view->view()});
    canvas->resize(size_);
    if (auto* view = qobject_cast<widgets::CanvasView*>(canvas)) view->fitAll();
}

CanvasAtSize::~CanvasAtSize()
{
    QWidget* canvas = robot_.canvas();
    canvas->resize(oldSize_);
    if (auto* view = qobject_cast<widgets::CanvasView*>(canvas); view && view_) view->setView(view_->view);
}

QImage CanvasAtSize::frame(const QString& caption) const
{
    QImage image(size_, QImage::Format_RGB32);
    image.fill(Qt::white);
    robot_.canvas()->render(&image);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    QFont font = painter.font();
    font.setPixelSize(std::max(11, size_.height() / 40));
    painter.setFont(font);
    // Bottom right: the canvases keep their legends top left and their scale bottom left.
    const QRect text = painter.fontMetrics().boundingRect(caption).adjusted(-6, -4, 6, 4);
    const QRect box(QPoint(size_.width() - text.width() - 10, size_.height() - text.height() - 10), text.size());
    painter.fillRect(box, QColor(255, 255, 255, 220));
    painter.setPen(Qt::black);
    painter.drawText(box, Qt::AlignCenter, caption);
    return image;
}

AnimationResult exportAnimation(RobotWorkbench& robot, const Project& project, const PlanRun* plan, const IkRun* ik,
                                const AnimationSettings& s, const std::function<bool(int, int)>& progress)
{
    AnimationResult result;
    if (plan && plan->samples.empty()) plan = nullptr;
    if (!plan && !(ik && ik->result.size() > 0 && hasIkPath(project))) {
        result.message = QObject::tr("there is no plan (and no IK path) to animate");
        return result;
    }
    if (!(s.fps > 0.0 && s.fps <= 240.0) || s.size.width() < 16 || s.size.height() < 16 || s.size.width() > 7680 ||
        s.size.height() > 4320) {
        result.message = QObject::tr("frame rate 1..240 fps and size 16x16..7680x4320 pixels");
        return result;
    }
    const QString framesDir = QDir(s.directory).filePath(s.stem + "-frames");
    QDir(framesDir).removeRecursively();  // frames of an earlier export would mix with these
    if (!QDir().mkpath(framesDir)) {
        result.message = QObject::tr("cannot create %1").arg(framesDir);
        return result;
    }
    const int total = animationFrames(plan, s);
    {
        CanvasAtSize canvas(robot, s.size);
        for (int k = 0; k < total; ++k) {
            QString caption;
            if (plan) {
                const double t = animationFrameTime(k, s.fps, plan->samples.back().t);
                robot.showPlannedState(project, plannedStateAt(plan->samples, t), false);
                caption = animationCaption(project, plan, t);
            } else {
                const int n = static_cast<int>(ik->result.size());
                const int index = total > 1 ? static_cast<int>(std::lround(static_cast<double>(k) * (n - 1) / (total - 1))) : 0;
                robot.showIkPoint(project, *ik, index);
                caption = animationCaption(project, nullptr, 0.0, index);
            }
            const QString file = QDir(framesDir).filePath(QString("frame-%1.png").arg(k, 5, 10, QChar('0')));
            if (!canvas.frame(caption).save(file, "PNG")) {
                result.message = QObject::tr("could not write %1").arg(file);
                return result;
            }
            result.frames = k + 1;
            if (progress && !progress(k + 1, total)) {
                result.message = QObject::tr("stopped after %1 of %2 frames").arg(k + 1).arg(total);
                return result;
            }
        }
    }
    QStringList failures;
    const QString ffmpeg = ffmpegProgram();
    if ((s.mp4 || s.gif) && ffmpeg.isEmpty()) failures << ffmpegMissingNote();
    if (!ffmpeg.isEmpty()) {
        const QDir out(s.directory);
        if (s.mp4) {
            // H.264 needs even sizes; yuv420p plays everywhere.
            const QString target = out.filePath(s.stem + ".mp4");
            const QString why = encode(ffmpeg, framesDir, s.fps,
                                       {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p"}, "mp4", target);
            why.isEmpty() ? void(result.videos << target) : void(failures << why);
        }
        if (s.gif) {
            // One palette made from the frames themselves: the canvas's few colours stay true.
            const QString target = out.filePath(s.stem + ".gif");
            const QString why = encode(ffmpeg, framesDir, s.fps, {"-vf", "split[a][b];[a]palettegen[p];[b][p]paletteuse"}, "gif", target);
            why.isEmpty() ? void(result.videos << target) : void(failures << why);
        }
    }
    if (s.keepFrames) {
        result.framesDirectory = framesDir;
    } else {
        QDir(framesDir).removeRecursively();
    }
    result.ok = failures.isEmpty() || (!s.mp4 && !s.gif);
    QStringList written;
    if (s.keepFrames) written << QObject::tr("%1 frames in %2").arg(result.frames).arg(framesDir);
    for (const QString& v : result.videos) written << v;
    result.message = written.join(", ") + (failures.isEmpty() ? QString() : (written.isEmpty() ? "" : "; ") + failures.join("; "));
    return result;
}

}  // namespace variplan::gui
