#pragma once
// The planar five-bar's canvas: the two actuated joints on the base, both legs (proximal and distal
// links) at the pose shown, the end effector's box with the type-1 (a leg's links aligned) and
// type-2 (the distal links aligned) regions shaded up to twice their margins, the points a task
// passes (start, target, passages: dragged to edit) and the planned path.

#include "TaskPointCanvas.h"
#include "model/FiveBar.h"

#include <QImage>
#include <QVector>

namespace variplan::widgets {

class FiveBarCanvas : public TaskPointCanvas {
    Q_OBJECT
public:
    explicit FiveBarCanvas(QWidget* parent = nullptr);

    /// The mechanism and the sines below which a region counts as near a singularity.
    void setFiveBar(const FiveBar& bar, double type1Margin, double type2Margin);
    /// Shows the base, the legs' reach over the box and the box whole.
    void fitAll() override;
    /// Fraction of the box shaded as type-1 / type-2 region (below the margin itself).
    double shadedFraction(int type) const { return fraction_[type == 1 ? 0 : 1]; }

protected:
    void paintEvent(QPaintEvent*) override;
    void resizeEvent(QResizeEvent*) override { fitAll(); }
    QRectF taskBox() const override { return QRectF(QPointF(bar_.xMin, bar_.yMin), QPointF(bar_.xMax, bar_.yMax)); }
    std::vector<RegionKind> regionKinds() const override;
    QString boxLegend() const override;

private:
    void rebuildRegions();

    FiveBar bar_;
    double margin1_ = 0.1, margin2_ = 0.1;
    double fraction_[2] = {0.0, 0.0};
};

}  // namespace variplan::widgets
