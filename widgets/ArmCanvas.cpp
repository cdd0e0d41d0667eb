#include "ArmCanvas.h"

#include <QFontMetrics>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <climits>
#include <cmath>
#include <vector>

namespace variplan::widgets {

namespace {
constexpr double kGrabRadius = 8.0;  // px
}

ArmCanvas::ArmCanvas(QWidget* parent) : CanvasView(parent) { setObjectName("armCanvas"); }

void ArmCanvas::setTool(Tool tool)
{
    tool_ = tool;
    setCursor(tool == Tool::Select ? Qt::ArrowCursor : Qt::CrossCursor);
}
void ArmCanvas::setPath(const QVector<QPointF>& points, bool closed)
{
    const bool first = path_.isEmpty() && !points.isEmpty();
    path_ = points;
    screenPath_.clear();
    backgroundValid_ = dotsValid_ = false;
    if (first) fitAll();
    else keepInView();
    closed_ = closed;
    if (colours_.size() != path_.size()) colours_ = QVector<QRgb>(path_.size(), 0);
    update();
}
void ArmCanvas::setWaypoints(const QVector<QPointF>& w)
{
    waypoints_ = w;
    if (selected_ >= waypoints_.size()) selected_ = -1;
    update();
}
void ArmCanvas::setPointColours(const QVector<QRgb>& c)
{
    colours_ = c;
    refreshPointColours();
}
void ArmCanvas::refreshPointColours()
{
    dotsValid_ = false;
    update();
}

void ArmCanvas::clearPointColours()
{
    // A new run: no dot, and nothing to redraw point by point (the polyline keeps its layer).
    colours_.fill(0);
    if (dotsValid_) dots_.fill(Qt::transparent);
    update();
}

void ArmCanvas::pointsRecoloured(const std::vector<int>& indices, std::size_t begin, std::size_t end)
{
    if (dotsValid_)
        for (std::size_t k = begin; k < end && k < indices.size(); ++k) {
            const int i = indices[k];
            if (i >= 0 && i < path_.size() && i < colours_.size() && colours_[i] != 0) drawDot(screenPath_[i], colours_[i]);
        }
    update();
}

void ArmCanvas::ensureScreenPath()
{
    if (screenPath_.size() == path_.size()) return;
    screenPath_.resize(path_.size());
    for (qsizetype i = 0; i < path_.size(); ++i) screenPath_[i] = toScreen(path_[i]);
}

void ArmCanvas::drawDot(QPointF screen, QRgb colour)
{
    // A 4 px square written straight into the layer's pixels: a painter strokes every point
    // with a wide pen (measured: most of a live run's canvas time), and a dot needs no blending.
    const qreal dpr = dots_.devicePixelRatio();
    const int side = std::max(1, static_cast<int>(std::lround(4 * dpr)));
    const int x0 = static_cast<int>(std::floor(screen.x() * dpr)) - side / 2;
    const int y0 = static_cast<int>(std::floor(screen.y() * dpr)) - side / 2;
    const int x1 = std::min(dots_.width(), x0 + side), y1 = std::min(dots_.height(), y0 + side);
    const QRgb pixel = qPremultiply(colour | 0xff000000u);
    for (int y = std::max(0, y0); y < y1; ++y) {
        auto* line = reinterpret_cast<QRgb*>(dots_.scanLine(y));
        for (int x = std::max(0, x0); x < x1; ++x) line[x] = pixel;
    }
}

namespace {
/// An image of the widget's size in device pixels, transparent (an opaque format: black).
void prepareLayer(QImage& image, const QWidget& widget, QImage::Format format = QImage::Format_ARGB32_Premultiplied)
{
    const qreal dpr = widget.devicePixelRatioF();
    const QSize pixels = (QSizeF(widget.size()) * dpr).toSize();
    if (image.size() != pixels || image.format() != format) image = QImage(pixels, format);
    image.setDevicePixelRatio(dpr);
    image.fill(Qt::transparent);
}
}  // namespace

void ArmCanvas::rebuildBackgroundLayer()
{
    // Opaque, so a repaint copies it instead of blending it (the grid fills it whole).
    prepareLayer(background_, *this, QImage::Format_RGB32);
    backgroundValid_ = true;
    QPainter p(&background_);
    p.setRenderHint(QPainter::Antialiasing);
    paintGrid(p);
    // Workspace annulus.
    if (reach_ > 0) {
        QPainterPath ring;
        const QPointF o = toScreen({0, 0});
        const double R = reach_ * pixelsPerMetre(), r = inner_ * pixelsPerMetre();
        ring.addEllipse(o, R, R);
        if (r > 0) ring.addEllipse(o, r, r);
        p.fillPath(ring, QColor(70, 130, 200, 22));
        p.setPen(QPen(QColor(70, 130, 200, 120), 1, Qt::DashLine));
        p.drawPath(ring);
    }
    if (path_.isEmpty()) return;
    // One polyline; a vertex on the pixel of the one before it is skipped (at 10^5 points most are).
    ensureScreenPath();
    QPolygonF line;
    QPoint lastPixel(INT_MIN, INT_MIN);
    for (qsizetype i = 0; i < path_.size(); ++i) {
        const QPointF s = screenPath_[i];
        const QPoint pixel = s.toPoint();
        if (pixel != lastPixel || i + 1 == path_.size()) line << s;
        lastPixel = pixel;
    }
    if (closed_ && !line.isEmpty()) line << line.front();
    p.setPen(QPen(QColor(120, 120, 130), 1.2));
    p.drawPolyline(line);
}

void ArmCanvas::rebuildDotLayer()
{
    prepareLayer(dots_, *this);
    dotsValid_ = true;
    ensureScreenPath();
    for (qsizetype i = 0; i < path_.size() && i < colours_.size(); ++i)
        if (colours_[i] != 0) drawDot(screenPath_[i], colours_[i]);
}
void ArmCanvas::setPassages(const QVector<int>& p) { passages_ = p; update(); }
void ArmCanvas::setRobot(const QVector<QPointF>& j)
{
    robot_ = j;
    keepInView();
    update();
}

void ArmCanvas::keepInView()
{
    if (viewChosenByUser() || drawing_ || dragging_ >= 0 || draggingPassage_ >= 0 || width() <= 1 || height() <= 1) return;
    const QRectF visible = visibleWorld();
    for (const auto* points : {&path_, &robot_})
        for (const QPointF& w : *points)
            if (!visible.contains(w)) {
                fitAll();
                return;
            }
}
void ArmCanvas::setWorkspace(double inner, double reach)
{
    const bool changed = reach != reach_;
    if (inner != inner_ || reach != reach_) backgroundValid_ = false;
    inner_ = inner;
    reach_ = reach;
    if (changed && !viewChosenByUser()) fitAll();  // a view the user chose stays
    update();
}

void ArmCanvas::fitAll()
{
    // The path, the base and the arm as drawn; the whole annulus only while there is no path.
    QRectF box(QPointF(-0.1, -0.1), QPointF(0.1, 0.1));
    if (path_.isEmpty()) box |= QRectF(QPointF(-reach_, -reach_), QPointF(reach_, reach_));
    for (const auto* points : {&path_, &robot_})
        for (const QPointF& w : *points) box |= QRectF(w, QSizeF(1e-6, 1e-6));
    fitTo(box.adjusted(-0.05, -0.05, 0.05, 0.05));
}
void ArmCanvas::setPlannedPath(const QVector<QPointF>& s) { planned_ = s; update(); }
void ArmCanvas::setStale(bool stale) { stale_ = stale; update(); }

void ArmCanvas::setColourKey(const QString& title, const QVector<ColourKeyEntry>& entries)
{
    keyTitle_ = title;
    key_ = entries;
    update();
}

void ArmCanvas::paintColourKey(QPainter& p) const
{
    if (key_.isEmpty()) return;
    // A swatch and a label a line, under the title, on a pale box in the lower left corner (the
    // path is drawn centred, so the corner is mostly empty).
    const QFontMetrics fm = p.fontMetrics();
    const int line = fm.height() + 2, swatch = fm.height() - 4, pad = 6;
    int width = fm.horizontalAdvance(keyTitle_);
    for (const ColourKeyEntry& e : key_) width = std::max(width, swatch + 6 + fm.horizontalAdvance(e.label));
    const int height = line * (static_cast<int>(key_.size()) + 1);
    const QRect box(pad, this->height() - height - 3 * pad, width + 2 * pad, height + 2 * pad);
    p.save();
    p.setRenderHint(QPainter::Antialiasing, false);
    p.setPen(QColor(180, 180, 180));
    p.setBrush(QColor(255, 255, 255, 225));
    p.drawRect(box);
    int y = box.top() + pad;
    p.setPen(QColor(40, 40, 40));
    p.drawText(QRect(box.left() + pad, y, width, line), Qt::AlignLeft | Qt::AlignVCenter, keyTitle_);
    for (const ColourKeyEntry& e : key_) {
        y += line;
        p.setPen(QColor(90, 90, 90));
        p.setBrush(QColor::fromRgb(e.colour));
        p.drawRect(QRect(box.left() + pad, y + (line - swatch) / 2, swatch, swatch));
        p.setPen(QColor(40, 40, 40));
        p.drawText(QRect(box.left() + pad + swatch + 6, y, width, line), Qt::AlignLeft | Qt::AlignVCenter, e.label);
    }
    p.restore();
}

void ArmCanvas::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    // The grid, the workspace and the path, then the coloured points, come from cached layers: a
    // live run recolours one batch per tick, and repainting 4 x 10^5 points (or even the grid and
    // the antialiased annulus) on every tick took the GUI thread's time from the workers.
    if (!backgroundValid_) rebuildBackgroundLayer();
    p.drawImage(QPointF(0, 0), background_);
    p.setRenderHint(QPainter::Antialiasing);
    if (!path_.isEmpty()) {
        if (!dotsValid_) rebuildDotLayer();
        p.drawImage(QPointF(0, 0), dots_);
    }
    if (!planned_.isEmpty()) {
        QPolygonF line;
        for (const QPointF& w : planned_) line << toScreen(w);
        // Near-black: a colour no IK colouring of the points takes (orange is worker 1's: a plan along
        // the path read as worker 1 having solved every point).
        p.setPen(QPen(stale_ ? QColor(160, 160, 160) : QColor(25, 25, 25), 2.0, stale_ ? Qt::DashLine : Qt::SolidLine));
        p.drawPolyline(line);
        p.setBrush(p.pen().color());
        for (const QPointF& s : line) p.drawEllipse(s, 2.5, 2.5);
    }
    // Passage points: diamonds on the path.
    for (int k = 0; k < passages_.size(); ++k) {
        const int i = passages_[k];
        if (i < 0 || i >= path_.size()) continue;
        const QPointF s = toScreen(path_[i]);
        QPolygonF d{s + QPointF(0, -8), s + QPointF(8, 0), s + QPointF(0, 8), s + QPointF(-8, 0)};
        p.setPen(QPen(QColor(120, 30, 160), 1.5));
        p.setBrush(QColor(190, 120, 230));
        p.drawPolygon(d);
    }
    // Waypoints of a drawn path.
    for (int k = 0; k < waypoints_.size(); ++k) {
        const QPointF s = toScreen(waypoints_[k]);
        p.setPen(QPen(QColor(20, 20, 30), 1.5));
        p.setBrush(k == selected_ ? QColor(255, 200, 40) : QColor(255, 255, 255));
        p.drawRect(QRectF(s - QPointF(5, 5), QSizeF(10, 10)));
    }
    if (!stroke_.isEmpty()) {
        QPolygonF line;
        for (const QPointF& w : stroke_) line << toScreen(w);
        p.setPen(QPen(QColor(30, 120, 60), 2));
        p.drawPolyline(line);
    }
    // The arm: links, joints, base and end effector.
    if (robot_.size() >= 2) {
        QPolygonF arm;
        for (const QPointF& w : robot_) arm << toScreen(w);
        p.setPen(QPen(QColor(40, 60, 90), 7, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        p.drawPolyline(arm);
        p.setPen(QPen(QColor(110, 160, 220), 4, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
        p.drawPolyline(arm);
        p.setPen(QPen(Qt::black, 1.2));
        p.setBrush(Qt::white);
        for (qsizetype i = 0; i + 1 < arm.size(); ++i) p.drawEllipse(arm[i], 4.5, 4.5);
        p.setBrush(QColor(230, 60, 50));
        p.drawEllipse(arm.back(), 4.0, 4.0);
        p.setBrush(QColor(60, 60, 60));
        p.drawRect(QRectF(arm.front() - QPointF(10, 0), QSizeF(20, 8)));
    }
    paintColourKey(p);
    if (stale_) {
        p.setPen(QColor(150, 80, 0));
        p.drawText(QPointF(12, 20), tr("Plan is stale: the set-up changed since it was planned"));
    }
}

int ArmCanvas::waypointAt(QPointF s) const
{
    for (int k = static_cast<int>(waypoints_.size()) - 1; k >= 0; --k)
        if (QLineF(toScreen(waypoints_[k]), s).length() <= kGrabRadius) return k;
    return -1;
}

int ArmCanvas::passageAt(QPointF s) const
{
    for (int k = 0; k < passages_.size(); ++k)
        if (passages_[k] >= 0 && passages_[k] < path_.size() && QLineF(toScreen(path_[passages_[k]]), s).length() <= kGrabRadius)
            return k;
    return -1;
}

int ArmCanvas::nearestPathPoint(QPointF w) const
{
    int best = -1;
    double bestD = 1e300;
    for (int i = 0; i < path_.size(); ++i) {
        const double d = QLineF(path_[i], w).length();
        if (d < bestD) { bestD = d; best = i; }
    }
    return best;
}

void ArmCanvas::mousePressEvent(QMouseEvent* e)
{
    if (panPress(e)) return;
    if (e->button() != Qt::LeftButton) return;
    const QPointF s = e->position(), w = toWorldSnapped(s);
    if (tool_ == Tool::FreeHand) {
        drawing_ = true;
        stroke_ = {w};
        return;
    }
    if (const int k = passageAt(s); k >= 0) {
        draggingPassage_ = k;
        return;
    }
    if (const int k = waypointAt(s); k >= 0) {
        selected_ = dragging_ = k;
        update();
        return;
    }
    if (tool_ == Tool::AddWaypoints) {
        waypoints_.append(w);
        selected_ = static_cast<int>(waypoints_.size()) - 1;
        emit waypointsEdited(waypoints_, false);
        update();
        return;
    }
    selected_ = -1;
    const int i = nearestPathPoint(w);
    if (i >= 0 && QLineF(toScreen(path_[i]), s).length() <= 3 * kGrabRadius) emit pathPointPicked(i);
    update();
}

void ArmCanvas::mouseMoveEvent(QMouseEvent* e)
{
    if (panMove(e)) return;
    const QPointF w = toWorldSnapped(e->position());
    if (drawing_) {
        stroke_.append(w);
        update();
    } else if (dragging_ >= 0) {
        waypoints_[dragging_] = w;
        emit waypointsEdited(waypoints_, true);
        update();
    } else if (draggingPassage_ >= 0) {
        const int i = nearestPathPoint(w);
        // Stay strictly between the neighbours, so the order along the path is kept.
        const int lo = draggingPassage_ > 0 ? passages_[draggingPassage_ - 1] + 1 : 1;
        const int hi = draggingPassage_ + 1 < passages_.size() ? passages_[draggingPassage_ + 1] - 1
                                                                : static_cast<int>(path_.size()) - 2;
        if (i >= 0 && lo <= hi) {
            passages_[draggingPassage_] = std::clamp(i, lo, hi);
            emit passagesEdited(passages_, true);
            update();
        }
    }
}

void ArmCanvas::mouseReleaseEvent(QMouseEvent* e)
{
    if (panRelease(e)) return;
    if (e->button() != Qt::LeftButton) return;
    if (drawing_) {
        drawing_ = false;
        const QVector<QPointF> stroke = stroke_;
        stroke_.clear();
        if (stroke.size() >= 2) emit freeHandDrawn(stroke);
        update();
    } else if (dragging_ >= 0) {
        dragging_ = -1;
        emit waypointsEdited(waypoints_, false);
    } else if (draggingPassage_ >= 0) {
        draggingPassage_ = -1;
        emit passagesEdited(passages_, false);
    }
}

void ArmCanvas::keyPressEvent(QKeyEvent* e)
{
    if ((e->key() == Qt::Key_Delete || e->key() == Qt::Key_Backspace) && selected_ >= 0 && selected_ < waypoints_.size()) {
        waypoints_.removeAt(selected_);
        selected_ = -1;
        emit waypointsEdited(waypoints_, false);
        update();
        return;
    }
    CanvasView::keyPressEvent(e);
}

}  // namespace variplan::widgets
