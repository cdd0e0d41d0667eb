#pragma once
// File > Export animation's settings: frame rate, size, the IK path's duration (without a plan),
// MP4 / GIF (disabled, with the reason, when ffmpeg is not installed), the folder and file stem.

#include "AnimationExport.h"

#include <QDialog>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace variplan::gui {

class AnimationDialog : public QDialog {
    Q_OBJECT
public:
    /// `planSeconds`: the travel time of the plan animated in real time; 0: the IK path is animated
    /// (over a duration the dialog asks for).
    AnimationDialog(const AnimationSettings& defaults, double planSeconds, QWidget* parent = nullptr);
    AnimationSettings settings() const;
    /// "x frames of w x h" for the settings as they stand (updated as they change).
    QString frameNote() const;

private:
    AnimationSettings base_;
    double planSeconds_;
    QDoubleSpinBox* fps_ = nullptr;
    QSpinBox* width_ = nullptr;
    QSpinBox* height_ = nullptr;
    QDoubleSpinBox* pathSeconds_ = nullptr;
    QCheckBox* mp4_ = nullptr;
    QCheckBox* gif_ = nullptr;
    QLabel* ffmpegNote_ = nullptr;
    QLineEdit* directory_ = nullptr;
    QLineEdit* stem_ = nullptr;
};

}  // namespace variplan::gui
