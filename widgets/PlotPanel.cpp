#include "PlotPanel.h"

#include <QLabel>
#include <algorithm>
#include <cmath>
#include <QVBoxLayout>
#include <qcustomplot.h>

namespace variplan::widgets {

PlotPanel::PlotPanel(const QString& title, const QString& xTitle, const QString& yTitle, QWidget* parent)
    : QWidget(parent), title_(title), plot_(new QCustomPlot(this)), readout_(new QLabel(this)),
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
    plot_->plotLayout()->insertRow(0);
    plot_->plotLayout()->addElement(0, 0, new QCPTextElement(plot_, title, QFont("DejaVu Sans", 10, QFont::Bold)));
    plot_->xAxis->setLabel(xTitle);
    plot_->yAxis->setLabel(yTitle);
    plot_->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    plot_->legend->setVisible(true);
    plot_->legend->setFont(QFont("DejaVu Sans", 8));
    plot_->legend->setBrush(QColor(255, 255, 255, 210));
    plot_->setMinimumSize(320, 220);
    connect(plot_, &QCustomPlot::mouseMove, this, [this](QMouseEvent* e) { crossHairAt(e->position()); });
    // Any replot (QCustomPlot's own on a resize too) brings the buffers up to date.
    connect(plot_, &QCustomPlot::beforeReplot, this, [this] { staleWhileHidden_ = false; });
}

QString PlotPanel::crossHairAt(QPointF pixel)
{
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
        auto it = graph->data()->findBegin(x, true);  // at or just below x
        auto next = it + 1;
        if (next != graph->data()->constEnd() && std::abs(next->key - x) < std::abs(it->key - x)) it = next;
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
    if (i < plot_->graphCount()) plot_->graph(i)->setData(x, y, true);
}

void PlotPanel::setRightAxisTitle(const QString& t)
{
    plot_->yAxis2->setLabel(t);
    plot_->yAxis2->setVisible(true);
}

void PlotPanel::clearAll()
{
    plot_->clearPlottables();
    for (int i = plot_->itemCount() - 1; i >= 0; --i)
        if (plot_->item(i) != crossX_ && plot_->item(i) != crossY_) plot_->removeItem(i);
}

void PlotPanel::refresh()
{
    plot_->rescaleAxes();
    placeLegend();
    replot();
}

void PlotPanel::placeLegend()
{
    // The corner of the axis rect where the legend covers no data (the lines sampled along their
    // length, in the axes' own fractions); when every corner would cover some, the legend goes
    // above the axes, in a row of its own, off the data.
    const QRect area = plot_->axisRect()->rect();
    QSizeF legend = legendOutside_ ? plot_->legend->minimumOuterSizeHint() : plot_->legend->outerRect().size();
    if (legend.isEmpty()) legend = plot_->legend->minimumOuterSizeHint();
    if (area.width() < 20 || area.height() < 20 || legend.isEmpty()) return;
    if (legendOutside_) legend.setHeight(legend.height() * plot_->legend->itemCount());  // its size as a column in a corner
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
        const QCPRange xr = graph->keyAxis()->range(), yr = graph->valueAxis()->range();
        if (xr.size() <= 0 || yr.size() <= 0) continue;
        const bool line = graph->lineStyle() != QCPGraph::lsNone;
        const int n = graph->dataCount(), stride = std::max(1, n / 4000);  // a sample of long series is enough
        double px = qQNaN(), py = qQNaN();
        for (int k = 0; k < n; k += stride) {
            const auto d = graph->data()->at(k);
            if (!std::isfinite(d->key) || !std::isfinite(d->value)) {
                px = qQNaN();
                continue;
            }
            const double fx = (d->key - xr.lower) / xr.size(), fy = (d->value - yr.lower) / yr.size();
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
    if (!legendOutside_) {
        plot_->axisRect()->insetLayout()->setInsetAlignment(0, corners[best]);
        return;
    }
    wrapLegend(area.width());
}

void PlotPanel::wrapLegend(int width)
{
    if (!legendOutside_) return;
    // As many entries side by side as the width holds.
    int widest = 1;
    for (int i = 0; i < plot_->legend->itemCount(); ++i)
        if (const QCPAbstractLegendItem* item = plot_->legend->item(i)) widest = std::max(widest, item->minimumOuterSizeHint().width());
    const int columns = std::max(1, width / (widest + plot_->legend->columnSpacing()));
    if (columns != plot_->legend->wrap()) {
        plot_->legend->setWrap(columns);
        plot_->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);  // (rearranges the entries by the wrap)
    }
}

void PlotPanel::setLegendOutside(bool outside)
{
    if (outside == legendOutside_) return;
    legendOutside_ = outside;
    QCPLayoutGrid* layout = plot_->plotLayout();
    if (outside) {
        // Row 1, between the title and the axes: the entries side by side, wrapped.
        plot_->axisRect()->insetLayout()->take(plot_->legend);
        layout->insertRow(1);
        layout->addElement(1, 0, plot_->legend);
        layout->setRowStretchFactor(1, 0.001);
        plot_->legend->setMargins(QMargins(4, 0, 4, 0));
        plot_->legend->setBorderPen(Qt::NoPen);  // a row of its own needs no frame
    } else {
        layout->take(plot_->legend);
        layout->simplify();
        plot_->legend->setWrap(0);
        plot_->legend->setFillOrder(QCPLayoutGrid::foRowsFirst);
        plot_->legend->setMargins(QMargins(7, 5, 7, 4));
        plot_->legend->setBorderPen(QPen(Qt::black));
        plot_->axisRect()->insetLayout()->addElement(plot_->legend, Qt::AlignTop | Qt::AlignRight);
    }
}

bool PlotPanel::legendOutside() const { return legendOutside_; }

void PlotPanel::replot()
{
    // A tab behind another is not hidden but moved out of the window: nothing of it is visible.
    if (!plot_->isVisible() || plot_->visibleRegion().isEmpty()) {
        staleWhileHidden_ = true;
        return;
    }
    plot_->replot(QCustomPlot::rpQueuedReplot);
}

int PlotPanel::pointCount(int i) const { return i < plot_->graphCount() ? plot_->graph(i)->dataCount() : 0; }
double PlotPanel::value(int i, int k) const { return plot_->graph(i)->data()->at(k)->value; }
double PlotPanel::key(int i, int k) const { return plot_->graph(i)->data()->at(k)->key; }

bool PlotPanel::exportPng(const QString& file, int width, int height)
{
    wrapLegend(width - 100);  // the axes' width in the picture, about (its margins hold the tick labels)
    const bool ok = plot_->savePng(file, width, height);
    wrapLegend(plot_->axisRect()->rect().width());
    return ok;
}

bool PlotPanel::exportPdf(const QString& file, int width, int height)
{
    wrapLegend(width - 100);
    const bool ok = plot_->savePdf(file, width, height);
    wrapLegend(plot_->axisRect()->rect().width());
    return ok;
}

QString PlotPanel::note() const
{
    for (int i = 0; i < plot_->itemCount(); ++i)
        if (plot_->item(i)->objectName() == "note")
            if (auto* text = qobject_cast<QCPItemText*>(plot_->item(i))) return text->text();
    return {};
}

void PlotPanel::setNote(const QString& note)
{
    for (int i = plot_->itemCount() - 1; i >= 0; --i)
        if (plot_->item(i)->objectName() == "note") plot_->removeItem(i);
    if (note.isEmpty()) return;
    auto* text = new QCPItemText(plot_);
    text->setObjectName("note");
    text->position->setType(QCPItemPosition::ptAxisRectRatio);
    text->position->setCoords(0.5, 0.08);
    text->setText(note);
    text->setColor(QColor(160, 70, 0));
    text->setFont(QFont("DejaVu Sans", 9, QFont::Bold));
}

}  // namespace variplan::widgets
