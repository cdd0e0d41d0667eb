#include "Dialogs.h"

#include "AnimationDialog.h"
#include "StudyDialog.h"

#include <QFileDialog>
#include <QMessageBox>

namespace variplan::gui {

QString Dialogs::openFile(QWidget* parent, const QString& title, const QString& dir, const QString& filter)
{
    return QFileDialog::getOpenFileName(parent, title, dir, filter);
}

QString Dialogs::saveFile(QWidget* parent, const QString& title, const QString& dir, const QString& filter)
{
    return QFileDialog::getSaveFileName(parent, title, dir, filter);
}

QString Dialogs::chooseDirectory(QWidget* parent, const QString& title, const QString& dir)
{
    return QFileDialog::getExistingDirectory(parent, title, dir);
}

Dialogs::Unsaved Dialogs::askUnsaved(QWidget* parent, const QString& name)
{
    const auto b = QMessageBox::question(parent, QObject::tr("Unsaved changes"),
                                         QObject::tr("%1 has unsaved changes. Save them?").arg(name),
                                         QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    return b == QMessageBox::Save ? Unsaved::Save : (b == QMessageBox::Discard ? Unsaved::Discard : Unsaved::Cancel);
}

bool Dialogs::askRecover(QWidget* parent, const QString& when)
{
    return QMessageBox::question(parent, QObject::tr("Recover"),
                                 QObject::tr("VariPlan did not close properly. Recover the project autosaved %1?").arg(when)) ==
           QMessageBox::Yes;
}

bool Dialogs::ask(QWidget* parent, const QString& title, const QString& question)
{
    return QMessageBox::question(parent, title, question) == QMessageBox::Yes;
}

void Dialogs::showError(QWidget* parent, const QString& title, const QString& message)
{
    QMessageBox::warning(parent, title, message);
}

void Dialogs::showText(QWidget* parent, const QString& title, const QString& message)
{
    QMessageBox::about(parent, title, message);
}

std::optional<AnimationSettings> Dialogs::animationSettings(QWidget* parent, const AnimationSettings& defaults, double planSeconds)
{
    AnimationDialog dialog(defaults, planSeconds, parent);
    if (dialog.exec() != QDialog::Accepted) return std::nullopt;
    return dialog.settings();
}

std::optional<StudySettings> Dialogs::studySettings(QWidget* parent, const std::vector<StudyParameterSpec>& parameters,
                                                   const StudySettings& defaults, const std::function<QString(const StudySettings&)>& check)
{
    StudyDialog dialog(parameters, defaults, parent, check);
    if (dialog.exec() != QDialog::Accepted) return std::nullopt;
    return dialog.settings();
}

}  // namespace variplan::gui
