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
    setToolTip(text);
    showElided();
}

void StatusSummary::resizeEvent(QResizeEvent* event)
{
    QLabel::resizeEvent(event);
    showElided();
}

void StatusSummary::showElided()
{
    QLabel::setText(fontMetrics().elidedText(full_, Qt::ElideRight, std::max(0, width() - 4)));
}

}  // namespace variplan::gui
