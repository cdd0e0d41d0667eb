#pragma once
// The PKM's canvas: the workspace box, the regions near type-1 (a leg horizontal) and type-2 (legs
// parallel; or, as the paper states it, a leg vertical) singularities shaded from the model's own margins, the rails, the machine at a chosen
// sample, and the start, target and passage points, which the user drags inside the box.

#include "TaskPointCanvas.h"
#include "model/PlanarPkm.h"

#include <QImage>
#include <QVector>

namespace variplan::widgets {

class PlanarPkmCanvas : public TaskPointCanvas {
    Q_OBJECT
public:
    explicit PlanarPkmCanvas(QWidget* parent = nullptr);

    /// The machine and the margins below which a region counts as near a singularity.
    /// condition: which type-2 region is shaded (legs parallel, or the paper's leg vertical).
    void setPkm(const PlanarPkm& pkm, double type1Margin, double type2Margin,
                Type2Condition condition = Type2Condition::LegsParallel);
    Type2Condition type2Condition() const { return condition_; }
    /// Shows the rails, the legs' reach and the workspace box whole.
    void fitAll() override;
    /// Fraction of the workspace box's area shaded as type-1 / type-2 region (for tests and the legend).
    double shadedFraction(int type) const;

protected:
    void paintEvent(QPaintEvent*) override;
    void resizeEvent(QResizeEvent*) override;
    QRectF taskBox() const override;
    std::vector<RegionKind> regionKinds() const override;
    QString boxLegend() const override { return tr("workspace box"); }

private:
    void rebuildRegions();

    PlanarPkm pkm_;
    double margin1_ = 0.05, margin2_ = 0.05;
    Type2Condition condition_ = Type2Condition::LegsParallel;
    double fraction_[2] = {0, 0};
};

}  // namespace variplan::widgets
