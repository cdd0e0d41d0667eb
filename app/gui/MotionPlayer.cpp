#include "MotionPlayer.h"

#include "ArmCanvas.h"
#include "HexapodCanvas.h"
#include "PkmCanvas.h"
#include "QtPoints.h"
#include "dynamics/GoughStewartDynamics.h"
#include "model/Kinematics.h"
#include "robots/GoughStewartCase.h"
#include "robots/PlanarPkmCase.h"
#include "robots/SerialArmCase.h"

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

MotionPlayer::MotionPlayer(const ProjectDocument& doc, Canvases canvases, std::function<std::shared_ptr<const PlanRun>()> plan,
                           std::function<std::shared_ptr<const IkRun>()> ik, QWidget* parent)
    : QWidget(parent), doc_(doc), canvases_(canvases), plan_(std::move(plan)), ik_(std::move(ik))
{
    row_ = new QHBoxLayout(this);
    row_->setContentsMargins(0, 0, 0, 0);
    play_ = new QToolButton;
    play_->setObjectName("playButton");
    play_->setText(tr("Play"));
    play_->setCheckable(true);
    scrub_ = new QSlider(Qt::Horizontal);
    scrub_->setObjectName("scrub");
    speed_ = new QComboBox;
    speed_->addItems({"0.25x", "0.5x", "1x", "2x", "4x"});
    speed_->setCurrentIndex(2);
    label_ = new QLabel;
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
    const Project& p = doc_.project();
    const auto run = plan_();
    const auto ik = ik_();
    const bool planned = run && index >= 0 && index < static_cast<int>(run->samples.size());
    if (p.isActive<SerialArmCase>()) {
        Eigen::VectorXd q;
        if (planned && run->robot == SerialArmCase::kKind) {
            q = run->samples[static_cast<std::size_t>(index)].p;
            label_->setText(tr("sample %1, t = %2 s").arg(index).arg(run->samples[static_cast<std::size_t>(index)].t, 0, 'f', 3));
        } else if (ik && index >= 0 && index < static_cast<int>(ik->result.size()) && ik->result.joints.col(index).allFinite()) {
            q = ik->result.joints.col(index);
            const PointRecord& r = ik->result.points[static_cast<std::size_t>(index)];
            label_->setText(tr("point %1: error %2 mm, %3 it., worker %4").arg(index).arg(r.error * 1e3, 0, 'g', 3).arg(r.iterations).arg(r.worker));
        }
        if (q.size() == p.robotCase<SerialArmCase>().scenario.arm.dof()) canvases_.arm->setRobot(toQt(jointPositions(p.robotCase<SerialArmCase>().scenario.arm, q)));
    } else if (planned && run->robot == GoughStewartCase::kKind) {
        const PlannedSample& s = run->samples[static_cast<std::size_t>(index)];
        canvases_.hexapod->setPose(Vector6d(s.p), Vector6d(s.tau));
        label_->setText(tr("sample %1, t = %2 s").arg(index).arg(s.t, 0, 'f', 3));
    } else if (planned && run->robot == PlanarPkmCase::kKind) {
        const PlannedSample& s = run->samples[static_cast<std::size_t>(index)];
        canvases_.pkm->setPose(QPointF(s.p[0], s.p[1]));
        label_->setText(tr("sample %1, t = %2 s").arg(index).arg(s.t, 0, 'f', 3));
    }
}

void MotionPlayer::showAtTime(double t)
{
    // Between samples the planner's motion is the interval's constant acceleration:
    // q(tau) = q_k + w_k tau + v_k tau^2 / 2, so the animation shows the planned motion itself.
    const auto run = plan_();
    if (!run) return;
    const auto& s = run->samples;
    std::size_t k = 0;
    while (k + 1 < s.size() && s[k + 1].t <= t) ++k;
    const double tau = k + 1 < s.size() ? std::clamp(t - s[k].t, 0.0, s[k].h) : 0.0;
    const Eigen::VectorXd q = s[k].p + tau * s[k].w + 0.5 * tau * tau * s[k].v;
    {
        const QSignalBlocker quiet(scrub_);  // the slider follows; it does not redraw at the sample
        scrub_->setValue(static_cast<int>(k));
    }
    if (run->robot == SerialArmCase::kKind) canvases_.arm->setRobot(toQt(jointPositions(doc_.project().robotCase<SerialArmCase>().scenario.arm, q)));
    else if (run->robot == GoughStewartCase::kKind) {
        // Forces between samples: the inverse dynamics at the interpolated state.
        const Vector6d pose(q), rate(s[k].w + tau * s[k].v);
        canvases_.hexapod->setPose(pose, hexapodLegForces(doc_.project().robotCase<GoughStewartCase>().hexapod, pose, rate, Vector6d(s[k].v)));
    } else canvases_.pkm->setPose(QPointF(q[0], q[1]));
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
