#include "PassageTableModel.h"

#include <QBrush>
#include <QColor>
#include <QLocale>

namespace variplan::widgets {

namespace {
constexpr double kMm = 1000.0;
}

PassageTableModel::PassageTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void PassageTableModel::setPassages(const std::vector<PassagePoint>& passages)
{
    if (passages.size() != passages_.size()) {
        beginResetModel();
        passages_ = passages;
        endResetModel();
        return;
    }
    passages_ = passages;
    if (rowCount() > 0) emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

void PassageTableModel::setIssues(const QMap<QString, QString>& issues)
{
    issues_ = issues;
    if (rowCount() > 0) emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

QString PassageTableModel::issueKey(int row, int column)
{
    static const char* fields[] = {"position", "position", "tolerance", "sample"};
    return QStringLiteral("passages[%1].%2").arg(row).arg(fields[column]);
}

int PassageTableModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : static_cast<int>(passages_.size()); }
int PassageTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

QVariant PassageTableModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount() || index.column() >= ColumnCount) return {};
    const PassagePoint& p = passages_[static_cast<std::size_t>(index.row())];
    // A coordinate's own issue (y outside the workspace: that cell), else its field's.
    QString key = issueKey(index.row(), index.column());
    if (index.column() == X || index.column() == Y)
        if (const QString own = QStringLiteral("%1[%2]").arg(key).arg(index.column()); issues_.contains(own)) key = own;
    auto text = [&](int precision) -> QVariant {
        switch (index.column()) {
        case X: return p.position.size() > 0 ? QLocale::c().toString(p.position[0] * kMm, 'g', precision) : QString();
        case Y: return p.position.size() > 1 ? QLocale::c().toString(p.position[1] * kMm, 'g', precision) : QString();
        case Tolerance: return QLocale::c().toString(p.tolerance * kMm, 'g', precision);
        case Sample: return p.sample == -1 ? QStringLiteral("auto") : QString::number(p.sample);  // -5, as loaded, is marked, not "auto"
        }
        return {};
    };
    switch (role) {
    case Qt::DisplayRole: return text(8);
    case Qt::EditRole: return text(12);  // text: any number is accepted here and checked by the core
    case Qt::ToolTipRole: return issues_.value(key, index.column() == Sample ? tr("Stage index k, or auto") : QString());
    case Qt::BackgroundRole: return issues_.contains(key) ? QVariant(QBrush(QColor(255, 200, 200))) : QVariant();
    default: return {};
    }
}

QVariant PassageTableModel::headerData(int section, Qt::Orientation o, int role) const
{
    if (role != Qt::DisplayRole) return {};
    if (o == Qt::Vertical) return tr("passage %1").arg(section + 1);
    static const char* titles[] = {"x [mm]", "y [mm]", "tolerance [mm]", "sample k"};
    return section >= 0 && section < ColumnCount ? tr(titles[section]) : QVariant();
}

Qt::ItemFlags PassageTableModel::flags(const QModelIndex& index) const
{
    if (!index.isValid()) return Qt::NoItemFlags;
    return Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable;
}

bool PassageTableModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (role != Qt::EditRole || !index.isValid() || index.row() >= rowCount()) return false;
    const QString text = value.toString().trimmed();
    if (index.column() == Sample) {
        if (text.compare("auto", Qt::CaseInsensitive) == 0 || text.isEmpty()) {
            emit passageEdited(index.row(), Sample, -1);
            return true;
        }
        bool ok = false;
        const int k = text.toInt(&ok);
        if (!ok || k < -1) {
            emit refused(tr("passage %1, sample: '%2' is no sample index (a whole number >= 0, or auto); it stays %3")
                             .arg(index.row() + 1)
                             .arg(text, data(index, Qt::DisplayRole).toString()));
            return false;
        }
        emit passageEdited(index.row(), Sample, k);
        return true;
    }
    bool ok = false;
    const double shown = QLocale::c().toDouble(text, &ok);
    if (!ok) {
        emit refused(tr("passage %1, %2: '%3' is not a number; it stays %4")
                         .arg(index.row() + 1)
                         .arg(headerData(index.column(), Qt::Horizontal, Qt::DisplayRole).toString(), text, data(index, Qt::DisplayRole).toString()));
        return false;
    }
    emit passageEdited(index.row(), index.column(), shown / kMm);
    return true;
}

}  // namespace variplan::widgets
