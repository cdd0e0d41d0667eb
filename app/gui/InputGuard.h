#pragma once
// What the editors' input widgets should do and Qt does not by default (issue 22 item 5): a combo
// box or spin box takes the mouse wheel only when it has the focus (a wheel over an editor panel
// scrolls the panel, it does not change a setting it passes over), and the window's own shortcuts
// (Ctrl+E, F5, ...) work while a text field has the focus (a QLineEdit claims some of them, Ctrl+E
// among them, for its own line editing). Installed on the window, it watches its descendants.

#include <QKeySequence>
#include <QList>
#include <QObject>

class QAction;

namespace variplan::gui {

class InputGuard : public QObject {
    Q_OBJECT
public:
    /// `actions`: the window's actions whose shortcuts a text field must not take; the text editing
    /// keys (undo, copy, paste, select all, ...) stay the field's.
    InputGuard(QWidget* window, QList<QAction*> actions);
    /// Watches the combo and spin boxes below `root` (call again after adding widgets).
    void guard(QWidget* root);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QList<QAction*> actions_;
};

}  // namespace variplan::gui
