#pragma once
// A metric view (metres, y up) with zoom on the wheel and pan by a right- or middle-button drag:
// the coordinate transform every drawing of the workbench shares. Subclasses paint in world
// coordinates through toScreen()/toWorld().

#include <QPointF>
#include <QRectF>
#include <QWidget>

namespace variplan::widgets {

class CanvasView : public QWidget {
    Q_OBJECT
public:
    explicit CanvasView(QWidget* parent = nullptr);

    QPointF toScreen(QPointF world) const;
    QPointF toWorld(QPointF screen) const;
    /// toWorld rounded to the view's resolution (the power of ten at or below one pixel: 1 mm at
    /// 400 px/m, 0.1 mm zoomed in), so a point placed with the mouse reads "512.8 mm", not
    /// "512.7728296 mm": the mouse cannot place it any closer than that.
    QPointF toWorldSnapped(QPointF screen) const;
    double pixelsPerMetre() const { return scale_; }
    /// Shows `world` whole, centred, with a margin.
    void fitTo(const QRectF& world);
    QSize sizeHint() const override { return {800, 600}; }
    /// Shows the robot's whole set-up (View > Fit canvas); each canvas says what that is.
    virtual void fitAll() {}
    /// Where the view looks and how close: kept across an animation export, which draws the
    /// canvas fitted at the video's size and then gives the user's view back.
    struct View {
        QPointF centre;
        double scale = 0.0;
        bool chosenByUser = false;
    };
    View view() const { return {centre_, scale_, viewChosenByUser_}; }
    void setView(const View& v);
    /// True once the user zoomed or panned since the last fit: a canvas that follows what it
    /// draws (fits again when it leaves the view) leaves a view the user chose alone.
    bool viewChosenByUser() const { return viewChosenByUser_; }
    /// The world rectangle on screen.
    QRectF visibleWorld() const;

signals:
    /// The mouse is over world point `world` (m): the window's cursor read-out.
    void cursorAt(QPointF world);
    /// The mouse left the canvas: the read-out has no point to show.
    void cursorLeft();

protected:
    bool event(QEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    /// Returns true when the event started or continued a pan (subclasses ignore it then).
    bool panPress(QMouseEvent* event);
    bool panMove(QMouseEvent* event);
    bool panRelease(QMouseEvent* event);
    /// Called whenever the world-to-screen transform changes (zoom, pan, fit): drop screen caches.
    virtual void viewChanged() {}
    /// Light metric grid with 0.1 m / 1 m lines and a scale label.
    void paintGrid(class QPainter& painter) const;

private:
    QPointF centre_{0.0, 0.0};  ///< world point at the widget's centre
    double scale_ = 400.0;      ///< pixels per metre
    bool panning_ = false;
    bool viewChosenByUser_ = false;
    QPointF panLast_;
};

}  // namespace variplan::widgets
