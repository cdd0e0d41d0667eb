#pragma once
// A graph filled point by point while a run delivers points in any order; series index i of
// 0..n-1 is the key. Two data containers are kept and written in place: every point, and, above
// 2 * maxBins points, each bin's minimum and maximum (two data points at the bin's first and last
// index). During a run the graph shows the bins, so a replot costs the bins, not the path (at
// 4 x 10^5 points a full-size scatter replot took ~30 ms of the GUI thread on every 30 ms tick);
// finish() hands the graph every point, for zooming in, without a copy. The bins are exact to
// the pixel as long as a bin is narrower than one. Both containers are reused by the next run of
// the same size (no fresh pages: their first-touch faults cost more than the writes).

#include <QPointer>
#include <QSharedPointer>
#include <limits>
#include <optional>
#include <qcustomplot.h>

namespace variplan::widgets {

class LiveSeries {
public:
    /// Prepares `graph` for `n` points, every one not yet set (NaN: drawn as a gap).
    void begin(QCPGraph* graph, int n, int maxBins = 2048);
    void set(int index, double value);
    /// The graph shows every point (O(1): the full container is already written).
    void finish();
    bool binned() const { return binSize_ > 1; }
    int binSize() const { return binSize_; }
    int size() const { return n_; }
    /// Extremes of the values set since begin() (+inf / -inf when none).
    double minimum() const { return min_; }
    double maximum() const { return max_; }

private:
    using Container = QCPDataContainer<QCPGraphData>;
    /// A container of `keys` points with NaN values, reusing `c` when the keys already match.
    static void prepare(QSharedPointer<Container>& c, int count, int binSize, int n);

    /// A scatter graph drawn as a band gets its markers, pen and antialiasing back.
    void showMarkersAgain();

    QPointer<QCPGraph> graph_;  ///< null once its plot deletes it (a new run clears the plot)
    int n_ = 0, binSize_ = 1;
    QSharedPointer<Container> full_, bins_;
    QCPGraphData* fullData_ = nullptr;  ///< first point of full_, cached: set() runs once per point
    QCPGraphData* binData_ = nullptr;
    double min_ = std::numeric_limits<double>::infinity(), max_ = -std::numeric_limits<double>::infinity();
    /// A scatter graph drawn as a band while binned: its markers, given back by finish().
    std::optional<QCPScatterStyle> scatterWhileFull_;
    QPen penWhileFull_;
    bool antialiasedWhileFull_ = true;
};

}  // namespace variplan::widgets
