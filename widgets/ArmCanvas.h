#pragma once
// The serial arm's canvas: the reference path drawn in one pass (every point coloured by the
// worker that solved it, by its error, or red when unreachable), the arm over it at a chosen
// point, the workspace annulus, the waypoints of a drawn path and the passage points. Editing:
// click to add waypoints, drag to move one, Delete to remove the selected one, free-hand drawing,
// dragging passage points along the path. The canvas only reports edits; the document owns them.

#include "CanvasView.h"

#include <QColor>
#include <QImage>
#include <QPolygonF>
#include <QString>
#include <QVector>
#include <utility>
#include <vector>

namespace variplan::widgets {

class ArmCanvas : public CanvasView {
    Q_OBJECT
public:
    enum class Tool { Select, AddWaypoints, FreeHand };
    explicit ArmCanvas(QWidget* parent = nullptr);

    void setTool(Tool tool);
    Tool tool() const { return tool_; }
    void setPath(const QVector<QPointF>& points, bool closed);
    /// Editable vertices of a drawn path (empty for the built-in shapes).
    void setWaypoints(const QVector<QPointF>& waypoints);
    const QVector<QPointF>& waypoints() const { return waypoints_; }
    void setPointColours(const QVector<QRgb>& colours);  ///< one per path point (0 = not solved yet)
    /// The same colours for in-place edits (a live run recolours one batch per tick: handing a
    /// whole copy over would copy the path every tick). After editing, call pointsRecoloured()
    /// with the indices changed, or refreshPointColours() when many changed.
    QVector<QRgb>& pointColours() { return colours_; }
    /// Draws the points indices[begin, end) in their current colours (cost: those points).
    void pointsRecoloured(const std::vector<int>& indices, std::size_t begin, std::size_t end);
    void refreshPointColours();
    /// Every point uncoloured (a new run), at the cost of clearing an image.
    void clearPointColours();
    /// What the points' colours mean, drawn in the canvas's lower left corner (empty: no key).
    struct ColourKeyEntry {
        QRgb colour;
        QString label;
    };
    void setColourKey(const QString& title, const QVector<ColourKeyEntry>& entries);
    const QString& colourKeyTitle() const { return keyTitle_; }
    const QVector<ColourKeyEntry>& colourKey() const { return key_; }
    void setPassages(const QVector<int>& pathIndices);
    /// Base, joints and end effector of the arm to draw (empty: none).
    void setRobot(const QVector<QPointF>& jointPositions);
    void setWorkspace(double innerRadius, double reach);
    /// The planned end-effector trajectory (samples), drawn over the path.
    void setPlannedPath(const QVector<QPointF>& samples);
    void setStale(bool stale);
    bool isStale() const { return stale_; }  ///< it says "Plan is stale"
    /// Shows the workspace annulus and the path whole.
    void fitAll() override;
    int selectedWaypoint() const { return selected_; }
    const QVector<QPointF>& pathPoints() const { return path_; }
    const QVector<QPointF>& robot() const { return robot_; }
    const QVector<QPointF>& plannedPath() const { return planned_; }

signals:
    /// The waypoints after an edit; `dragging` while a drag goes on, false at its end and for clicks.
    void waypointsEdited(const QVector<QPointF>& waypoints, bool dragging);
    void freeHandDrawn(const QVector<QPointF>& stroke);
    void passagesEdited(const QVector<int>& pathIndices, bool dragging);
    /// The user clicked near path point `index` (the robot is drawn there).
    void pathPointPicked(int index);

protected:
    void paintEvent(QPaintEvent*) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void resizeEvent(QResizeEvent*) override { fitAll(); }
    void viewChanged() override
    {
        screenPath_.clear();
        backgroundValid_ = dotsValid_ = false;
    }

private:
    int waypointAt(QPointF screen) const;
    int passageAt(QPointF screen) const;
    int nearestPathPoint(QPointF world) const;
    void ensureScreenPath();
    /// Fits again when the path or the arm leaves the view (a new shape, a longer link, a pose far
    /// off), unless the user chose the view or the mouse is moving something (the view would slide
    /// under the cursor; the edit's end brings the view along).
    void keepInView();
    /// The grid, the workspace annulus and the path's polyline into background_; the coloured
    /// points into dots_.
    void rebuildBackgroundLayer();
    void rebuildDotLayer();
    void paintColourKey(QPainter& p) const;
    /// One point's square, into dots_.
    void drawDot(QPointF screen, QRgb colour);

    Tool tool_ = Tool::Select;
    QVector<QPointF> path_, waypoints_, robot_, planned_, stroke_;
    QVector<QRgb> colours_;
    /// The path in screen coordinates, kept while the view and the path stay (a live run repaints
    /// every 30 ms with only the colours changed).
    QPolygonF screenPath_;
    /// Everything below the points (opaque), and the points (transparent elsewhere), at the
    /// current view and size, apart: a new run clears the points without drawing the path again.
    QImage background_, dots_;
    bool backgroundValid_ = false, dotsValid_ = false;
    QVector<int> passages_;
    QString keyTitle_;
    QVector<ColourKeyEntry> key_;
    bool closed_ = false, stale_ = false;
    double inner_ = 0.0, reach_ = 0.0;
    int selected_ = -1, dragging_ = -1, draggingPassage_ = -1;
    bool drawing_ = false;
};

}  // namespace variplan::widgets
