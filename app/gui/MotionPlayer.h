#pragma once
// The player under the canvas: Play / Pause, the scrub slider and the playback speed; the active
// robot draws itself at a path point, a planned sample or a time between samples. It reads the
// runs through callbacks when it draws, so it never shows a plan the window has since dropped.

#include "ProjectDocument.h"
#include "robots/RobotWorkbench.h"
#include "run/ProjectRuns.h"

#include <QTimer>
#include <QWidget>
#include <functional>
#include <memory>

class QComboBox;
class QHBoxLayout;
class QLabel;
class QSlider;
class QToolButton;

namespace variplan::gui {

class MotionPlayer : public QWidget {
    Q_OBJECT
public:
    /// robot: the active robot's workbench; plan: the plan to play, null when there is none or it
    /// is stale; ik: the last IK run, or null.
    MotionPlayer(const ProjectDocument& doc, std::function<RobotWorkbench&()> robot, std::function<std::shared_ptr<const PlanRun>()> plan,
                 std::function<std::shared_ptr<const IkRun>()> ik, QWidget* parent = nullptr);

    /// Draws the robot at path point / sample `index` (the slider moves there too).
    void showAt(int index);
    /// Draws the robot on the planned motion at time t (s), between samples too.
    void showAtTime(double t);
    /// The slider spans `count` positions (path points or samples), kept where it was if it can be.
    void setCount(int count);
    void setPosition(int index);
    int position() const;
    /// A widget at the row's end (the batch replay's pace).
    void addToRow(QWidget* widget);

private:
    void advance();

    const ProjectDocument& doc_;
    std::function<RobotWorkbench&()> robot_;
    std::function<std::shared_ptr<const PlanRun>()> plan_;
    std::function<std::shared_ptr<const IkRun>()> ik_;
    QHBoxLayout* row_ = nullptr;
    QToolButton* play_ = nullptr;
    QSlider* scrub_ = nullptr;
    QComboBox* speed_ = nullptr;
    QLabel* label_ = nullptr;
    QTimer timer_;
    double playTime_ = 0.0;  ///< s into the plan's motion
};

}  // namespace variplan::gui
