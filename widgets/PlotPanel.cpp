#include "PlotPanel.h"

#include <QLabel>
#include <algorithm>
#include <cmath>
#include <QVBoxLayout>
#include <qcustomplot.h>

namespace variplan::widgets {

PlotPanel::PlotPanel(const QString& title, const QString& xTitle, const QString& yTitle, QWidget* parent)
    : QWidget(parent), title_(title), shownTitle_(title), plot_(new QCustomPlot(this)), readout_(new QLabel(this)),
      crossX_(new QCPItemStraightLine(plot_)), crossY_(new QCPItemStraightLine(plot_))
{
    for (QCPItemStraightLine* line : {crossX_, crossY_}) {
        line->setPen(QPen(QColor(120, 120, 120), 1, Qt::DotLine));
        line->setVisible(false);
        line->setSelectable(false);
    }
    plot_->installEventFilter(this);  // hide the cross-hair when the mouse leaves
    setObjectName(title);
    plot_->setObjectName(title + " plot");
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(plot_, 1);
    layout->addWidget(readout_);
    readout_->setText(tr("move the cursor over the plot for a read-out; drag to pan, wheel to zoom"));
    readout_->setStyleSheet("color: #555;");
    readout_->setWordWrap(true);
    // Room for the cursor's line and the series' line from the start: the plot does not shrink
    // (nor the canvas above its dock) when the second line appears.
    readout_->setMinimumHeight(2 * readout_->fontMetrics().lineSpacing() + 2);
    plot_->plotLayout()->insertRow(0);
    titleElement_ = new QCPTextElement(plot_, title, QFont("DejaVu Sans", 10, QFont::Bold));
    plot_->plotLayout()->addElement(0, 0, titleElement_);
    plot_->xAxis->setLabel(xTitle);
    plot_->yAxis->setLabel(yTitle);
    plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    plot_->legend->setVisible(false);  // shown once it has entries (refresh)
    plot_->legend->setFont(QFont("DejaVu Sans", 8));
    plot_->legend->setBrush(QColor(255, 255, 255, 210));
    plot_->setMinimumSize(320, 220);
    connect(plot_, &QCustomPlot::mouseMove, this, [this](QMouseEvent* e) { crossHairAt(e->position()); });
    // Any replot (QCustomPlot's own on a resize too) brings the buffers up to date.
    connect(plot_, &QCustomPlot::beforeReplot, this, [this] { staleWhileHidden_ = false; });
    // After a resize, a zoom or a drag the legend's corner is chosen again, from the layout just made
    // (queued: the layout is not changed in the middle of a replot).
    const auto placementDue = [this] { legendPlacementDue_ = plot_->legend->visible(); };
    connect(plot_, &QCustomPlot::mouseRelease, this, placementDue);
    connect(plot_, &QCustomPlot::mouseWheel, this, placementDue);
    connect(plot_, &QCustomPlot::afterLayout, this, [this] {
        if (!legendPlacementDue_) return;
        legendPlacementDue_ = false;
        QMetaObject::invokeMethod(this, [this] {
            const bool outside = legendOutside_;
            const Qt::Alignment corner = outside ? Qt::Alignment() : plot_->axisRect()->insetLayout()->insetAlignment(0);
            placeLegend();
            if (outside != legendOutside_ || (!outside && corner != plot_->axisRect()->insetLayout()->insetAlignment(0)))
                plot_->replot(QCustomPlot::rpQueuedReplot);
        }, Qt::QueuedConnection);
    });
}

QString PlotPanel::crossHairAt(QPointF pixel)
{
    // Nothing plotted: no coordinates over the placeholder ("time = 0.4711, leg force = 0.6312" read
    // as data of a plan that was not there).
    bool anyData = false;
    for (int i = 0; i < plot_->plottableCount(); ++i) {  // graphs and bars (the Workers plot) alike
        QCPAbstractPlottable* p = plot_->plottable(i);
        anyData |= p->visible() && p->interface1D() && p->interface1D()->dataCount() > 0;
    }
    if (!anyData) {
        crossX_->setVisible(false);
        crossY_->setVisible(false);
        readout_->setText(tr("nothing plotted here yet"));
        plot_->replot(QCustomPlot::rpQueuedReplot);
        return readout_->text();
    }
    const double x = plot_->xAxis->pixelToCoord(pixel.x()), y = plot_->yAxis->pixelToCoord(pixel.y());
    crossX_->point1->setCoords(x, 0);
    crossX_->point2->setCoords(x, 1);
    crossY_->point1->setCoords(0, y);
    crossY_->point2->setCoords(1, y);
    crossX_->setVisible(true);
    crossY_->setVisible(true);
    // Each axis to its resolution (a thousandth of its range), then every named series' value at the
    // data point nearest the cursor's key, on its own axis.
    auto atResolution = [](double v, const QCPRange& range) {
        const double step = range.size() / 1000.0;
        if (!(step > 0) || !std::isfinite(v)) return QString::number(v, 'g', 6);
        const int digits = std::clamp(static_cast<int>(std::ceil(std::log10(std::max(std::abs(v), step) / step))) + 1, 2, 9);
        return QString::number(v, 'g', digits);
    };
    QString text = QStringLiteral("%1 = %2,  %3 = %4")
                       .arg(plot_->xAxis->label(), atResolution(x, plot_->xAxis->range()), plot_->yAxis->label(), atResolution(y, plot_->yAxis->range()));
    QStringList series;
    for (int g = 0; g < plot_->graphCount(); ++g) {
        const QCPGraph* graph = plot_->graph(g);
        if (graph->name().isEmpty() || graph->data()->isEmpty() || !graph->visible()) continue;
        // A named point under the cursor (a study's value): the point itself, named.
        if (const LabelledPoint* p = labelledPointNear(g, pixel)) {
            series << QStringLiteral("%1: %2 at %3 (%4)").arg(graph->name(), atResolution(p->value, graph->valueAxis()->range()),
                                                               atResolution(p->key, graph->keyAxis()->range()), p->label);
            continue;
        }
        // A line at the cursor's key (between its two points, as drawn: a limit line reads its level
        // there, not at its end); points: the nearest one.
        const double gx = graph->keyAxis() == plot_->xAxis ? x : graph->keyAxis()->pixelToCoord(pixel.x());
        auto it = graph->data()->findBegin(gx, true);  // at or just below gx
        auto next = it + 1;
        const bool between = next != graph->data()->constEnd() && it->key <= gx && gx <= next->key;
        if (graph->lineStyle() == QCPGraph::lsLine && between && std::isfinite(it->value) && std::isfinite(next->value) && next->key > it->key) {
            const double v = it->value + (next->value - it->value) * (gx - it->key) / (next->key - it->key);
            series << QStringLiteral("%1: %2").arg(graph->name(), atResolution(v, graph->valueAxis()->range()));
            continue;
        }
        if (next != graph->data()->constEnd() && std::abs(next->key - gx) < std::abs(it->key - gx)) it = next;
        series << QStringLiteral("%1: %2 at %3").arg(graph->name(), atResolution(it->value, graph->valueAxis()->range()),
                                                      atResolution(it->key, graph->keyAxis()->range()));
    }
    if (!series.isEmpty()) text += QStringLiteral("\n") + series.join(QStringLiteral(";  "));
    readout_->setText(text);
    plot_->replot(QCustomPlot::rpQueuedReplot);
    return text;
}

bool PlotPanel::eventFilter(QObject* watched, QEvent* event)
{
    if (watched == plot_ && event->type() == QEvent::Paint && staleWhileHidden_) {
        // Coming on screen (its tab raised, its dock opened, a grab): its layers are drawn into
        // their buffers now, so this very paint shows the current data.
        staleWhileHidden_ = false;
        plot_->replot(QCustomPlot::rpQueuedRefresh);
    }
    if (watched == plot_ && event->type() == QEvent::Resize) {
        legendPlacementDue_ = plot_->legend->visible();
        if (!note_.isEmpty()) fitTitle(plot_->width());
    }
    if (watched == plot_ && event->type() == QEvent::Leave) {
        crossX_->setVisible(false);
        crossY_->setVisible(false);
        plot_->replot(QCustomPlot::rpQueuedReplot);
    }
    return QWidget::eventFilter(watched, event);
}

QCPGraph* PlotPanel::graph(int i, const QString& name, const QColor& colour, bool onRightAxis, bool scatter)
{
    while (plot_->graphCount() <= i) plot_->addGraph();
    QCPGraph* g = plot_->graph(i);
    if (onRightAxis && g->valueAxis() != plot_->yAxis2) {
        plot_->removeGraph(g);
        g = plot_->addGraph(plot_->xAxis, plot_->yAxis2);
        plot_->yAxis2->setVisible(true);
    }
    g->setName(name);
    if (!name.isEmpty()) plot_->legend->setVisible(true);
    g->setPen(QPen(colour, 1.6));
    if (scatter) {
        g->setLineStyle(QCPGraph::lsNone);
        // Squares, not discs: a disc is a curve to stroke, and 10^5 of them cost a replot most of its time.
        g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssSquare, colour, colour, 3));
        g->setAntialiasedScatters(false);  // axis-aligned squares look the same without
    }
    g->setAdaptiveSampling(true);
    return g;
}

void PlotPanel::setData(int i, const QVector<double>& x, const QVector<double>& y)
{
    // Sorted by key only when it is (a Pareto front comes in the order of its weights): the graph
    // sorts otherwise, or its look-ups -- the read-out's -- find the wrong point.
    if (i < plot_->graphCount()) {
        plot_->graph(i)->setData(x, y, std::is_sorted(x.begin(), x.end()));
        QCPGraph* graph = plot_->graph(i);
        if (!x.isEmpty() && graph->property("offLegendWhileEmpty").toBool() && graph->addToLegend()) graph->setProperty("offLegendWhileEmpty", false);
    }
    if (i < pointLabels_.size()) pointLabels_[i].clear();
}

void PlotPanel::setPointLabels(int i, const QVector<double>& x, const QVector<double>& y, const QStringList& labels)
{
    if (i < 0) return;
    if (pointLabels_.size() <= i) pointLabels_.resize(i + 1);
    QVector<LabelledPoint>& points = pointLabels_[i];
    points.clear();
    for (qsizetype k = 0; k < std::min({x.size(), y.size(), labels.size()}); ++k) points.push_back({x[k], y[k], labels[k]});
}

const PlotPanel::LabelledPoint* PlotPanel::labelledPointNear(int g, QPointF pixel) const
{
    if (g >= pointLabels_.size() || g >= plot_->graphCount()) return nullptr;
    // Within the marker's reach (a scatter point is drawn about 6 px wide), in pixels so that both
    // axes and log scales count alike.
    constexpr double reach = 8.0;
    const QCPGraph* graph = plot_->graph(g);
    const LabelledPoint* best = nullptr;
    double bestDistance = reach;
    for (const LabelledPoint& p : pointLabels_[g]) {
        const double dx = graph->keyAxis()->coordToPixel(p.key) - pixel.x(), dy = graph->valueAxis()->coordToPixel(p.value) - pixel.y();
        const double d = std::hypot(dx, dy);
        if (d <= bestDistance) {
            bestDistance = d;
            best = &p;
        }
    }
    return best;
}

void PlotPanel::setRightAxisTitle(const QString& t)
{
    plot_->yAxis2->setLabel(t);
    plot_->yAxis2->setVisible(true);
}

void PlotPanel::clearAll()
{
    plot_->clearPlottables();
    pointLabels_.clear();
    // Empty, it shows no ranges of what it showed before (the arm's path points on the PKM's plots).
    for (QCPAxis* axis : plot_->axisRect()->axes()) axis->setRange(axis->scaleType() == QCPAxis::stLogarithmic ? QCPRange(0.1, 10.0) : QCPRange(0.0, 1.0));
    for (int i = plot_->itemCount() - 1; i >= 0; --i)
        if (plot_->item(i) != crossX_ && plot_->item(i) != crossY_) plot_->removeItem(i);
    setNote(QString());
    setLegendOutside(false);
    plot_->legend->setVisible(false);
    readout_->setText(tr("move the cursor over the plot for a read-out; drag to pan, wheel to zoom"));
}

void PlotPanel::setHint(const QString& hint)
{
    for (int i = plot_->itemCount() - 1; i >= 0; --i)
        if (plot_->item(i)->objectName() == "hint") plot_->removeItem(i);
    if (hint.isEmpty()) return;
    auto* text = new QCPItemText(plot_);
    text->setObjectName("hint");
    text->position->setType(QCPItemPosition::ptAxisRectRatio);
    text->position->setCoords(0.5, 0.5);
    text->setText(hint);
    text->setColor(QColor(120, 120, 120));
    text->setFont(QFont("DejaVu Sans", 10));
    text->setSelectable(false);
}

QString PlotPanel::hint() const
{
    for (int i = 0; i < plot_->itemCount(); ++i)
        if (plot_->item(i)->objectName() == "hint")
            if (auto* text = qobject_cast<QCPItemText*>(plot_->item(i))) return text->text();
    return {};
}

void PlotPanel::refresh()
{
    plot_->rescaleAxes();
    // A margin of 5 % of each range beyond the data, so that a limit at the data's edge and the
    // points at its ends are drawn whole rather than on the frame.
    for (QCPAxis* axis : plot_->axisRect()->axes()) {
        if (!axis->visible() && axis != plot_->xAxis2 && axis != plot_->yAxis2) continue;
        const QCPRange r = axis->range();
        if (axis->scaleType() == QCPAxis::stLogarithmic) {
            if (r.lower > 0 && r.upper > r.lower) axis->setRange(r.lower / 1.5, r.upper * 1.5);
        } else if (r.size() > 0) {
            axis->setRange(r.lower - 0.05 * r.size(), r.upper + 0.05 * r.size());
        }
    }
    // The legend lists what is drawn: a series without data (Compare's AL before the AL ran, the
    // other solvers after one plan) has no entry.
    // (Only the entries taken off here come back: a plot keeps its own off the legend, the second
    // of a pair of limit lines.)
    for (int g = 0; g < plot_->graphCount(); ++g) {
        QCPGraph* graph = plot_->graph(g);
        if (graph->data()->isEmpty() && graph->removeFromLegend()) graph->setProperty("offLegendWhileEmpty", true);
        else if (!graph->data()->isEmpty() && graph->property("offLegendWhileEmpty").toBool() && graph->addToLegend())
            graph->setProperty("offLegendWhileEmpty", false);
    }
    int named = 0;
    for (int i = 0; i < plot_->legend->itemCount(); ++i) named += plot_->legend->item(i) != nullptr;
    plot_->legend->setVisible(named > 0);  // no empty box over an empty plot
    if (named > 0) placeLegend();
    replot();
}

void PlotPanel::placeLegend()
{
    // The corner of the axis rect where the legend covers no data (the lines sampled along their
    // length, in pixels of the last layout, so log axes count as drawn); when every corner would
    // cover some, the legend goes beside the axes, in a column of its own, off the data (the plot
    // docks are wide and low: a column costs less than a row).
    const QRect area = plot_->axisRect()->rect();
    // The legend's size from its entries now (its rect is the last layout's, maybe of no entries).
    const QSizeF legend = plot_->legend->minimumOuterSizeHint();
    if (area.width() < 20 || area.height() < 20 || legend.isEmpty()) return;
    const double lw = std::min(1.0, (legend.width() + 12.0) / area.width()), lh = std::min(1.0, (legend.height() + 12.0) / area.height());
    const Qt::Alignment corners[] = {Qt::AlignTop | Qt::AlignRight, Qt::AlignTop | Qt::AlignLeft, Qt::AlignBottom | Qt::AlignRight,
                                     Qt::AlignBottom | Qt::AlignLeft};
    int covered[4] = {0, 0, 0, 0};
    auto count = [&](double fx, double fy) {
        const bool right = fx >= 1.0 - lw && fx <= 1.0, left = fx <= lw && fx >= 0.0, top = fy >= 1.0 - lh && fy <= 1.0,
                   bottom = fy <= lh && fy >= 0.0;
        covered[0] += right && top;
        covered[1] += left && top;
        covered[2] += right && bottom;
        covered[3] += left && bottom;
    };
    for (int g = 0; g < plot_->graphCount(); ++g) {
        const QCPGraph* graph = plot_->graph(g);
        if (!graph->visible() || graph->dataCount() == 0) continue;
        const QCPAxis *keyAxis = graph->keyAxis(), *valueAxis = graph->valueAxis();
        const bool line = graph->lineStyle() != QCPGraph::lsNone;
        const int n = graph->dataCount(), stride = std::max(1, n / 4000);  // a sample of long series is enough
        double px = qQNaN(), py = qQNaN();
        for (int k = 0; k < n; k += stride) {
            const auto d = graph->data()->at(k);
            if (!std::isfinite(d->key) || !std::isfinite(d->value)) {
                px = qQNaN();
                continue;
            }
            const double fx = (keyAxis->coordToPixel(d->key) - area.left()) / area.width();
            const double fy = (area.bottom() - valueAxis->coordToPixel(d->value)) / area.height();
            if (!std::isfinite(fx) || !std::isfinite(fy)) {
                px = qQNaN();
                continue;
            }
            if (line && std::isfinite(px)) {
                // Along the segment from the point before, every 1/200 of the axes.
                const int steps = std::min(400, static_cast<int>(std::ceil(200.0 * std::max(std::abs(fx - px), std::abs(fy - py)))));
                for (int t = 1; t < steps; ++t) count(px + (fx - px) * t / steps, py + (fy - py) * t / steps);
            }
            count(fx, fy);
            px = fx;
            py = fy;
        }
    }
    const int best = static_cast<int>(std::min_element(covered, covered + 4) - covered);
    setLegendOutside(covered[best] > 0 && plot_->legend->itemCount() > 0);
    if (!legendOutside_) plot_->axisRect()->insetLayout()->setInsetAlignment(0, corners[best]);
}

void PlotPanel::setLegendOutside(bool outside)
{
    if (outside == legendOutside_) return;
    legendOutside_ = outside;
    QCPLayoutGrid* layout = plot_->plotLayout();
    if (outside) {
        // Column 1 of the axes' row, at its top: the entries one under the other.
        plot_->axisRect()->insetLayout()->take(plot_->legend);
        auto* column = new QCPLayoutGrid;
        column->setObjectName("legendColumn");
        layout->addElement(1, 1, column);
        column->addElement(0, 0, plot_->legend);
        column->addElement(1, 0, new QCPLayoutElement(plot_));  // takes the rest of the height
        column->setRowStretchFactor(0, 0.001);
        column->setMargins(QMargins(0, 0, 8, 0));  // the box's right edge inside the plot (at 0 it lay on the last pixel column and was cut in exports)
        layout->setColumnStretchFactor(1, 0.001);
        plot_->legend->setMargins(QMargins(4, 2, 4, 2));
    } else {
        QCPLayoutElement* column = layout->elementCount() > 0 && layout->hasElement(1, 1) ? layout->element(1, 1) : nullptr;
        if (auto* grid = qobject_cast<QCPLayoutGrid*>(column)) grid->take(plot_->legend);
        if (column) layout->remove(column);
        layout->simplify();
        plot_->legend->setMargins(QMargins(7, 5, 7, 4));
        plot_->axisRect()->insetLayout()->addElement(plot_->legend, Qt::AlignTop | Qt::AlignRight);
    }
}

bool PlotPanel::legendOutside() const { return legendOutside_; }

void PlotPanel::replot()
{
    // A tab behind another is not hidden but moved out of the window: nothing of it is visible.
    if (!plot_->isVisible() || plot_->visibleRegion().isEmpty()) {
        // Drawn at its next paint (eventFilter). One is asked for here: a plot whose region was
        // empty only for the moment (its dock being laid out again as an edit's message showed)
        // would otherwise keep its old title until something else repainted it.
        staleWhileHidden_ = true;
        plot_->update();
        return;
    }
    plot_->replot(QCustomPlot::rpQueuedReplot);
}

bool PlotPanel::hasData() const
{
    for (int i = 0; i < plot_->plottableCount(); ++i)
        if (!plot_->plottable(i)->interface1D() || plot_->plottable(i)->interface1D()->dataCount() > 0) return true;
    return false;
}

int PlotPanel::pointCount(int i) const { return i < plot_->graphCount() ? plot_->graph(i)->dataCount() : 0; }
double PlotPanel::value(int i, int k) const { return plot_->graph(i)->data()->at(k)->value; }
double PlotPanel::key(int i, int k) const { return plot_->graph(i)->data()->at(k)->key; }

bool PlotPanel::exportPng(const QString& file, int width, int height)
{
    fitTitle(width > 0 ? width : plot_->width());  // for the picture's width, then the window's again
    const bool ok = plot_->savePng(file, width, height);
    fitTitle(plot_->width());
    return ok;
}

bool PlotPanel::exportPdf(const QString& file, int width, int height)
{
    fitTitle(width > 0 ? width : plot_->width());
    const bool ok = plot_->savePdf(file, width, height);
    fitTitle(plot_->width());
    return ok;
}

QString PlotPanel::note() const { return note_; }
QString PlotPanel::drawnTitle() const { return titleElement_->text(); }

void PlotPanel::setShownTitle(const QString& shown)
{
    if (shown == shownTitle_) return;
    shownTitle_ = shown;
    setNote(note_);
    replot();
}

void PlotPanel::setNote(const QString& note)
{
    // In the title, off the data: "Torques -- stale: the set-up changed since this plan".
    note_ = note;
    fitTitle(plot_->width());
    titleElement_->setTextColor(note.isEmpty() ? QColor(Qt::black) : QColor(160, 70, 0));
}

void PlotPanel::fitTitle(int width)
{
    // One line while title and note fit the plot's width; else the note on a line of its own, cut
    // with "..." to the width, whole in the plot's tooltip (a study's reasons are long: the centred
    // line lost its start and its end, the title and the count with them).
    const QString oneLine = note_.isEmpty() ? shownTitle_ : shownTitle_ + QStringLiteral("  \u2014  ") + note_;
    const QFontMetrics metrics(titleElement_->font());
    const int room = std::max(120, width - 16);
    const bool fits = metrics.horizontalAdvance(oneLine) <= room;
    titleElement_->setText(fits ? oneLine : shownTitle_ + QStringLiteral("\n") + metrics.elidedText(note_, Qt::ElideRight, room));
    plot_->setToolTip(fits ? QString() : note_);
}

}  // namespace variplan::widgets
