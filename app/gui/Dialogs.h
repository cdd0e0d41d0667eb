#pragma once
// Every modal question the window asks, behind one interface: the real one opens Qt dialogs, the
// tests install a scripted one, so no test ever blocks on a modal.

#include <QString>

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
};

}  // namespace variplan::gui
