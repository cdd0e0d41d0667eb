#include "PlotPanel.h"

#include <QLabel>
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
    QString text = QStringLiteral("%1 = %2,  %3 = %4").arg(plot_->xAxis->label()).arg(x, 0, 'g', 6).arg(plot_->yAxis->label()).arg(y, 0, 'g', 6);
    // The first graph's value at the nearest key at or after the cursor, to read a value off exactly.
    if (plot_->graphCount() > 0 && !plot_->graph(0)->data()->isEmpty()) {
        auto it = plot_->graph(0)->data()->findBegin(x, true);
        if (it != plot_->graph(0)->data()->constEnd())
            text += QStringLiteral("   [%1 at %2: %3]").arg(plot_->graph(0)->name()).arg(it->key, 0, 'g', 6).arg(it->value, 0, 'g', 6);
    }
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
    replot();
}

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

bool PlotPanel::exportPng(const QString& file, int width, int height) { return plot_->savePng(file, width, height); }
bool PlotPanel::exportPdf(const QString& file, int width, int height) { return plot_->savePdf(file, width, height); }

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
