#pragma once
// File > Export animation and the batch job's videos: the robot moving along a plan in real time
// (frame k at t = k / fps, between samples on the planned constant accelerations), or along the
// arm's IK path over a chosen duration. Frames are drawn by the robot's own canvas, the one the
// window shows, fitted at the video's size and given back as it was; PNG frames always, MP4 and
// GIF through ffmpeg when it is installed (looked for on PATH at run time).

#include "robots/RobotWorkbench.h"
#include "run/ProjectRuns.h"

#include <QImage>
#include <QSize>
#include <QString>
#include <QStringList>
#include <functional>

namespace variplan::gui {

struct AnimationSettings {
    double fps = 25.0;
    QSize size{960, 720};  ///< pixels
    /// The IK path has no timing: it is played over this many seconds (without a plan).
    double pathSeconds = 5.0;
    bool mp4 = true;   ///< with ffmpeg
    bool gif = false;  ///< with ffmpeg
    QString directory;
    /// Files: <stem>-frames/frame-00000.png ..., <stem>.mp4, <stem>.gif.
    QString stem = "animation";
    /// Keep the PNG frames (the batch job keeps only the video).
    bool keepFrames = true;
};

struct AnimationResult {
    bool ok = false;
    int frames = 0;
    QString framesDirectory;  ///< empty when not kept
    QStringList videos;       ///< MP4 / GIF written
    QString message;          ///< what was written, or what failed and why
};

/// ffmpeg's full path, or empty when it is not installed.
QString ffmpegProgram();
/// "MP4 and GIF need ffmpeg, which is not installed (apt-get install ffmpeg)", or empty when it is.
QString ffmpegMissingNote();

/// The number of frames the settings give for the plan (real time) or the IK path.
int animationFrames(const PlanRun* plan, const AnimationSettings& settings);

/// The caption drawn on every frame: the robot, the solver and the time.
QString animationCaption(const Project& project, const PlanRun* plan, double t, int pathPoint = -1);
/// The robot's canvas resized to `size` and fitted while it lives, drawn into frames (the caption
/// painted on top); its size and view are given back when it goes.
class CanvasAtSize {
public:
    CanvasAtSize(RobotWorkbench& robot, QSize size);
    ~CanvasAtSize();
    CanvasAtSize(const CanvasAtSize&) = delete;
    CanvasAtSize& operator=(const CanvasAtSize&) = delete;
    /// The canvas as it is drawn now, with `caption` in its bottom-right corner.
    QImage frame(const QString& caption) const;

private:
    RobotWorkbench& robot_;
    QSize size_;
    QSize oldSize_;
    struct SavedView;
    std::unique_ptr<SavedView> view_;
};

/// Writes the animation of `plan` (or, null, of the arm along `ik`) as the settings say. The robot
/// is left drawn at the last frame; the window redraws its own position after. `progress`: frames
/// done and total, after each frame; returning false stops the export (nothing encoded).
AnimationResult exportAnimation(RobotWorkbench& robot, const Project& project, const PlanRun* plan, const IkRun* ik,
                                const AnimationSettings& settings, const std::function<bool(int, int)>& progress = {});

}  // namespace variplan::gui
