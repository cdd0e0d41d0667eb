#include "TaskPointCanvas.h"

#include <QMouseEvent>
#include <QPainter>
#include <algorithm>

namespace variplan::widgets {

TaskPointCanvas::TaskPointCanvas(QWidget* parent) : CanvasView(parent) {}

void TaskPointCanvas::setPoints(QPointF start, QPointF target, const QVector<QPointF>& passages)
{
    start_ = start;
    target_ = target;
    passages_ = passages;
    update();
}

void TaskPointCanvas::paintHandles(QPainter& p) const
{
    auto handle = [&](QPointF w, QColor c, const QString& label) {
        const QPointF s = toScreen(w);
        p.setPen(QPen(Qt::black, 1.5));
        p.setBrush(c);
        p.drawEllipse(s, 7, 7);
        p.drawText(s + QPointF(9, -9), label);
    };
    handle(start_, QColor(60, 200, 90), tr("start"));
    handle(target_, QColor(230, 80, 60), tr("target"));
    for (int k = 0; k < passages_.size(); ++k) handle(passages_[k], QColor(190, 120, 230), tr("P%1").arg(k + 1));
}

QPointF& TaskPointCanvas::dragged()
{
    return dragHandle_ == int(Handle::Start) ? start_ : dragHandle_ == int(Handle::Target) ? target_ : passages_[dragIndex_];
}

void TaskPointCanvas::mousePressEvent(QMouseEvent* e)
{
    if (panPress(e)) return;
    if (e->button() != Qt::LeftButton) return;
    auto near = [&](QPointF w) { return QLineF(toScreen(w), e->position()).length() <= 9.0; };
    if (near(start_)) { dragHandle_ = int(Handle::Start); dragIndex_ = 0; }
    else if (near(target_)) { dragHandle_ = int(Handle::Target); dragIndex_ = 0; }
    else
        for (int k = 0; k < passages_.size(); ++k)
            if (near(passages_[k])) { dragHandle_ = int(Handle::Passage); dragIndex_ = k; }
}

void TaskPointCanvas::mouseMoveEvent(QMouseEvent* e)
{
    if (panMove(e)) return;
    if (dragHandle_ < 0) return;
    const QRectF box = taskBox();
    const QPointF w = toWorld(e->position());
    dragged() = QPointF(std::clamp(w.x(), box.left(), box.right()), std::clamp(w.y(), box.top(), box.bottom()));
    emit pointEdited(Handle(dragHandle_), dragIndex_, dragged(), true);
    update();
}

void TaskPointCanvas::mouseReleaseEvent(QMouseEvent* e)
{
    if (panRelease(e)) return;
    if (dragHandle_ < 0) return;
    emit pointEdited(Handle(dragHandle_), dragIndex_, dragged(), false);
    dragHandle_ = -1;
}

}  // namespace variplan::widgets
