#pragma once
// The serial arm's links as a table (one row per link): length and centre of mass in mm, mass in
// kg, inertia in kg m^2, joint limits and initial configuration in degrees. Edits are not applied
// here: the model asks (linkEdited) and the document applies them as undoable commands, then
// hands the links back with setLinks. Cells the core's validation names are shown red.

#include "model/SerialArm.h"

#include <QAbstractTableModel>
#include <QMap>

namespace variplan::widgets {

class LinkTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Length, Mass, Com, Inertia, JointMin, JointMax, Initial, ColumnCount };
    explicit LinkTableModel(QObject* parent = nullptr);

    void setArm(const SerialArm& arm);
    /// Keys "links[i].length" etc. (relative to the robot) -> message.
    void setIssues(const QMap<QString, QString>& issues);
    /// The JSON field of a column ("length", "mass", "com", ...; "initial" for the configuration).
    static QString fieldName(int column);
    static double displayScale(int column);  ///< shown = SI * scale

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;

signals:
    void linkEdited(int link, int column, double si);
    /// Text that is no number typed into a cell: the cell keeps its value, and this says so
    /// ("link 1, length [mm]: 'abc' is not a number; it stays 500"; the cell reverted without a word).
    void refused(const QString& message);

private:
    double si(int row, int column) const;
    SerialArm arm_;
    QMap<QString, QString> issues_;
};

}  // namespace variplan::widgets
