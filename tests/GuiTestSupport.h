#pragma once
// Shared by the GUI suites: a scripted Dialogs (answers set by the test, never a modal) and a
// settings sandbox so a test never touches the user's settings.

#include "Dialogs.h"
#include "MainWindow.h"
#include "robots/FiveBarCase.h"
#include "robots/PlanarPkmCase.h"

#include <QLineEdit>
#include <QStandardPaths>
#include <QTest>
#include <QStringList>

struct ScriptedDialogs : variplan::gui::Dialogs {
    QString nextFile;
    Unsaved unsavedAnswer = Unsaved::Discard;
    bool recoverAnswer = true;
    bool askAnswer = true;
    QStringList questions;
    QStringList errors;
    QString openFile(QWidget*, const QString&, const QString&, const QString&) override { return nextFile; }
    QString saveFile(QWidget*, const QString&, const QString&, const QString&) override { return nextFile; }
    QString chooseDirectory(QWidget*, const QString&, const QString&) override { return nextFile; }
    Unsaved askUnsaved(QWidget*, const QString&) override { return unsavedAnswer; }
    bool askRecover(QWidget*, const QString&) override { return recoverAnswer; }
    bool ask(QWidget*, const QString&, const QString& q) override
    {
        questions << q;
        return askAnswer;
    }
    void showError(QWidget*, const QString&, const QString& m) override { errors << m; }
    QStringList texts;  ///< what the Help boxes showed
    void showText(QWidget*, const QString&, const QString& m) override { texts << m; }
    /// File > Export animation: the settings the user gives (none: cancelled), and what was offered.
    std::optional<variplan::gui::AnimationSettings> animationAnswer;
    variplan::gui::AnimationSettings offeredAnimation;
    double offeredPlanSeconds = -1.0;
    std::optional<variplan::gui::AnimationSettings> animationSettings(QWidget*, const variplan::gui::AnimationSettings& defaults,
                                                                      double planSeconds) override
    {
        offeredAnimation = defaults;
        offeredPlanSeconds = planSeconds;
        return animationAnswer;
    }
    /// Run > Run study: the settings the user gives (none: cancelled), and what was offered.
    std::optional<variplan::StudySettings> studyAnswer;
    std::vector<variplan::StudyParameterSpec> offeredParameters;
    variplan::StudySettings offeredStudy;
    QString studyCheck;  ///< what the dialog's check said of the answer
    std::optional<variplan::StudySettings> studySettings(QWidget*, const std::vector<variplan::StudyParameterSpec>& parameters,
                                                         const variplan::StudySettings& defaults,
                                                         const std::function<QString(const variplan::StudySettings&)>& check) override
    {
        offeredParameters = parameters;
        offeredStudy = defaults;
        studyCheck = studyAnswer && check ? check(*studyAnswer) : QString();
        return studyAnswer;
    }
};

/// The planar PKM active at N = 10: a plan takes tens of milliseconds.
inline void useSmallPkm(variplan::gui::MainWindow& w)
{
    w.document().edit("pkm", [](variplan::Project& p) {
        p.activate(variplan::PlanarPkmCase::kKind);
        p.robotCase<variplan::PlanarPkmCase>().settings.intervals = 10;
    });
}

/// The five-bar active at N = 6: a plan or a study point takes milliseconds.
inline void useSmallFiveBar(variplan::gui::MainWindow& w)
{
    w.document().edit("five-bar", [](variplan::Project& p) {
        p.activate(variplan::FiveBarCase::kKind);
        p.robotCase<variplan::FiveBarCase>().settings.intervals = 6;
    });
}

/// Shows the window at a size where every dock has room, and waits until it is on screen.
inline bool showLarge(variplan::gui::MainWindow& w)
{
    w.resize(1400, 900);
    w.show();
    return QTest::qWaitForWindowExposed(&w);
}

/// Types `text` over a field's contents as a user does (focus, select all, the keys), then Return
/// when `enter` (without it the text stays typed, not entered).
inline void typeInto(QLineEdit* field, const QString& text, bool enter = true)
{
    field->setFocus();
    field->selectAll();
    QTest::keyClicks(field, text);
    if (enter) QTest::keyClick(field, Qt::Key_Return);
}
