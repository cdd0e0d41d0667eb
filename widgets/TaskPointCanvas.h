#pragma once
// A planar robot's canvas with the points its task passes -- start, target and passage points --
// drawn as labelled handles the user drags inside the box the end effector must stay in (the
// planar PKM's canvas and the five-bar's), over the regions near the robot's singularities, shaded,
// with a legend of the kinds of region in view, and the planned path with the robot at a pose along
// it. The canvas only reports the moves; the document owns them.

#include "CanvasView.h"

#include <QImage>
#include <QStringList>
#include <QVector>
#include <cmath>
#include <vector>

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

    /// The legend's lines as drawn now: each kind of region with a shaded cell in view, then the box.
    QStringList legend() const;
    /// Where a handle's label is drawn (screen), placed off the other handles.
    QRectF labelRect(Handle handle, int index) const;

    /// The planned end-effector positions (empty: no plan; the robot then stands at the start).
    void setPlannedPath(const QVector<QPointF>& samples);
    /// End-effector position at which to draw the robot (NaN: at the start).
    void setPose(QPointF ee);
    QPointF pose() const { return pose_; }
    /// A stale plan is drawn grey and dashed and is not played: the robot stands at the start (it
    /// stayed at the stale plan's pose, at the old start, after the start was dragged).
    void setStale(bool stale);
    bool isStale() const { return stale_; }  ///< it says "Plan is stale"
    /// The machine as set is refused (`issue`: the validation's first message about it; empty: it is
    /// not): the canvas goes on drawing the last valid machine, and says so under the legend (a user who
    /// typed a leg too short saw the old legs unremarked).
    void setRefusedMachine(const QString& issue);
    QString refusedMachine() const { return refusedMachine_; }
    /// The note drawn while the machine is refused (empty otherwise).
    QString refusedMachineNote() const;

signals:
    /// A handle moved (index: the passage's); `dragging` until the release.
    void pointEdited(variplan::widgets::TaskPointCanvas::Handle handle, int index, QPointF position, bool dragging);

protected:
    explicit TaskPointCanvas(QWidget* parent = nullptr);
    /// The box (world coordinates) a dragged handle stays in.
    virtual QRectF taskBox() const = 0;
    /// Start (green), target (red) and the passages (P1, P2, ...): the markers first, then every
    /// label on top, each on the side away from the other markers (so none hides under another).
    void paintHandles(QPainter& painter) const;
    /// A kind of shaded region (its colour in regions_, alpha aside) and its legend line.
    struct RegionKind {
        QRgb rgb;
        QString text;
    };
    virtual std::vector<RegionKind> regionKinds() const = 0;
    /// The legend's last line, for the box the end effector stays in.
    virtual QString boxLegend() const = 0;
    /// regions_ drawn over regionsWorld_.
    void paintRegions(QPainter& painter) const;
    /// The planned path (orange; grey and dashed when stale) with a dot at each sample.
    void paintPlannedPath(QPainter& painter) const;
    /// Where the robot is drawn: the pose set, else the start.
    QPointF shownPosition() const { return std::isnan(pose_.x()) ? start_ : pose_; }
    /// The legend (legend()), then the stale note when the plan is stale, then the refused machine's.
    void paintLegend(QPainter& painter) const;
    /// World-aligned shading over regionsWorld_: pixel (i, j) is the cell at
    /// (left + (i + 0.5) w, bottom - (j + 0.5) h) of w x h metres.
    QImage regions_;
    QRectF regionsWorld_;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;

    QPointF start_, target_;
    QVector<QPointF> passages_;

private:
    QPointF& dragged();
    int dragHandle_ = -1, dragIndex_ = 0;
    QPointF pose_{qQNaN(), qQNaN()};
    QVector<QPointF> planned_;
    bool stale_ = false;
    QString refusedMachine_;
};

}  // namespace variplan::widgets
