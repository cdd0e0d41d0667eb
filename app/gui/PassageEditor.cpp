#include "PassageEditor.h"

#include "EditorKit.h"
#include "PassageTableModel.h"

#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>

namespace variplan::gui {

PassageEditor::PassageEditor(ProjectDocument& document, std::function<TimeEnergySettings&(Project&)> settingsOf, QObject* parent)
    : QObject(parent), doc_(document), settingsOf_(std::move(settingsOf))
{
    QBoxLayout* layout = editorBox(box_);
    model_ = new widgets::PassageTableModel(this);
    table_ = new QTableView;
    table_->setObjectName("passageTable");
    table_->setModel(model_);
    table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table_->setMinimumHeight(110);
    using Column = widgets::PassageTableModel::Column;
    connect(model_, &widgets::PassageTableModel::refused, this, &PassageEditor::refused);
    connect(model_, &widgets::PassageTableModel::passageEdited, this, [this](int row, int column, double si) {
        doc_.edit(tr("Edit passage %1").arg(row + 1), [=, this](Project& p) {
            PassagePoint& pp = settingsOf_(p).passages[static_cast<std::size_t>(row)];
            switch (column) {
            case Column::X: pp.position[0] = si; break;
            case Column::Y: pp.position[1] = si; break;
            case Column::Tolerance: pp.tolerance = si; break;
            case Column::Sample: pp.sample = static_cast<int>(si); break;
            }
        });
    });
    auto* buttons = new QHBoxLayout;
    auto* add = new QToolButton;
    add->setText(tr("Add passage"));
    add->setObjectName("addPassage");
    auto* remove = new QToolButton;
    remove->setText(tr("Remove passage"));
    remove->setObjectName("removePassage");
    connect(add, &QToolButton::clicked, this, [this] {
        // Halfway between the last point passed and the target, 1 mm tolerance: drag it on the canvas.
        doc_.edit(tr("Add passage"), [this](Project& p) {
            TimeEnergySettings& s = settingsOf_(p);
            const Eigen::VectorXd from = s.passages.empty() ? s.start : s.passages.back().position;
            s.passages.push_back({0.5 * (from + s.target), 1e-3, -1});
        });
    });
    connect(remove, &QToolButton::clicked, this, [this] {
        Project copy = doc_.project();
        const auto& passages = settingsOf_(copy).passages;
        if (passages.empty()) return;
        const QModelIndex current = table_->currentIndex();
        const int row = current.isValid() ? current.row() : static_cast<int>(passages.size()) - 1;
        doc_.edit(tr("Remove passage %1").arg(row + 1), [this, row](Project& p) {
            auto& list = settingsOf_(p).passages;
            if (row >= 0 && row < static_cast<int>(list.size())) list.erase(list.begin() + row);
        });
    });
    buttons->addWidget(add);
    buttons->addWidget(remove);
    buttons->addStretch();
    layout->addWidget(new QLabel(tr("Passage points (positions and tolerances in mm; drag them on the canvas)")));
    layout->addWidget(table_);
    layout->addLayout(buttons);
}

PassageEditor::~PassageEditor() { model_->blockSignals(true); }

void PassageEditor::show(const std::vector<PassagePoint>& passages) { model_->setPassages(passages); }

void PassageEditor::showIssues(const QMap<QString, QString>& issues)
{
    QMap<QString, QString> mine;
    for (auto it = issues.cbegin(); it != issues.cend(); ++it)
        if (it.key().startsWith("passages")) mine[it.key()] = it.value();
    model_->setIssues(mine);
}

void moveTaskPoint(TimeEnergySettings& s, widgets::TaskPointCanvas::Handle handle, int index, QPointF w)
{
    const Eigen::VectorXd x = Eigen::Vector2d(w.x(), w.y());
    if (handle == widgets::TaskPointCanvas::Handle::Start) s.start = x;
    else if (handle == widgets::TaskPointCanvas::Handle::Target) s.target = x;
    else s.passages[static_cast<std::size_t>(index)].position = x;
}

}  // namespace variplan::gui
