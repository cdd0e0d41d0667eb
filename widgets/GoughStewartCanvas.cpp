#include "GoughStewartCanvas.h"

#include <QFontMetricsF>
#include <QHelpEvent>
#include <QMouseEvent>
#include <QToolTip>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace variplan::widgets {

namespace {
constexpr GoughStewartCanvas::View kViews[] = {GoughStewartCanvas::View::Top, GoughStewartCanvas::View::Front, GoughStewartCanvas::View::Side,
                                          GoughStewartCanvas::View::Oblique};
const char* viewTitle(GoughStewartCanvas::View v)
{
    switch (v) {
    case GoughStewartCanvas::View::Top: return "top (x right, y up)";
    case GoughStewartCanvas::View::Front: return "front (x right, z up)";
    case GoughStewartCanvas::View::Side: return "side (y right, z up)";
    case GoughStewartCanvas::View::Oblique: return "oblique (drag to turn)";
    }
    return "";
}

/// The hexagon through six points in the order of their angle about the centre.
QPolygonF hexagon(const std::array<QPointF, 6>& p, const std::array<double, 6>& angle)
{
    std::array<int, 6> order{0, 1, 2, 3, 4, 5};
    std::sort(order.begin(), order.end(), [&](int a, int b) { return angle[a] < angle[b]; });
    QPolygonF poly;
    for (int i : order) poly << p[i];
    return poly;
}
}  // namespace

GoughStewartCanvas::GoughStewartCanvas(QWidget* parent) : QWidget(parent)
{
    setObjectName("hexapodCanvas");
    setMinimumSize(360, 300);
    setMouseTracking(false);
}

void GoughStewartCanvas::setHexapod(const GoughStewart& h) { hexapod_ = h; update(); }

void GoughStewartCanvas::setPoses(const Vector6d& start, const Vector6d& target, const std::vector<Vector6d>& passages)
{
    start_ = start;
    target_ = target;
    passages_ = passages;
    update();
}

void GoughStewartCanvas::setPlannedPath(const std::vector<Vector6d>& samples) { planned_ = samples; update(); }

void GoughStewartCanvas::setPose(const std::optional<Vector6d>& pose, const std::optional<Vector6d>& legForces)
{
    pose_ = pose;
    forces_ = legForces;
    update();
}

void GoughStewartCanvas::setStale(bool stale) { stale_ = stale; update(); }

void GoughStewartCanvas::setRefusedMachine(const QString& issue)
{
    refusedMachine_ = issue;
    update();
}

void GoughStewartCanvas::setViewAngles(double azimuth, double elevation)
{
    azimuth_ = azimuth;
    elevation_ = std::clamp(elevation, -1.5, 1.5);
    update();
}

QRectF GoughStewartCanvas::viewRect(View view) const
{
    const double w = width() / 2.0, h = (height() - legendHeight()) / 2.0;  // the legend's lines below
    const int i = static_cast<int>(view);
    return QRectF((i % 2) * w, (i / 2) * h, w, h).adjusted(4, 18, -4, -4);
}

QPointF GoughStewartCanvas::flat(View view, const Eigen::Vector3d& p) const
{
    switch (view) {
    case View::Top: return {p.x(), p.y()};
    case View::Front: return {p.x(), p.z()};
    case View::Side: return {p.y(), p.z()};
    case View::Oblique: {
        // Turn about z by the azimuth, tilt towards the viewer by the elevation, drop depth.
        const double ca = std::cos(azimuth_), sa = std::sin(azimuth_), ce = std::cos(elevation_), se = std::sin(elevation_);
        const double x = ca * p.x() - sa * p.y(), depth = sa * p.x() + ca * p.y();
        return {x, ce * p.z() - se * depth};
    }
    }
    return {};
}

QPointF GoughStewartCanvas::project(View view, const Eigen::Vector3d& point) const
{
    // Every view has the same scale, chosen so the base circle and the highest reach fit.
    double radius = 0.0;
    for (const auto& b : hexapod_.basePoints) radius = std::max(radius, b.head<2>().norm());
    const double top = hexapod_.poseMax[2] + 0.2;
    // The oblique view tilts the base circle into an ellipse of half-height sin(elevation) R.
    const double ce = std::cos(elevation_), se = std::abs(std::sin(elevation_));
    const double height = view == View::Top ? 2.0 * radius : view == View::Oblique ? ce * top + 2.0 * se * radius : top;
    const double extent = std::max(2.0 * radius + 0.3, height + 0.2);
    const QRectF r = viewRect(view);
    const double scale = std::min(r.width(), r.height()) / extent;
    const QPointF f = flat(view, point);
    const double zCentre = view == View::Top ? 0.0 : view == View::Oblique ? ce * top / 2.0 : top / 2.0;
    return {r.center().x() + scale * f.x(), r.center().y() - scale * (f.y() - zCentre)};
}

QColor GoughStewartCanvas::legColour(int leg) const
{
    const Vector6d q = pose();
    if (forces_) {
        // Force relative to its limit: blue (none) -> red (at the limit).
        const double f = (*forces_)[leg];
        const double limit = f >= 0 ? hexapod_.forceMax[leg] : -hexapod_.forceMin[leg];
        const double u = std::clamp(std::abs(f) / std::max(limit, 1e-9), 0.0, 1.0);
        return QColor::fromHsvF(0.66 * (1.0 - u), 0.85, 0.85);
    }
    const double l = legLengths(hexapod_, q)[leg];
    const double u = (l - hexapod_.legMin) / (hexapod_.legMax - hexapod_.legMin);
    if (u < 0.0 || u > 1.0) return QColor(200, 0, 0);
    // Green in mid-stroke, orange then red within 10 % of either end.
    const double edge = std::min(u, 1.0 - u);
    return edge > 0.1 ? QColor(40, 160, 70) : QColor::fromHsvF(0.08 * edge / 0.1, 0.9, 0.9);
}

void GoughStewartCanvas::drawView(QPainter& g, View view) const
{
    const QRectF r = viewRect(view);
    g.save();
    g.setClipRect(r.adjusted(-2, -16, 2, 2));
    g.setPen(QPen(QColor(210, 210, 210)));
    g.setBrush(Qt::NoBrush);
    g.drawRect(r);
    g.setPen(Qt::darkGray);
    g.drawText(QPointF(r.left() + 4, r.top() - 4), QString::fromLatin1(viewTitle(view)));
    const GoughStewart& h = hexapod_;
    // Floor line / base.
    std::array<QPointF, 6> base, plat;
    std::array<double, 6> baseAngle, platAngle;
    for (int i = 0; i < 6; ++i) {
        base[i] = project(view, h.basePoints[i]);
        baseAngle[i] = std::atan2(h.basePoints[i].y(), h.basePoints[i].x());
    }
    g.setPen(QPen(QColor(90, 90, 90), 1.5));
    g.setBrush(QColor(160, 160, 160, 90));
    g.drawPolygon(hexagon(base, baseAngle));
    auto marker = [&](const Vector6d& q, const QColor& c, bool diamond) {
        const QPointF p = project(view, q.head<3>());
        g.setPen(QPen(c.darker(130), 1.2));
        g.setBrush(c);
        if (diamond) g.drawPolygon(QPolygonF{p + QPointF(0, -6), p + QPointF(6, 0), p + QPointF(0, 6), p + QPointF(-6, 0)});
        else g.drawEllipse(p, 5, 5);
    };
    marker(start_, QColor(40, 170, 60), false);
    marker(target_, QColor(210, 50, 40), false);
    for (const Vector6d& pp : passages_) marker(pp, QColor(240, 170, 0), true);
    // The machine at its pose: legs, platform, platform frame.
    const Vector6d q = pose();
    const LegGeometry legs = legGeometry(h, q);
    const Eigen::Matrix3d R = rotationFromRollPitchYaw(q.tail<3>());
    for (int i = 0; i < 6; ++i) {
        plat[i] = project(view, legs.platformJoints[i]);
        platAngle[i] = std::atan2(h.platformPoints[i].y(), h.platformPoints[i].x());
        g.setPen(QPen(legColour(i), 3.0, Qt::SolidLine, Qt::RoundCap));
        g.drawLine(base[i], plat[i]);
    }
    g.setPen(QPen(QColor(20, 60, 140), 1.5));
    g.setBrush(QColor(70, 120, 220, 110));
    g.drawPolygon(hexagon(plat, platAngle));
    // The planned path of the platform origin over the machine, in magenta (a hue neither leg colour
    // map uses; grey and dashed while stale), a dot at each sample: drawn under the platform in the
    // legs' blue it could not be seen.
    if (planned_.size() >= 2) {
        QPainterPath path;
        path.moveTo(project(view, planned_.front().head<3>()));
        for (const Vector6d& s : planned_) path.lineTo(project(view, s.head<3>()));
        const QColor c = stale_ ? QColor(160, 160, 160) : kPlannedPathColour;
        g.setBrush(Qt::NoBrush);
        g.setPen(QPen(c, 2.0, stale_ ? Qt::DashLine : Qt::SolidLine));
        g.drawPath(path);
        g.setPen(Qt::NoPen);
        g.setBrush(c);
        for (const Vector6d& s : planned_) g.drawEllipse(project(view, s.head<3>()), 2.0, 2.0);
    }
    const QPointF o = project(view, q.head<3>());
    const QColor axes[3] = {QColor(200, 30, 30), QColor(30, 150, 30), QColor(30, 30, 200)};
    for (int a = 0; a < 3; ++a) {
        g.setPen(QPen(axes[a], 2.0));
        g.drawLine(o, project(view, q.head<3>() + 0.15 * R.col(a)));
    }
    g.restore();
}

void GoughStewartCanvas::paintEvent(QPaintEvent*)
{
    // The legend first: its lines set the room the views have above it.
    const QStringList lines = legendLines();
    legendLineCount_ = static_cast<int>(lines.size());
    QPainter g(this);
    g.setRenderHint(QPainter::Antialiasing);
    g.fillRect(rect(), Qt::white);
    for (View v : kViews) drawView(g, v);
    g.setPen(workspaceViolation(hexapod_, pose()) || !refusedMachine_.isEmpty() ? QColor(190, 0, 0) : Qt::darkGray);
    const double spacing = QFontMetricsF(font()).lineSpacing();
    double y = height() - legendHeight() + 2;
    for (const QString& line : lines) {
        g.drawText(QRectF(6, y, width() - 12, spacing), Qt::AlignLeft | Qt::AlignVCenter, line);
        y += spacing;
    }
}

QStringList GoughStewartCanvas::legendParts() const
{
    // What the leg colours mean, and the singularity measures at the drawn pose.
    const Vector6d q = pose();
    const HexapodSingularity s = singularityMeasures(hexapod_, q);
    QStringList parts;
    if (!refusedMachine_.isEmpty()) parts << QString("Drawn: the last valid machine (the one set is refused: %1)").arg(refusedMachine_);
    parts << QString("legs coloured by %1").arg(forces_ ? "force / limit (blue 0 → red at the limit)" : "stroke use (red within 10 % of an end)");
    if (planned_.size() >= 2) parts << (stale_ ? "planned path grey, dashed" : "planned path in magenta");
    parts << QString("det J⁻¹ ratio %1, cond %2").arg(s.relativeDeterminant, 0, 'f', 3).arg(s.conditionNumber, 0, 'f', 1);
    if (const auto why = workspaceViolation(hexapod_, q)) parts << QString::fromStdString(*why);
    if (stale_) parts << "(plan stale: the set-up changed)";
    return parts;
}

QStringList GoughStewartCanvas::legendLines() const
{
    // The parts packed into lines of the canvas's width; a part wider than a line is cut with "..."
    // (its own line; the whole text is in the widget's tooltip).
    const QFontMetricsF metrics(font());
    const double room = std::max(40.0, width() - 12.0);
    const QString gap = QStringLiteral("   ");
    QStringList lines;
    for (const QString& part : legendParts()) {
        if (!lines.isEmpty() && metrics.horizontalAdvance(lines.back() + gap + part) <= room) lines.back() += gap + part;
        else lines << metrics.elidedText(part, Qt::ElideRight, room);
    }
    return lines;
}

double GoughStewartCanvas::legendHeight() const { return legendLineCount_ * QFontMetricsF(font()).lineSpacing() + 4.0; }

bool GoughStewartCanvas::event(QEvent* e)
{
    // Over the legend, its parts whole, one a line (a part cut with "..." at a narrow width).
    if (e->type() == QEvent::ToolTip) {
        auto* help = static_cast<QHelpEvent*>(e);
        if (help->pos().y() >= height() - legendHeight()) QToolTip::showText(help->globalPos(), legendParts().join('\n'), this);
        else QToolTip::hideText();
        return true;
    }
    return QWidget::event(e);
}

void GoughStewartCanvas::mousePressEvent(QMouseEvent* event)
{
    turning_ = viewRect(View::Oblique).contains(event->position());
    dragFrom_ = event->position().toPoint();
}

void GoughStewartCanvas::mouseMoveEvent(QMouseEvent* event)
{
    if (!turning_ || !(event->buttons() & Qt::LeftButton)) return;
    const QPoint d = event->position().toPoint() - dragFrom_;
    dragFrom_ = event->position().toPoint();
    setViewAngles(azimuth_ + d.x() * 0.01, elevation_ + d.y() * 0.01);
}

}  // namespace variplan::widgets
