#pragma once
// The hexapod's poses as a table: the start, the target and each passage pose, one row each, with
// x, y, z in mm and roll, pitch, yaw in degrees (the planner's roll-pitch-yaw, R = Rz Ry Rx), and for
// passages the position and angle tolerances. As with the other tables the model only asks
// (poseEdited); the document applies the edit as an undoable command and hands the poses back.
// Cells the core's validation names ("start", "passages[1].tolerances") are shown red.

#include "planning/TimeEnergyProblem.h"

#include <QAbstractTableModel>
#include <QMap>
#include <vector>

namespace variplan::widgets {

class PoseTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { X, Y, Z, Roll, Pitch, Yaw, PositionTolerance, AngleTolerance, ColumnCount };
    explicit PoseTableModel(QObject* parent = nullptr);

    void setPoses(const Eigen::VectorXd& start, const Eigen::VectorXd& target, const std::vector<PassagePoint>& passages);
    /// Keys relative to the planning settings ("start", "passages[0].position"; "target[2]": that
    /// coordinate's cell alone) -> message.
    void setIssues(const QMap<QString, QString>& issues);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;

    /// Row 0 the start, 1 the target, 2 + j passage j.
    static constexpr int kFirstPassageRow = 2;

signals:
    /// SI value of the edited cell: m for x, y, z and the position tolerance, rad for the angles.
    void poseEdited(int row, int column, double si);
    /// Text that is no number typed into a cell: the cell keeps its value, and this says so
    /// ("target, x [mm]: 'abc' is not a number; it stays 150"; the cell reverted without a word).
    void refused(const QString& message);

private:
    QString issueKey(int row, int column) const;
    /// The issue shown at a cell: its coordinate's ("target[2]"), else its field's ("target").
    QString issueAt(int row, int column) const;
    double value(int row, int column) const;
    Eigen::VectorXd start_, target_;
    std::vector<PassagePoint> passages_;
    QMap<QString, QString> issues_;
};

}  // namespace variplan::widgets
