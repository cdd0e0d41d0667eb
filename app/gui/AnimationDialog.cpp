#include "AnimationDialog.h"

#include "planning/PlannedMotion.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>

namespace variplan::gui {

AnimationDialog::AnimationDialog(const AnimationSettings& defaults, double planSeconds, QWidget* parent)
    : QDialog(parent), base_(defaults), planSeconds_(planSeconds)
{
    setWindowTitle(tr("Export animation"));
    auto* form = new QFormLayout;
    fps_ = new QDoubleSpinBox;
    fps_->setObjectName("animationFps");
    fps_->setRange(1.0, 240.0);
    fps_->setDecimals(1);
    fps_->setSuffix(tr(" fps"));
    fps_->setValue(defaults.fps);
    width_ = new QSpinBox;
    width_->setObjectName("animationWidth");
    width_->setRange(16, 7680);
    width_->setSuffix(" px");
    width_->setValue(defaults.size.width());
    height_ = new QSpinBox;
    height_->setObjectName("animationHeight");
    height_->setRange(16, 4320);
    height_->setSuffix(" px");
    height_->setValue(defaults.size.height());
    auto* size = new QHBoxLayout;
    size->addWidget(width_);
    size->addWidget(new QLabel("x"));
    size->addWidget(height_);
    pathSeconds_ = new QDoubleSpinBox;
    pathSeconds_->setObjectName("animationPathSeconds");
    pathSeconds_->setRange(0.5, 600.0);
    pathSeconds_->setSuffix(" s");
    pathSeconds_->setValue(defaults.pathSeconds);
    pathSeconds_->setToolTip(tr("The IK path has no timing of its own: it is played over this duration."));
    mp4_ = new QCheckBox(tr("MP4 (H.264)"));
    mp4_->setObjectName("animationMp4");
    gif_ = new QCheckBox(tr("GIF"));
    gif_->setObjectName("animationGif");
    ffmpegNote_ = new QLabel;
    ffmpegNote_->setObjectName("animationFfmpegNote");
    ffmpegNote_->setWordWrap(true);
    const QString missing = ffmpegMissingNote();
    mp4_->setEnabled(missing.isEmpty());
    gif_->setEnabled(missing.isEmpty());
    mp4_->setChecked(missing.isEmpty() && defaults.mp4);
    gif_->setChecked(missing.isEmpty() && defaults.gif);
    ffmpegNote_->setText(missing.isEmpty() ? tr("PNG frames always; video by %1").arg(ffmpegProgram()) : tr("PNG frames only: %1").arg(missing));
    auto* formats = new QHBoxLayout;
    formats->addWidget(new QLabel(tr("PNG frames")));
    formats->addWidget(mp4_);
    formats->addWidget(gif_);
    formats->addStretch();
    directory_ = new QLineEdit(defaults.directory);
    directory_->setObjectName("animationDirectory");
    auto* browse = new QPushButton(tr("Browse..."));
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString d = QFileDialog::getExistingDirectory(this, tr("Folder for the animation"), directory_->text());
        if (!d.isEmpty()) directory_->setText(d);
    });
    auto* folder = new QHBoxLayout;
    folder->addWidget(directory_, 1);
    folder->addWidget(browse);
    stem_ = new QLineEdit(defaults.stem);
    stem_->setObjectName("animationStem");
    form->addRow(tr("Frame rate"), fps_);
    form->addRow(tr("Size"), size);
    form->addRow(tr("IK path played over"), pathSeconds_);
    form->setRowVisible(pathSeconds_, planSeconds_ <= 0.0);  // a plan plays in its own time
    form->addRow(tr("Formats"), formats);
    form->addRow(QString(), ffmpegNote_);
    form->addRow(tr("Folder"), folder);
    form->addRow(tr("File name"), stem_);
    auto* frames = new QLabel;
    frames->setObjectName("animationFrames");
    form->addRow(QString(), frames);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(buttons);
    auto update = [this, frames, buttons] {
        frames->setText(frameNote());
        buttons->button(QDialogButtonBox::Ok)->setEnabled(!directory_->text().trimmed().isEmpty() && !stem_->text().trimmed().isEmpty());
    };
    for (auto* s : {fps_, pathSeconds_}) connect(s, &QDoubleSpinBox::valueChanged, this, update);
    for (auto* s : {width_, height_}) connect(s, &QSpinBox::valueChanged, this, update);
    for (auto* e : {directory_, stem_}) connect(e, &QLineEdit::textChanged, this, update);
    update();
}

AnimationSettings AnimationDialog::settings() const
{
    AnimationSettings s = base_;
    s.fps = fps_->value();
    s.size = QSize(width_->value(), height_->value());
    s.pathSeconds = pathSeconds_->value();
    s.mp4 = mp4_->isEnabled() && mp4_->isChecked();
    s.gif = gif_->isEnabled() && gif_->isChecked();
    s.directory = directory_->text().trimmed();
    s.stem = stem_->text().trimmed();
    return s;
}

QString AnimationDialog::frameNote() const
{
    const AnimationSettings s = settings();
    const double seconds = planSeconds_ > 0.0 ? planSeconds_ : s.pathSeconds;
    return tr("%1 frames of %2 x %3 px (%4 s)")
        .arg(animationFrameCount(seconds, s.fps))
        .arg(s.size.width())
        .arg(s.size.height())
        .arg(seconds, 0, 'f', 3);
}

}  // namespace variplan::gui
