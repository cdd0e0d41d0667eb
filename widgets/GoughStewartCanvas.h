#pragma once
// The Gough-Stewart platform's canvas: four views of the machine drawn with QPainter (no 3-D
// dependency) -- top (x-y), front (x-z), side (y-z) orthographic projections and a perspective-free
// oblique view the user turns by dragging -- with the base and platform hexagons, the six legs
// coloured by how much of their stroke they use (or by their force, once a plan exists), the
// platform's frame, the start, target and passage poses, and the planned path of the platform.

#include "model/GoughStewart.h"

#include <QColor>
#include <QStringList>
#include <QWidget>
#include <optional>
#include <vector>

namespace variplan::widgets {

class GoughStewartCanvas : public QWidget {
    Q_OBJECT
public:
    enum class View { Top, Front, Side, Oblique };
    /// The planned path's colour: a hue neither leg colour map (force, stroke use) takes.
    static inline const QColor kPlannedPathColour{190, 40, 190};
    explicit GoughStewartCanvas(QWidget* parent = nullptr);

    void setHexapod(const GoughStewart& hexapod);
    /// Start, target and passage poses (x, y, z, roll, pitch, yaw).
    void setPoses(const Vector6d& start, const Vector6d& target, const std::vector<Vector6d>& passages);
    /// The plan's poses, one per sample (empty: none).
    void setPlannedPath(const std::vector<Vector6d>& samples);
    /// Pose at which the machine is drawn (empty: at the start), with the leg forces there when known.
    void setPose(const std::optional<Vector6d>& pose, const std::optional<Vector6d>& legForces = std::nullopt);
    void setStale(bool stale);
    bool isStale() const { return stale_; }  ///< it says "Plan is stale"
    /// The machine as set is refused (`issue`: the validation's first message about it; empty: it is
    /// not): the last valid machine is still drawn, and the legend says so first.
    void setRefusedMachine(const QString& issue);
    QString refusedMachine() const { return refusedMachine_; }
    /// The oblique view's azimuth and elevation (rad); dragging in that view turns it.
    void setViewAngles(double azimuth, double elevation);

    Vector6d pose() const { return pose_.value_or(start_); }
    /// Where a point of the base frame is drawn in a view (widget coordinates): for tests and hit tests.
    QPointF project(View view, const Eigen::Vector3d& point) const;
    QRectF viewRect(View view) const;
    /// The colour each leg is drawn in (stroke use, or force when a plan is shown).
    QColor legColour(int leg) const;
    double azimuth() const { return azimuth_; }
    bool showsForces() const { return forces_.has_value(); }
    /// The legend below the views as drawn at the canvas's width: what the leg colours mean, the
    /// singularity measures at the drawn pose, why it leaves the workspace, the plan's state; as many
    /// lines as the width needs (one line cut the stale note and the measures at narrow widths).
    QStringList legendLines() const;

protected:
    bool event(QEvent* event) override;
    void paintEvent(QPaintEvent*) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;

private:
    /// 2-D coordinates of a point in a view before scaling (m).
    QPointF flat(View view, const Eigen::Vector3d& p) const;
    void drawView(QPainter& painter, View view) const;
    /// The legend's parts, each kept whole on one line where the width allows.
    QStringList legendParts() const;
    /// The band below the views, for the legend's lines at the last paint (the views are laid out
    /// above it; a hit test reads what is on screen).
    double legendHeight() const;
    int legendLineCount_ = 1;

    GoughStewart hexapod_ = GoughStewart::seed001();
    Vector6d start_ = Vector6d::Zero(), target_ = Vector6d::Zero();
    std::vector<Vector6d> passages_, planned_;
    QString refusedMachine_;
    std::optional<Vector6d> pose_, forces_;
    bool stale_ = false;
    double azimuth_ = -0.6, elevation_ = 0.45;
    QPoint dragFrom_;
    bool turning_ = false;
};

}  // namespace variplan::widgets
