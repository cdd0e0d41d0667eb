#pragma once
// A planar robot's canvas with the points its task passes -- start, target and passage points --
// drawn as labelled handles the user drags inside the box the end effector must stay in (the
// planar PKM's canvas and the five-bar's). The canvas only reports the moves; the document owns them.

#include "CanvasView.h"

#include <QVector>

class QPainter;

namespace variplan::widgets {

class TaskPointCanvas : public CanvasView {
    Q_OBJECT
public:
    enum class Handle { Start, Target, Passage };

    void setPoints(QPointF start, QPointF target, const QVector<QPointF>& passages);
    QPointF start() const { return start_; }
    QPointF target() const { return target_; }
    const QVector<QPointF>& passages() const { return passages_; }

signals:
    /// A handle moved (index: the passage's); `dragging` until the release.
    void pointEdited(variplan::widgets::TaskPointCanvas::Handle handle, int index, QPointF position, bool dragging);

protected:
    explicit TaskPointCanvas(QWidget* parent = nullptr);
    /// The box (world coordinates) a dragged handle stays in.
    virtual QRectF taskBox() const = 0;
    /// Start (green), target (red) and the passages (P1, P2, ...).
    void paintHandles(QPainter& painter) const;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

    QPointF start_, target_;
    QVector<QPointF> passages_;

private:
    QPointF& dragged();
    int dragHandle_ = -1, dragIndex_ = 0;
};

}  // namespace variplan::widgets
