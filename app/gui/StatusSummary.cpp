#include "StatusSummary.h"

#include <QResizeEvent>

#include <algorithm>

namespace variplan::gui {

namespace {
/// `text` cut after its last whole word that leaves room for "…" within `room` pixels (Qt's own
/// eliding where not even the first word fits).
QString elidedAtWord(const QFontMetrics& metrics, const QString& text, int room)
{
    if (metrics.horizontalAdvance(text) <= room) return text;
    const QString ellipsis = QStringLiteral(" …");
    for (qsizetype end = text.lastIndexOf(' '); end > 0; end = text.lastIndexOf(' ', end - 1)) {
        const QString head = text.left(end).trimmed();
        if (!head.isEmpty() && metrics.horizontalAdvance(head + ellipsis) <= room) return head + ellipsis;
    }
    return metrics.elidedText(text, Qt::ElideRight, room);
}
}  // namespace

StatusSummary::StatusSummary(const QString& text, QWidget* parent) : QLabel(parent)
{
    setMinimumWidth(120);  // squeezed by the permanent widgets, it still reads a few words
    setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);  // its width is the bar's room, not its text's
    setText(text);
}

void StatusSummary::setText(const QString& text)
{
    full_ = text;
    aboutPlan_ = stale_ = false;
    showElided();
}

void StatusSummary::setPlanText(const QString& text)
{
    setText(text);
    aboutPlan_ = true;
}

void StatusSummary::setPlanStale(bool stale)
{
    if (!aboutPlan_ || stale == stale_) return;
    stale_ = stale;
    showElided();
}

QString StatusSummary::text() const
{
    return stale_ ? full_ + staleMark() : full_;
}

QString StatusSummary::staleMark() { return tr("  [stale: the set-up changed since this plan]"); }

void StatusSummary::resizeEvent(QResizeEvent* event)
{
    QLabel::resizeEvent(event);
    showElided();
}

void StatusSummary::showElided()
{
    const QString whole = text();
    setToolTip(whole);
    const QFontMetrics metrics = fontMetrics();
    const int room = std::max(0, width() - 4);
    if (!stale_) {
        QLabel::setText(elidedAtWord(metrics, full_, room));
        return;
    }
    // The plan's line cut before its stale mark, so the mark stays on screen (a long Compare line cut
    // at the right lost it; cut in the middle, it split the numbers there); the short mark where the
    // long one leaves less than a few words' room.
    const QString mark = metrics.horizontalAdvance(whole) <= room || room - metrics.horizontalAdvance(staleMark()) >= 120
                             ? staleMark()
                             : tr("  [stale]");
    QLabel::setText(elidedAtWord(metrics, full_, room - metrics.horizontalAdvance(mark)) + mark);
}

}  // namespace variplan::gui
