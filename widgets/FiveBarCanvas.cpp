#include "FiveBarCanvas.h"

#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace variplan::widgets {

FiveBarCanvas::FiveBarCanvas(QWidget* parent) : TaskPointCanvas(parent)
{
    setObjectName("fiveBarCanvas");
    setFiveBar(FiveBar{}, 0.1, 0.1);
}

void FiveBarCanvas::setFiveBar(const FiveBar& bar, double type1Margin, double type2Margin)
{
    bar_ = bar;
    margin1_ = type1Margin;
    margin2_ = type2Margin;
    rebuildRegions();
    update();
}


void FiveBarCanvas::rebuildRegions()
{
    // The margins sampled once per model change on 2 mm cells over the box and a border around it.
    const double cell = 0.002, border = 0.08;
    regionsWorld_ = QRectF(QPointF(bar_.xMin - border, bar_.yMin - border), QPointF(bar_.xMax + border, bar_.yMax + border));
    const int w = static_cast<int>(regionsWorld_.width() / cell), h = static_cast<int>(regionsWorld_.height() / cell);
    regions_ = QImage(std::max(1, w), std::max(1, h), QImage::Format_ARGB32);
    int inBox = 0, shaded[2] = {0, 0};
    const double band1 = std::max(2.0 * margin1_, 0.1), band2 = std::max(2.0 * margin2_, 0.1);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const Point2 x(regionsWorld_.left() + (i + 0.5) * cell, regionsWorld_.bottom() - (j + 0.5) * cell);
            const bool inside = x.x() >= bar_.xMin && x.x() <= bar_.xMax && x.y() >= bar_.yMin && x.y() <= bar_.yMax;
            const FiveBarMargins m = fiveBarMargins(bar_, x);
            const bool reachable = std::isfinite(m.type1[0]) && std::isfinite(m.type1[1]);  // (std::min passes a NaN on)
            const double m1 = std::min(m.type1[0], m.type1[1]);
            QRgb c = qRgba(0, 0, 0, 0);
            if (!reachable) c = qRgba(60, 60, 60, 70);  // out of a leg's reach
            else if (m1 < band1) c = qRgba(220, 60, 40, m1 < margin1_ ? 120 : 50);
            else if (m.type2 < band2) c = qRgba(40, 90, 220, m.type2 < margin2_ ? 120 : 50);
            if (inside && reachable) {
                shaded[0] += m1 < margin1_;
                shaded[1] += m.type2 < margin2_;
            }
            inBox += inside;
            regions_.setPixel(i, j, c);
        }
    fraction_[0] = inBox ? double(shaded[0]) / inBox : 0.0;
    fraction_[1] = inBox ? double(shaded[1]) / inBox : 0.0;
}

std::vector<TaskPointCanvas::RegionKind> FiveBarCanvas::regionKinds() const
{
    return {{qRgb(220, 60, 40), tr("type-1 singularity region (a leg's links near aligned)")},
            {qRgb(40, 90, 220), tr("type-2 singularity region (the distal links near aligned)")},
            {qRgb(60, 60, 60), tr("out of a leg's reach")}};
}

QString FiveBarCanvas::boxLegend() const
{
    return tr("workspace box (working mode %1)").arg(QString::fromStdString(workingModeString(bar_.elbows)));
}

void FiveBarCanvas::fitAll()
{
    const double reach = bar_.proximalLength;
    fitTo(QRectF(QPointF(std::min(bar_.xMin, -bar_.baseHalfWidth - reach) - 0.03, -0.05),
                 QPointF(std::max(bar_.xMax, bar_.baseHalfWidth + reach) + 0.03, bar_.yMax + 0.05)));
}

void FiveBarCanvas::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    paintGrid(p);
    paintRegions(p);
    p.setPen(QPen(QColor(30, 120, 60), 2));
    p.setBrush(QColor(30, 160, 80, 25));
    p.drawRect(QRectF(toScreen({bar_.xMin, bar_.yMax}), toScreen({bar_.xMax, bar_.yMin})));
    // The base between the actuated joints.
    p.setPen(QPen(QColor(90, 90, 100), 5, Qt::SolidLine, Qt::RoundCap));
    p.drawLine(toScreen({-bar_.baseHalfWidth - 0.02, 0.0}), toScreen({bar_.baseHalfWidth + 0.02, 0.0}));
    paintPlannedPath(p);
    // The mechanism at its pose: proximal links (thick), distal links, joints.
    const QPointF ee = shownPosition();
    if (const auto elbows = fiveBarElbows(bar_, Point2(ee.x(), ee.y()))) {
        for (int i = 0; i < 2; ++i) {
            const Point2 a = bar_.base(i), b = (*elbows)[static_cast<std::size_t>(i)];
            p.setPen(QPen(QColor(40, 60, 90), 7, Qt::SolidLine, Qt::RoundCap));
            p.drawLine(toScreen({a.x(), a.y()}), toScreen({b.x(), b.y()}));
            p.setPen(QPen(QColor(70, 110, 170), 4, Qt::SolidLine, Qt::RoundCap));
            p.drawLine(toScreen({b.x(), b.y()}), toScreen(ee));
            p.setPen(QPen(Qt::black, 1));
            p.setBrush(QColor(110, 160, 220));
            p.drawEllipse(toScreen({a.x(), a.y()}), 8, 8);  // an actuator
            p.setBrush(Qt::white);
            p.drawEllipse(toScreen({b.x(), b.y()}), 4, 4);
        }
        p.setBrush(QColor(230, 60, 50));
        p.drawEllipse(toScreen(ee), 5, 5);
    }
    paintHandles(p);
    paintLegend(p);
}

}  // namespace variplan::widgets
