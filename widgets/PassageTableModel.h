#pragma once
// The PKM's passage points as a table (one row per passage): x and y and the tolerance in mm, and
// the sample it must be met at ("auto": where the initial path passes nearest). Edits are not
// applied here: the model asks (passageEdited) and the document applies them as undoable
// commands, then hands the passages back. Cells the core's validation names are shown red.

#include "planning/TimeEnergyProblem.h"

#include <QAbstractTableModel>
#include <QMap>
#include <vector>

namespace variplan::widgets {

class PassageTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { X, Y, Tolerance, Sample, ColumnCount };
    explicit PassageTableModel(QObject* parent = nullptr);

    void setPassages(const std::vector<PassagePoint>& passages);
    /// Keys "passages[i].position" (or "passages[i].position[c]": that coordinate's cell alone),
    /// "passages[i].tolerance", "passages[i].sample" -> message.
    void setIssues(const QMap<QString, QString>& issues);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;

signals:
    /// SI value of the edited cell (m for X, Y and Tolerance; the sample index, -1 for auto).
    void passageEdited(int passage, int column, double si);
    /// Text that is no number typed into a cell: the cell keeps its value, and this says so
    /// ("passage 1, x [mm]: 'abc' is not a number; it stays 100"; the cell reverted without a word).
    void refused(const QString& message);

private:
    static QString issueKey(int row, int column);
    std::vector<PassagePoint> passages_;
    QMap<QString, QString> issues_;
};

}  // namespace variplan::widgets
