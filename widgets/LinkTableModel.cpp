#include "LinkTableModel.h"

#include <QBrush>
#include <QColor>
#include <QLocale>
#include <cmath>
#include <numbers>

namespace variplan::widgets {

namespace {
constexpr double kDeg = 180.0 / std::numbers::pi;
}

LinkTableModel::LinkTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void LinkTableModel::setArm(const SerialArm& arm)
{
    if (arm.dof() != arm_.dof()) {
        beginResetModel();
        arm_ = arm;
        endResetModel();
        return;
    }
    arm_ = arm;
    if (rowCount() > 0) emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

void LinkTableModel::setIssues(const QMap<QString, QString>& issues)
{
    issues_ = issues;
    if (rowCount() > 0) emit dataChanged(index(0, 0), index(rowCount() - 1, ColumnCount - 1));
}

QString LinkTableModel::fieldName(int c)
{
    static const char* names[] = {"length", "mass", "com", "inertia", "joint_min", "joint_max", "initial"};
    return c >= 0 && c < ColumnCount ? names[c] : QString();
}

double LinkTableModel::displayScale(int c)
{
    switch (c) {
    case Length: case Com: return 1000.0;
    case JointMin: case JointMax: case Initial: return kDeg;
    default: return 1.0;
    }
}

int LinkTableModel::rowCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : arm_.dof(); }
int LinkTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : ColumnCount; }

double LinkTableModel::si(int row, int c) const
{
    const ArmLink& l = arm_.links[static_cast<std::size_t>(row)];
    switch (c) {
    case Length: return l.length;
    case Mass: return l.mass;
    case Com: return l.comDistance;
    case Inertia: return l.inertia;
    case JointMin: return l.jointMin;
    case JointMax: return l.jointMax;
    case Initial: return row < arm_.initialConfiguration.size() ? arm_.initialConfiguration[row] : std::nan("");
    }
    return 0.0;
}

QVariant LinkTableModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount() || index.column() >= ColumnCount) return {};
    const QString key = index.column() == Initial ? QStringLiteral("initial_configuration[%1]").arg(index.row())
                                                  : QStringLiteral("links[%1].%2").arg(index.row()).arg(fieldName(index.column()));
    const double shown = si(index.row(), index.column()) * displayScale(index.column());
    switch (role) {
    case Qt::DisplayRole: return QLocale::c().toString(shown, 'g', 8);
    case Qt::EditRole: return QLocale::c().toString(shown, 'g', 12);  // text: a line edit that accepts any number, checked by the core
    case Qt::ToolTipRole: return issues_.value(key);
    case Qt::BackgroundRole: return issues_.contains(key) ? QVariant(QBrush(QColor(255, 200, 200))) : QVariant();
    default: return {};
    }
}

QVariant LinkTableModel::headerData(int section, Qt::Orientation o, int role) const
{
    if (role != Qt::DisplayRole) return {};
    if (o == Qt::Vertical) return tr("link %1").arg(section + 1);
    static const char* titles[] = {"length [mm]", "mass [kg]", "COM [mm]", "inertia [kg m²]", "joint min [deg]",
                                   "joint max [deg]", "initial q [deg]"};
    return section >= 0 && section < ColumnCount ? tr(titles[section]) : QVariant();
}

Qt::ItemFlags LinkTableModel::flags(const QModelIndex& index) const
{
    if (!index.isValid()) return Qt::NoItemFlags;
    return Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable;
}

bool LinkTableModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (role != Qt::EditRole || !index.isValid()) return false;
    bool ok = false;
    const double shown = value.typeId() == QMetaType::QString ? QLocale::c().toDouble(value.toString(), &ok) : value.toDouble(&ok);
    if (!ok) {
        emit refused(tr("link %1, %2: '%3' is not a number; it stays %4")
                         .arg(index.row() + 1)
                         .arg(headerData(index.column(), Qt::Horizontal, Qt::DisplayRole).toString(), value.toString().trimmed(),
                              data(index, Qt::DisplayRole).toString()));
        return false;
    }
    emit linkEdited(index.row(), index.column(), shown / displayScale(index.column()));
    return true;
}

}  // namespace variplan::widgets
