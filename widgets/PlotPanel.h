#pragma once
// One plot of the workbench (QCustomPlot): a title, axis titles with units, zoom and pan with the
// mouse, a cross-hair read-out of the cursor's coordinates, queued replots (many updates in one
// event-loop turn cost one replot) and export to PNG and PDF.

#include <QStringList>
#include <QVector>
#include <QWidget>

class QCustomPlot;
class QCPGraph;
class QCPTextElement;
class QCPItemStraightLine;
class QLabel;

namespace variplan::widgets {

class PlotPanel : public QWidget {
    Q_OBJECT
public:
    PlotPanel(const QString& title, const QString& xTitle, const QString& yTitle, QWidget* parent = nullptr);

    QCustomPlot* plot() const { return plot_; }
    /// The panel's name (its key: "Torques"), fixed.
    QString title() const { return title_; }
    /// What its title and tab read, the name unless set ("Slider forces": the robot's forces are no torques).
    QString shownTitle() const { return shownTitle_; }
    /// The title as drawn: the shown title and the note, on two lines and cut where they do not fit.
    QString drawnTitle() const;
    void setShownTitle(const QString& shown);
    /// Graph i (created on first use) with a legend name and colour; onRightAxis uses the second y axis.
    QCPGraph* graph(int i, const QString& name, const QColor& colour, bool onRightAxis = false, bool scatter = false);
    void setData(int i, const QVector<double>& x, const QVector<double>& y);
    /// Names the points of graph i (labels[k] for (x[k], y[k]) as given to setData: "ι = 0.5"): the
    /// read-out names the point within a few pixels of the cursor. clearAll() and setData drop them.
    void setPointLabels(int i, const QVector<double>& x, const QVector<double>& y, const QStringList& labels);
    void setRightAxisTitle(const QString& title);
    /// Drops every graph and plottable (a new run begins).
    void clearAll();
    /// Rescales the axes to the data (with a 5 % margin), puts the legend in a corner where it
    /// covers no data (or, when every corner has some, in a column beside the axes), and replots
    /// once at the next event-loop turn.
    void refresh();
    /// The legend off the data as refresh() places it, the axes' ranges kept (a plot that sets its own).
    void placeLegendOffData() { placeLegend(); }
    /// True while the legend is in its column beside the axes.
    bool legendOutside() const;
    /// Replots once at the next event-loop turn if the panel is on screen; a hidden one (a tab
    /// behind another, a closed dock) is drawn when it is shown. During a live run only the
    /// visible plot costs the GUI thread, and so the workers a core (measured: docs/design.md "The window's live runs").
    void replot();
    /// Number of points of graph i (0 when it does not exist): what a test compares with the core.
    int pointCount(int i) const;
    /// Whether any series holds data (an empty plot shows its hint only).
    bool hasData() const;
    double value(int i, int k) const;
    double key(int i, int k) const;
    bool exportPng(const QString& file, int width = 900, int height = 600);
    bool exportPdf(const QString& file, int width = 900, int height = 600);
    /// Shows a note in the plot's title (e.g. "partial: cancelled", "stale: ..."), empty to hide;
    /// clearAll() clears it.
    void setNote(const QString& note);
    /// The note shown (what a user reads in the title), empty when none.
    QString note() const;
    /// A grey line in the middle of an empty plot saying how to fill it ("Plan (F6) to see ...");
    /// clearAll() removes it.
    void setHint(const QString& hint);
    QString hint() const;
    /// Moves the cross-hair to a pixel position of the plot and updates the read-out (what a mouse
    /// move over the plot does): the cursor's coordinates, then every named series' value at the
    /// point nearest the cursor's key. Returns the read-out text.
    QString crossHairAt(QPointF pixel);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void placeLegend();
    /// The title and the note for a plot `width` pixels wide (PlotPanel.cpp says how).
    void fitTitle(int width);
    void setLegendOutside(bool outside);
    struct LabelledPoint {
        double key, value;
        QString label;
    };
    /// The labelled point of graph g nearest the pixel, when within a few pixels of it.
    const LabelledPoint* labelledPointNear(int g, QPointF pixel) const;
    QVector<QVector<LabelledPoint>> pointLabels_;  ///< per graph
    bool legendOutside_ = false;
    QString title_;
    QString shownTitle_;
    QString note_;
    QCPTextElement* titleElement_ = nullptr;
    QCustomPlot* plot_;
    QLabel* readout_;
    QCPItemStraightLine* crossX_;  ///< the cross-hair: kept across clearAll()
    QCPItemStraightLine* crossY_;
    bool staleWhileHidden_ = false;  ///< a replot was asked for while hidden
    /// The plot was resized, zoomed or dragged since the legend was placed: placed again after the
    /// next layout (a corner free at one size covered the curves at a smaller one).
    bool legendPlacementDue_ = false;
};

}  // namespace variplan::widgets
