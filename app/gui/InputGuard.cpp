#include "InputGuard.h"

#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QKeyEvent>
#include <QLineEdit>
#include <QWheelEvent>

namespace variplan::gui {

InputGuard::InputGuard(QWidget* window, QList<QAction*> actions) : QObject(window), actions_(std::move(actions))
{
    guard(window);
    // Text fields come and go (a table's cell editor): watched at the application, for this window's descendants.
    qApp->installEventFilter(this);
}

void InputGuard::guard(QWidget* root)
{
    for (QWidget* w : root->findChildren<QWidget*>())
        if (qobject_cast<QComboBox*>(w) || qobject_cast<QAbstractSpinBox*>(w)) {
            w->setFocusPolicy(Qt::StrongFocus);  // the wheel does not hand it the focus
            w->installEventFilter(this);
        }
}

bool InputGuard::eventFilter(QObject* watched, QEvent* event)
{
    if (event->type() == QEvent::Wheel) {
        auto* w = qobject_cast<QWidget*>(watched);
        if (w && !w->hasFocus() && (qobject_cast<QComboBox*>(w) || qobject_cast<QAbstractSpinBox*>(w))) {
            event->ignore();  // on to the scroll area around it
            return true;
        }
        return false;
    }
    if (event->type() == QEvent::ShortcutOverride && qobject_cast<QLineEdit*>(watched)) {
        auto* w = static_cast<QWidget*>(watched);
        if (w->window() != parent()) return false;
        const auto* key = static_cast<QKeyEvent*>(event);
        // Undo and redo are the field's while the user types in it, the document's once the field
        // is committed (else Ctrl+Z right after Return undid the text only, and leaving the field
        // then committed the old value as a new edit).
        const bool undoRedo = key->matches(QKeySequence::Undo) || key->matches(QKeySequence::Redo);
        if (undoRedo && static_cast<QLineEdit*>(watched)->isModified()) return false;
        if (key->matches(QKeySequence::Copy) || key->matches(QKeySequence::Cut) || key->matches(QKeySequence::Paste) ||
            key->matches(QKeySequence::SelectAll))
            return false;
        const QKeySequence pressed(key->keyCombination());
        for (const QAction* a : actions_)
            if (a->isEnabled() && a->shortcuts().contains(pressed)) {
                event->ignore();  // not the field's: the shortcut goes to the window
                return true;
            }
    }
    return false;
}

}  // namespace variplan::gui
