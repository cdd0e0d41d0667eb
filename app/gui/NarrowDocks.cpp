#include "NarrowDocks.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QWidget>

namespace variplan::gui {

namespace {
/// text broken into lines of at most `width` characters at spaces (a word longer stays whole).
QString brokenIntoLines(const QString& text, int width)
{
    QStringList lines;
    QString line;
    for (const QString& word : text.split(' ', Qt::SkipEmptyParts)) {
        if (!line.isEmpty() && line.size() + 1 + word.size() > width) {
            lines << line;
            line.clear();
        }
        line += (line.isEmpty() ? QString() : QStringLiteral(" ")) + word;
    }
    if (!line.isEmpty()) lines << line;
    return lines.join('\n');
}
}  // namespace

void fitToNarrowDock(QWidget* root)
{
    if (!root) return;
    // A check box cannot wrap its text: a long one is broken into lines once (the widest thing in
    // a dock sets the width of everything in it, the combos included).
    constexpr int kLineCharacters = 30;
    for (QCheckBox* box : root->findChildren<QCheckBox*>())
        if (box->text().size() > kLineCharacters && !box->text().contains('\n')) box->setText(brokenIntoLines(box->text(), kLineCharacters));
    // Sentences and long field labels ("AL: initial penalty ρ₀") wrap; short labels (units "1/(N² s)",
    // "= 0.0001 rad/s²") stay on their line.
    // A symbol at the end stays with its word: "Platform half-width r" put the r alone on a line.
    constexpr int kShortLabel = 16, kSymbol = 3;
    for (QLabel* label : root->findChildren<QLabel*>()) {
        if (label->text().size() <= kShortLabel) continue;
        label->setWordWrap(true);
        QString text = label->text();
        const qsizetype lastSpace = text.lastIndexOf(' ');
        if (lastSpace > 0 && text.size() - lastSpace - 1 <= kSymbol && !text.endsWith('>')) {
            text[lastSpace] = QChar(0x00A0);  // no break space
            label->setText(text);
        }
    }
    for (QComboBox* combo : root->findChildren<QComboBox*>()) {
        // Qt counts an icon's width per character with this policy (5 characters: ~150 px); the
        // combo still grows to the dock's width, and its list shows every item whole.
        combo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
        combo->setMinimumContentsLength(5);
        combo->setMinimumWidth(100);  // over the minimum size hint Qt has cached from the items' widths
    }
    for (QFormLayout* form : root->findChildren<QFormLayout*>()) form->setRowWrapPolicy(QFormLayout::WrapLongRows);
}

}  // namespace variplan::gui
