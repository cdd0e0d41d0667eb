#include "MotionPlayer.h"

#include "planning/PlannedMotion.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QToolButton>
#include <algorithm>

namespace variplan::gui {

namespace {
constexpr double kSpeeds[] = {0.25, 0.5, 1.0, 2.0, 4.0};
}  // namespace

MotionPlayer::MotionPlayer(const ProjectDocument& doc, std::function<RobotWorkbench&()> robot,
                           std::function<std::shared_ptr<const PlanRun>()> plan, std::function<std::shared_ptr<const IkRun>()> ik,
                           QWidget* parent)
    : QWidget(parent), doc_(doc), robot_(std::move(robot)), plan_(std::move(plan)), ik_(std::move(ik))
{
    row_ = new QHBoxLayout(this);
    row_->setContentsMargins(0, 0, 0, 0);
    play_ = new QToolButton;
    play_->setObjectName("playButton");
    play_->setText(tr("Play"));
    play_->setCheckable(true);
    scrub_ = new QSlider(Qt::Horizontal);
    scrub_->setObjectName("scrub");
    scrub_->setMinimumWidth(120);  // squeezed, it looked like a check box
    speed_ = new QComboBox;
    speed_->addItems({"0.25x", "0.5x", "1x", "2x", "4x"});
    speed_->setCurrentIndex(2);
    label_ = new QLabel;
    label_->setObjectName("playerReadOut");
    row_->addWidget(play_);
    row_->addWidget(scrub_, 1);
    row_->addWidget(new QLabel(tr("speed")));
    row_->addWidget(speed_);
    row_->addWidget(label_);
    connect(play_, &QToolButton::toggled, this, [this](bool on) {
        play_->setText(on ? tr("Pause") : tr("Play"));
        if (on) { playTime_ = 0.0; timer_.start(30); } else timer_.stop();
    });
    connect(&timer_, &QTimer::timeout, this, &MotionPlayer::advance);
    connect(scrub_, &QSlider::valueChanged, this, &MotionPlayer::showAt);
}

void MotionPlayer::addToRow(QWidget* widget) { row_->addWidget(widget); }

void MotionPlayer::setCount(int count)
{
    scrub_->setRange(0, std::max(0, count - 1));
}

void MotionPlayer::setPosition(int index) { scrub_->setValue(index); }
int MotionPlayer::position() const { return scrub_->value(); }

void MotionPlayer::showAt(int index)
{
    // The plan when there is one (a plan of the active robot: the window hands no other), else the
    // IK point of a robot planned along its path.
    const Project& p = doc_.project();
    const auto run = plan_();
    const auto ik = ik_();
    if (run && index >= 0 && index < static_cast<int>(run->samples.size())) {
        const PlannedSample& s = run->samples[static_cast<std::size_t>(index)];
        robot_().showPlannedState(p, s, true);
        label_->setText(tr("sample %1, t = %2 s").arg(index).arg(s.t, 0, 'f', 3));
    } else if (ik && hasIkPath(p)) {
        const QString readOut = robot_().showIkPoint(p, *ik, index);
        if (!readOut.isEmpty()) label_->setText(readOut);
    } else {
        label_->clear();  // nothing of this robot to read (the arm's IK point stayed under the PKM's canvas)
    }
}

void MotionPlayer::showAtTime(double t)
{
    // Between samples: the interval's constant acceleration (planning/PlannedMotion.h), the planned motion itself.
    const auto run = plan_();
    if (!run || run->samples.empty()) return;
    std::size_t k = 0;
    const PlannedSample state = plannedStateAt(run->samples, t, &k);
    {
        const QSignalBlocker quiet(scrub_);  // the slider follows; it does not redraw at the sample
        scrub_->setValue(static_cast<int>(k));
    }
    robot_().showPlannedState(doc_.project(), state, false);  // tau: the robot's inverse dynamics there
    label_->setText(tr("t = %1 s (interval %2)").arg(t, 0, 'f', 3).arg(k));
}

void MotionPlayer::advance()
{
    // Real-time playback of the plan (times the chosen speed); along the IK path otherwise.
    const double speed = kSpeeds[std::clamp(speed_->currentIndex(), 0, 4)];
    const auto run = plan_();
    if (run) {
        playTime_ += timer_.interval() / 1000.0 * speed;
        if (playTime_ > run->travelTime) playTime_ = 0.0;
        showAtTime(playTime_);
    } else if (scrub_->maximum() > 0) {
        scrub_->setValue((scrub_->value() + std::max(1, static_cast<int>(5 * speed))) % (scrub_->maximum() + 1));
    }
}

}  // namespace variplan::gui
