#include "CanvasView.h"

#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <cmath>

namespace variplan::widgets {

CanvasView::CanvasView(QWidget* parent) : QWidget(parent)
{
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setAttribute(Qt::WA_OpaquePaintEvent);
}

QPointF CanvasView::toScreen(QPointF w) const
{
    return {width() / 2.0 + (w.x() - centre_.x()) * scale_, height() / 2.0 - (w.y() - centre_.y()) * scale_};
}

QPointF CanvasView::toWorld(QPointF s) const
{
    return {centre_.x() + (s.x() - width() / 2.0) / scale_, centre_.y() - (s.y() - height() / 2.0) / scale_};
}

QPointF CanvasView::toWorldSnapped(QPointF s) const
{
    const QPointF w = toWorld(s);
    const double step = std::pow(10.0, std::floor(std::log10(1.0 / scale_)));
    return {std::round(w.x() / step) * step, std::round(w.y() / step) * step};
}

void CanvasView::fitTo(const QRectF& world)
{
    if (world.width() <= 0 || world.height() <= 0) return;
    centre_ = world.center();
    const double w = std::max(1, width()), h = std::max(1, height());
    scale_ = 0.85 * std::min(w / world.width(), h / world.height());
    viewChosenByUser_ = false;
    viewChanged();
    update();
}

QRectF CanvasView::visibleWorld() const
{
    return QRectF(toWorld(QPointF(0, height())), toWorld(QPointF(width(), 0))).normalized();
}

void CanvasView::setView(const View& v)
{
    if (!(v.scale > 0.0)) return;
    centre_ = v.centre;
    scale_ = v.scale;
    viewChosenByUser_ = v.chosenByUser;
    viewChanged();
    update();
}

bool CanvasView::event(QEvent* e)
{
    // Every canvas reports the cursor, whatever its own mouse handling does with the move.
    if (e->type() == QEvent::MouseMove) emit cursorAt(toWorld(static_cast<QMouseEvent*>(e)->position()));
    else if (e->type() == QEvent::Leave) emit cursorLeft();
    return QWidget::event(e);
}

void CanvasView::wheelEvent(QWheelEvent* event)
{
    // Zoom about the point under the cursor, so what the user looks at stays put.
    const QPointF anchor = toWorld(event->position());
    const double factor = std::pow(1.0015, event->angleDelta().y());
    scale_ = std::clamp(scale_ * factor, 5.0, 1e6);
    const QPointF moved = toWorld(event->position());
    centre_ += anchor - moved;
    viewChosenByUser_ = true;
    viewChanged();
    update();
    event->accept();
}

bool CanvasView::panPress(QMouseEvent* event)
{
    if (event->button() != Qt::RightButton && event->button() != Qt::MiddleButton) return false;
    panning_ = true;
    panLast_ = event->position();
    return true;
}

bool CanvasView::panMove(QMouseEvent* event)
{
    if (!panning_) return false;
    const QPointF d = event->position() - panLast_;
    panLast_ = event->position();
    centre_ -= QPointF(d.x() / scale_, -d.y() / scale_);
    viewChosenByUser_ = true;
    viewChanged();
    update();
    return true;
}

bool CanvasView::panRelease(QMouseEvent* event)
{
    if (!panning_ || (event->button() != Qt::RightButton && event->button() != Qt::MiddleButton)) return false;
    panning_ = false;
    return true;
}

void CanvasView::paintGrid(QPainter& p) const
{
    p.fillRect(rect(), QColor(250, 250, 252));
    const QPointF lo = toWorld(QPointF(0, height())), hi = toWorld(QPointF(width(), 0));
    const double step = scale_ > 150 ? 0.1 : 1.0;
    for (int pass = 0; pass < 2; ++pass) {
        const double s = pass == 0 ? step : step * 10;
        p.setPen(QPen(pass == 0 ? QColor(232, 234, 240) : QColor(205, 208, 218), 1));
        for (double x = std::floor(lo.x() / s) * s; x <= hi.x(); x += s)
            p.drawLine(toScreen({x, lo.y()}), toScreen({x, hi.y()}));
        for (double y = std::floor(lo.y() / s) * s; y <= hi.y(); y += s)
            p.drawLine(toScreen({lo.x(), y}), toScreen({hi.x(), y}));
    }
    p.setPen(QPen(QColor(150, 150, 160), 1.5));
    p.drawLine(toScreen({-0.05, 0}), toScreen({0.05, 0}));
    p.drawLine(toScreen({0, -0.05}), toScreen({0, 0.05}));
    // Scale bar: 100 mm.
    const QPointF a(12, height() - 14), b(12 + 0.1 * scale_, height() - 14);
    p.setPen(QPen(QColor(60, 60, 70), 2));
    p.drawLine(a, b);
    p.drawText(QPointF(a.x(), a.y() - 5), tr("100 mm"));
}

}  // namespace variplan::widgets
