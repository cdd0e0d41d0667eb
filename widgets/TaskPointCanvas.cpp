#include "TaskPointCanvas.h"

#include <QMouseEvent>
#include <QPainter>
#include <QFontMetricsF>

#include <algorithm>
#include <cmath>

namespace variplan::widgets {

TaskPointCanvas::TaskPointCanvas(QWidget* parent) : CanvasView(parent) {}

void TaskPointCanvas::setPoints(QPointF start, QPointF target, const QVector<QPointF>& passages)
{
    start_ = start;
    target_ = target;
    passages_ = passages;
    update();
}

void TaskPointCanvas::setPlannedPath(const QVector<QPointF>& samples)
{
    planned_ = samples;
    if (planned_.isEmpty()) pose_ = QPointF(qQNaN(), qQNaN());  // no plan's pose stays
    update();
}

void TaskPointCanvas::setPose(QPointF ee)
{
    pose_ = ee;
    update();
}

void TaskPointCanvas::setStale(bool stale)
{
    stale_ = stale;
    if (stale_) pose_ = QPointF(qQNaN(), qQNaN());  // a plan current again is played from the player
    update();
}

void TaskPointCanvas::paintPlannedPath(QPainter& p) const
{
    if (planned_.isEmpty()) return;
    QPolygonF line;
    for (const QPointF& w : planned_) line << toScreen(w);
    p.setPen(QPen(stale_ ? QColor(160, 160, 160) : QColor(220, 120, 20), 2, stale_ ? Qt::DashLine : Qt::SolidLine));
    p.setBrush(Qt::NoBrush);
    p.drawPolyline(line);
    for (const QPointF& s : line) p.drawEllipse(s, 2.5, 2.5);
}

namespace {
constexpr double kMarkerRadius = 7.0;
const QColor kPassageColour(190, 120, 230);
}  // namespace

QRectF TaskPointCanvas::labelRect(Handle handle, int index) const
{
    const QPointF at = toScreen(handle == Handle::Start ? start_ : handle == Handle::Target ? target_ : passages_[index]);
    const QString text = handle == Handle::Start ? tr("start") : handle == Handle::Target ? tr("target") : tr("P%1").arg(index + 1);
    const QSizeF size = QFontMetricsF(font()).boundingRect(text).size() + QSizeF(4, 2);
    // The four corners beside the marker; the one farthest from every other marker wins.
    QVector<QPointF> others;
    if (handle != Handle::Start) others << toScreen(start_);
    if (handle != Handle::Target) others << toScreen(target_);
    for (int k = 0; k < passages_.size(); ++k)
        if (handle != Handle::Passage || k != index) others << toScreen(passages_[k]);
    const double gap = kMarkerRadius + 2.0;
    const QRectF candidates[] = {QRectF(at + QPointF(gap, -gap - size.height()), size), QRectF(at + QPointF(gap, gap), size),
                                 QRectF(at + QPointF(-gap - size.width(), -gap - size.height()), size),
                                 QRectF(at + QPointF(-gap - size.width(), gap), size)};
    QRectF best = candidates[0];
    double bestClearance = -1.0;
    for (const QRectF& r : candidates) {
        double clearance = 1e9;
        for (const QPointF& o : others) {
            const double dx = std::max({r.left() - o.x(), 0.0, o.x() - r.right()}), dy = std::max({r.top() - o.y(), 0.0, o.y() - r.bottom()});
            clearance = std::min(clearance, std::hypot(dx, dy));
        }
        if (clearance > bestClearance + 1e-9) {
            bestClearance = clearance;
            best = r;
        }
        if (clearance > kMarkerRadius + 2.0) break;  // the usual place when it is clear
    }
    return best;
}

void TaskPointCanvas::paintHandles(QPainter& p) const
{
    auto marker = [&](QPointF w, QColor c) {
        p.setPen(QPen(Qt::black, 1.5));
        p.setBrush(c);
        p.drawEllipse(toScreen(w), kMarkerRadius, kMarkerRadius);
    };
    marker(start_, QColor(60, 200, 90));
    marker(target_, QColor(230, 80, 60));
    for (const QPointF& w : passages_) marker(w, kPassageColour);
    auto label = [&](Handle h, int k, const QString& text) {
        const QRectF r = labelRect(h, k);
        p.setPen(Qt::NoPen);
        p.setBrush(QColor(255, 255, 255, 200));
        p.drawRoundedRect(r, 2, 2);
        p.setPen(Qt::black);
        p.drawText(r, Qt::AlignCenter, text);
    };
    label(Handle::Start, 0, tr("start"));
    label(Handle::Target, 0, tr("target"));
    for (int k = 0; k < passages_.size(); ++k) label(Handle::Passage, k, tr("P%1").arg(k + 1));
}

void TaskPointCanvas::paintRegions(QPainter& p) const
{
    const QPointF tl = toScreen(regionsWorld_.topLeft()), br = toScreen(regionsWorld_.bottomRight());
    // QRectF's "top" is the smaller y: in world terms that is the bottom edge (y up).
    p.drawImage(QRectF(QPointF(tl.x(), br.y()), QPointF(br.x(), tl.y())), regions_);
}

QStringList TaskPointCanvas::legend() const
{
    QStringList lines;
    if (!regions_.isNull() && regionsWorld_.width() > 0 && regionsWorld_.height() > 0) {
        // The cells in view (sampled: at most ~200 x 200 of them), by kind.
        const QPointF a = toWorld(QPointF(0, 0)), b = toWorld(QPointF(width(), height()));
        const double cw = regionsWorld_.width() / regions_.width(), ch = regionsWorld_.height() / regions_.height();
        const int i0 = std::clamp(static_cast<int>(std::floor((std::min(a.x(), b.x()) - regionsWorld_.left()) / cw)), 0, regions_.width());
        const int i1 = std::clamp(static_cast<int>(std::ceil((std::max(a.x(), b.x()) - regionsWorld_.left()) / cw)), 0, regions_.width());
        const int j0 = std::clamp(static_cast<int>(std::floor((regionsWorld_.bottom() - std::max(a.y(), b.y())) / ch)), 0, regions_.height());
        const int j1 = std::clamp(static_cast<int>(std::ceil((regionsWorld_.bottom() - std::min(a.y(), b.y())) / ch)), 0, regions_.height());
        const int si = std::max(1, (i1 - i0) / 200), sj = std::max(1, (j1 - j0) / 200);
        for (const RegionKind& kind : regionKinds()) {
            bool seen = false;
            for (int j = j0; j < j1 && !seen; j += sj)
                for (int i = i0; i < i1 && !seen; i += si) {
                    const QRgb c = regions_.pixel(i, j);
                    seen = qAlpha(c) > 0 && (c & 0xffffff) == (kind.rgb & 0xffffff);
                }
            if (seen) lines << kind.text;
        }
    }
    lines << boxLegend();
    return lines;
}

void TaskPointCanvas::paintLegend(QPainter& p) const
{
    const QStringList lines = legend();
    const std::vector<RegionKind> kinds = regionKinds();
    double y = 10;
    p.setPen(Qt::black);
    for (int k = 0; k < lines.size(); ++k, y += 18) {
        QColor swatch(30, 160, 80, 60);  // the box's
        for (const RegionKind& kind : kinds)
            if (kind.text == lines[k]) swatch = QColor(qRed(kind.rgb), qGreen(kind.rgb), qBlue(kind.rgb), 120);
        p.fillRect(QRectF(10, y, 14, 10), swatch);
        p.drawText(QPointF(30, y + 10), lines[k]);
    }
    if (stale_) {
        p.setPen(QColor(150, 80, 0));
        p.drawText(QPointF(10, y + 12), tr("Plan is stale: the set-up changed since it was planned"));
        y += 18;
    }
    if (!refusedMachine_.isEmpty()) {
        p.setPen(QColor(190, 0, 0));
        const QFontMetricsF metrics(font());
        p.drawText(QPointF(10, y + 12), metrics.elidedText(refusedMachineNote(), Qt::ElideRight, std::max(40.0, width() - 20.0)));
    }
}

void TaskPointCanvas::setRefusedMachine(const QString& issue)
{
    if (issue == refusedMachine_) return;
    refusedMachine_ = issue;
    setToolTip(refusedMachine_.isEmpty() ? QString() : refusedMachineNote());  // the whole note where it is cut
    update();
}

QString TaskPointCanvas::refusedMachineNote() const
{
    return refusedMachine_.isEmpty() ? QString() : tr("Drawn: the last valid machine (the one set is refused: %1)").arg(refusedMachine_);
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
    const QPointF w = toWorldSnapped(e->position());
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
