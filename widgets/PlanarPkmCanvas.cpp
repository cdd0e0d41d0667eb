#include "PlanarPkmCanvas.h"

#include <QMouseEvent>
#include <QPainter>
#include <cmath>

namespace variplan::widgets {

PlanarPkmCanvas::PlanarPkmCanvas(QWidget* parent) : TaskPointCanvas(parent)
{
    setObjectName("pkmCanvas");
    setPkm(PlanarPkm::seed001(), 0.05, 0.05);
}

void PlanarPkmCanvas::setPkm(const PlanarPkm& pkm, double type1Margin, double type2Margin, Type2Condition condition)
{
    pkm_ = pkm;
    margin1_ = type1Margin;
    margin2_ = type2Margin;
    condition_ = condition;
    rebuildRegions();
    update();
}

double PlanarPkmCanvas::shadedFraction(int type) const { return fraction_[type == 1 ? 0 : 1]; }

void PlanarPkmCanvas::rebuildRegions()
{
    // Sample the margins on a grid over the box and a border around it, once per model change
    // (not per paint): each pixel of the image is a 5 mm cell.
    const WorkspaceBox& b = pkm_.workspace;
    regionsWorld_ = QRectF(QPointF(b.xMin - 0.3, b.yMin - 0.3), QPointF(b.xMax + 0.3, b.yMax + 0.3));
    const int w = static_cast<int>(regionsWorld_.width() / 0.005), h = static_cast<int>(regionsWorld_.height() / 0.005);
    regions_ = QImage(w, h, QImage::Format_ARGB32);
    int inBox = 0, shaded[2] = {0, 0};
    // Shade up to twice the margin, so the user sees the approach to the limit as well.
    const double band1 = std::max(2.0 * margin1_, 0.1), band2 = std::max(2.0 * margin2_, 0.1);
    for (int j = 0; j < h; ++j)
        for (int i = 0; i < w; ++i) {
            const Point2 x(regionsWorld_.left() + (i + 0.5) * 0.005, regionsWorld_.bottom() - (j + 0.5) * 0.005);
            QRgb c = qRgba(0, 0, 0, 0);
            const bool inside = b.contains(x);
            if (!sliderPositions(pkm_, x)) c = qRgba(60, 60, 60, 70);  // a leg cannot reach its rail
            else {
                const SingularityMargins m = singularityMargins(pkm_, x);
                const double m2 = condition_ == Type2Condition::LegsParallel ? m.type2 : m.paperType2;
                if (m.type1 < band1) c = qRgba(220, 60, 40, m.type1 < margin1_ ? 120 : 50);
                else if (m2 < band2) c = qRgba(40, 90, 220, m2 < margin2_ ? 120 : 50);
                if (inside && m.type1 < margin1_) ++shaded[0];
                if (inside && m2 < margin2_) ++shaded[1];
            }
            inBox += inside;
            regions_.setPixel(i, j, c);
        }
    fraction_[0] = inBox ? double(shaded[0]) / inBox : 0.0;
    fraction_[1] = inBox ? double(shaded[1]) / inBox : 0.0;
}

std::vector<TaskPointCanvas::RegionKind> PlanarPkmCanvas::regionKinds() const
{
    return {{qRgb(220, 60, 40), tr("type-1 singularity region (leg near horizontal)")},
            {qRgb(40, 90, 220), condition_ == Type2Condition::LegsParallel ? tr("type-2 singularity region (legs near parallel)")
                                                                           : tr("type-2 singularity region (a leg near vertical, the paper's)")},
            {qRgb(60, 60, 60), tr("out of reach (a leg cannot reach its rail)")}};
}

void PlanarPkmCanvas::resizeEvent(QResizeEvent*) { fitAll(); }

void PlanarPkmCanvas::fitAll()
{
    const WorkspaceBox& b = pkm_.workspace;
    fitTo(QRectF(QPointF(-pkm_.baseHalfWidth - 0.2, b.yMin - 0.2), QPointF(pkm_.baseHalfWidth + 0.2, b.yMax + 1.9)));
}

QRectF PlanarPkmCanvas::taskBox() const
{
    const WorkspaceBox& b = pkm_.workspace;
    return QRectF(QPointF(b.xMin, b.yMin), QPointF(b.xMax, b.yMax));
}

void PlanarPkmCanvas::paintEvent(QPaintEvent*)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    paintGrid(p);
    paintRegions(p);
    const WorkspaceBox& b = pkm_.workspace;
    p.setPen(QPen(QColor(30, 120, 60), 2));
    p.setBrush(QColor(30, 160, 80, 25));
    p.drawRect(QRectF(toScreen({b.xMin, b.yMax}), toScreen({b.xMax, b.yMin})));
    // Rails.
    p.setPen(QPen(QColor(90, 90, 100), 4));
    for (double x : {-pkm_.baseHalfWidth, pkm_.baseHalfWidth}) p.drawLine(toScreen({x, b.yMin - 0.1}), toScreen({x, b.yMax + 1.9}));
    paintPlannedPath(p);
    // The machine at its pose: platform, legs and sliders.
    const QPointF ee = shownPosition();
    if (const auto sliders = sliderPositions(pkm_, Point2(ee.x(), ee.y()))) {
        const double r = pkm_.platformHalfWidth, R = pkm_.baseHalfWidth;
        const QPointF a1 = toScreen({ee.x() + r, ee.y()}), a2 = toScreen({ee.x() - r, ee.y()});
        const QPointF b1 = toScreen({R, (*sliders)[0]}), b2 = toScreen({-R, (*sliders)[1]});
        p.setPen(QPen(QColor(40, 60, 90), 4, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(a1, b1);
        p.drawLine(a2, b2);
        p.setPen(QPen(QColor(40, 60, 90), 6, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(a1, a2);
        p.setPen(QPen(Qt::black, 1));
        p.setBrush(QColor(110, 160, 220));
        p.drawRect(QRectF(b1 - QPointF(9, 6), QSizeF(18, 12)));
        p.drawRect(QRectF(b2 - QPointF(9, 6), QSizeF(18, 12)));
        p.setBrush(QColor(230, 60, 50));
        p.drawEllipse(toScreen(ee), 4, 4);
    }
    paintHandles(p);
    paintLegend(p);
}

}  // namespace variplan::widgets
