#include "LiveSeries.h"

#include <algorithm>
#include <cmath>
#include <qcustomplot.h>

namespace variplan::widgets {

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Key of data point k: the index itself (binSize 1), or a bin's first / last index.
double keyOf(int k, int binSize, int n)
{
    if (binSize == 1) return k;
    const int b = k / 2;
    return k % 2 == 0 ? b * binSize : std::min(n - 1, (b + 1) * binSize - 1);
}
}  // namespace

void LiveSeries::prepare(QSharedPointer<Container>& c, int count, int binSize, int n)
{
    const bool reuse = c && c->size() == count && (count == 0 || (c->constBegin() + (count - 1))->key == keyOf(count - 1, binSize, n));
    if (!reuse) {
        c.reset(new Container);
        QVector<QCPGraphData> points(count);
        for (int k = 0; k < count; ++k) points[k] = QCPGraphData(keyOf(k, binSize, n), kNaN);
        c->set(points, true);
        return;
    }
    for (auto it = c->begin(); it != c->end(); ++it) it->value = kNaN;
}

void LiveSeries::begin(QCPGraph* graph, int n, int maxBins)
{
    if (graph_ == graph) showMarkersAgain();  // a run that never finished: the graph's own style back
    scatterWhileFull_.reset();
    graph_ = graph;
    n_ = std::max(0, n);
    binSize_ = n_ <= 2 * maxBins ? 1 : (n_ + maxBins - 1) / maxBins;
    min_ = std::numeric_limits<double>::infinity();
    max_ = -min_;
    prepare(full_, n_, 1, n_);
    fullData_ = n_ > 0 ? &*full_->begin() : nullptr;
    if (binSize_ > 1) {
        const int bins = (n_ + binSize_ - 1) / binSize_;
        prepare(bins_, 2 * bins, binSize_, n_);
        binData_ = &*bins_->begin();
        graph_->setData(bins_);
        // A scatter graph shows its bins as the band between their extremes (one polyline): the
        // same pixels' extent, at a fraction of the cost of a marker per bin end (measured: docs/design.md "The window's live runs").
        if (graph_->scatterStyle().shape() != QCPScatterStyle::ssNone && graph_->lineStyle() == QCPGraph::lsNone) {
            scatterWhileFull_ = graph_->scatterStyle();
            graph_->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssNone));
            graph_->setLineStyle(QCPGraph::lsLine);
            penWhileFull_ = graph_->pen();
            QPen thin = graph_->pen();
            thin.setWidthF(1.0);
            graph_->setPen(thin);
            antialiasedWhileFull_ = graph_->antialiased();
            graph_->setAntialiased(false);
        }
    } else {
        binData_ = nullptr;
        graph_->setData(full_);
    }
}

void LiveSeries::set(int index, double value)
{
    if (!graph_ || index < 0 || index >= n_) return;
    fullData_[index].value = value;
    if (!std::isfinite(value)) return;
    min_ = std::min(min_, value);
    max_ = std::max(max_, value);
    if (binSize_ == 1) return;
    // NaN (not set yet) fails both comparisons, so test for it: the first value of a bin sets both.
    QCPGraphData& lo = binData_[2 * (index / binSize_)];
    QCPGraphData& hi = binData_[2 * (index / binSize_) + 1];
    if (std::isnan(lo.value) || value < lo.value) lo.value = value;
    if (std::isnan(hi.value) || value > hi.value) hi.value = value;
}

void LiveSeries::finish()
{
    if (graph_ && binSize_ > 1) graph_->setData(full_);
    showMarkersAgain();
    binSize_ = 1;
}

void LiveSeries::showMarkersAgain()
{
    if (graph_ && scatterWhileFull_) {
        graph_->setLineStyle(QCPGraph::lsNone);
        graph_->setScatterStyle(*scatterWhileFull_);
        graph_->setPen(penWhileFull_);
        graph_->setAntialiased(antialiasedWhileFull_);
    }
    scatterWhileFull_.reset();
}

}  // namespace variplan::widgets
