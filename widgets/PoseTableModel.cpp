#include "PoseTableModel.h"

#include <QBrush>
#include <QColor>
#include <QLocale>
#include <numbers>

namespace variplan::widgets {

namespace {
constexpr double kMm = 1000.0;
constexpr double kDeg = 180.0 / std::numbers::pi;
/// Display units per SI unit, by column.
double shownPerSi(int column)
{
    return column == PoseTableModel::Roll || column == PoseTableModel::Pitch || column == PoseTableModel::Yaw ||
                   column == PoseTableModel::AngleTolerance
               ? kDeg
               : kMm;
}
}  // namespace

PoseTableModel::PoseTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void PoseTableModel::setPoses(const Eigen::VectorXd& start, const Eigen::VectorXd& target, const std::vector<PassagePoint>& passages)
{
    const bool reshaped = passages.size() != passages_.size();
    if (reshaped) beginResetModel();
    start_ = start;
    target_ = target;
    passages_ = passages;
    if (reshaped) endResetModel();
    else emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

void PoseTableModel::setIssues(const QMap<QString, QString>& issues)
{
    issues_ = issues;
    emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

QString PoseTableModel::issueKey(int row, int column) const
{
    if (row == 0) return "start";
    if (row == 1) return "target";
    const QString p = QStringLiteral("passages[%1]").arg(row - kFirstPassageRow);
    return column >= PositionTolerance ? p + ".tolerances" : p + ".position";
}

QString PoseTableModel::issueAt(int row, int column) const
{
    // A coordinate's own issue (z outside the pose box: that cell), else its row's field's (a wrong
    // number of coordinates: every cell of it).
    const QString field = issueKey(row, column);
    if (column < PositionTolerance)
        if (const auto own = issues_.constFind(QStringLiteral("%1[%2]").arg(field).arg(column)); own != issues_.constEnd()) return own.value();
    return issues_.value(field);
}

double PoseTableModel::value(int row, int column) const
{
    if (row < kFirstPassageRow) {
        const Eigen::VectorXd& q = row == 0 ? start_ : target_;
        return column < q.size() ? q[column] : 0.0;
    }
    const PassagePoint& p = passages_[static_cast<std::size_t>(row - kFirstPassageRow)];
    if (column < PositionTolerance) return column < p.position.size() ? p.position[column] : 0.0;
    const Eigen::VectorXd tol = p.tolerancesFor(6);
    return column == PositionTolerance ? tol[0] : tol[3];
}

int PoseTableModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : kFirstPassageRow + static_cast<int>(passages_.size());
}
int PoseTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant PoseTableModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount() || index.column() >= ColumnCount) return {};
    const bool tolerance = index.column() >= PositionTolerance;
    if (tolerance && index.row() < kFirstPassageRow) return role == Qt::ToolTipRole ? tr("The start and target are met exactly") : QVariant();
    const QString issue = issueAt(index.row(), index.column());
    const double shown = value(index.row(), index.column()) * shownPerSi(index.column());
    switch (role) {
    case Qt::DisplayRole: return QLocale::c().toString(shown, 'g', 7);
    case Qt::EditRole: return QLocale::c().toString(shown, 'g', 12);
    case Qt::ToolTipRole: return issue;
    case Qt::BackgroundRole: return issue.isEmpty() ? QVariant() : QVariant(QBrush(QColor(255, 200, 200)));
    default: return {};
    }
}

QVariant PoseTableModel::headerData(int section, Qt::Orientation o, int role) const
{
    if (role != Qt::DisplayRole) return {};
    if (o == Qt::Vertical) return section == 0 ? tr("start") : section == 1 ? tr("target") : tr("passage %1").arg(section - 1);
    static const char* titles[] = {"x [mm]", "y [mm]", "z [mm]", "roll [°]", "pitch [°]", "yaw [°]", "tol. [mm]", "tol. [°]"};
    return section >= 0 && section < ColumnCount ? tr(titles[section]) : QVariant();
}

Qt::ItemFlags PoseTableModel::flags(const QModelIndex& index) const
{
    if (!index.isValid()) return Qt::NoItemFlags;
    if (index.column() >= PositionTolerance && index.row() < kFirstPassageRow) return Qt::NoItemFlags;
    return Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable;
}

bool PoseTableModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (role != Qt::EditRole || !(flags(index) & Qt::ItemIsEditable)) return false;
    bool ok = false;
    const double shown = QLocale::c().toDouble(value.toString().trimmed(), &ok);
    if (!ok) {
        emit refused(tr("%1, %2: '%3' is not a number; it stays %4")
                         .arg(headerData(index.row(), Qt::Vertical, Qt::DisplayRole).toString(),
                              headerData(index.column(), Qt::Horizontal, Qt::DisplayRole).toString(), value.toString().trimmed(),
                              data(index, Qt::DisplayRole).toString()));
        return false;
    }
    emit poseEdited(index.row(), index.column(), shown / shownPerSi(index.column()));
    return true;
}

}  // namespace variplan::widgets
