#include "StatusSummary.h"

#include <QResizeEvent>

namespace variplan::gui {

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
    return stale_ ? full_ + tr("  [stale: the set-up changed since this plan]") : full_;
}

void StatusSummary::resizeEvent(QResizeEvent* event)
{
    QLabel::resizeEvent(event);
    showElided();
}

void StatusSummary::showElided()
{
    const QString whole = text();
    setToolTip(whole);
    // A stale plan's line is cut in the middle, so its mark at the end stays on screen (a long Compare
    // line cut at the right lost it).
    QLabel::setText(fontMetrics().elidedText(whole, stale_ ? Qt::ElideMiddle : Qt::ElideRight, std::max(0, width() - 4)));
}

}  // namespace variplan::gui
