#pragma once
// Every modal question the window asks, behind one interface: the real one opens Qt dialogs, the
// tests install a scripted one, so no test ever blocks on a modal.

#include "AnimationExport.h"
#include "robots/RobotCase.h"
#include "studies/PlanningStudies.h"

#include <QString>
#include <functional>
#include <optional>
#include <vector>

class QWidget;

namespace variplan::gui {

class Dialogs {
public:
    enum class Unsaved { Save, Discard, Cancel };
    virtual ~Dialogs() = default;
    virtual QString openFile(QWidget* parent, const QString& title, const QString& dir, const QString& filter);
    virtual QString saveFile(QWidget* parent, const QString& title, const QString& dir, const QString& filter);
    virtual QString chooseDirectory(QWidget* parent, const QString& title, const QString& dir);
    virtual Unsaved askUnsaved(QWidget* parent, const QString& name);
    virtual bool askRecover(QWidget* parent, const QString& when);
    /// A yes/no question (true: yes).
    virtual bool ask(QWidget* parent, const QString& title, const QString& question);
    virtual void showError(QWidget* parent, const QString& title, const QString& message);
    virtual void showText(QWidget* parent, const QString& title, const QString& message);
    /// File > Export animation's settings (AnimationDialog); nothing when cancelled. planSeconds:
    /// the plan's travel time, 0 when the IK path is animated.
    virtual std::optional<AnimationSettings> animationSettings(QWidget* parent, const AnimationSettings& defaults, double planSeconds);
    /// Run > Run study's choice (StudyDialog) among the active robot's parameters; nothing when
    /// cancelled. `check`: why the settings cannot run ("" when they can), shown as they are typed.
    virtual std::optional<StudySettings> studySettings(QWidget* parent, const std::vector<StudyParameterSpec>& parameters,
                                                       const StudySettings& defaults,
                                                       const std::function<QString(const StudySettings&)>& check);
};

}  // namespace variplan::gui
