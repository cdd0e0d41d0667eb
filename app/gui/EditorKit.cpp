#include "EditorKit.h"

#include <QCheckBox>
#include <QComboBox>
#include <QLabel>
#include <QVBoxLayout>

namespace variplan::gui {

EditorKit::EditorKit(ProjectDocument& document, QObject* parent) : QObject(parent), doc_(document) {}

EditorKit::~EditorKit() { silence(); }

void EditorKit::silence()
{
    for (widgets::FieldForm* f : forms_) f->blockSignals(true);
    for (auto& choice : choices_) choice.first->blockSignals(true);
    for (auto& box : switches_) box.first->blockSignals(true);
}

widgets::FieldForm* EditorKit::makeForm(const QString& name, const std::vector<ProjectField>& fields)
{
    auto* f = new widgets::FieldForm;
    f->setObjectName(name);
    for (const ProjectField& pf : fields) f->addField(pf.spec);
    connect(f, &widgets::FieldForm::edited, this, [this, &fields](const QString& key, double si) {
        for (const ProjectField& pf : fields)
            if (pf.spec.key == key) doc_.edit(tr("Edit %1").arg(pf.spec.label), [&](Project& p) { pf.set(p, si); });
    });
    forms_[name] = f;
    formFields_[name] = &fields;
    return f;
}

QComboBox* EditorKit::addChoice(QBoxLayout* layout, const char* objectName, const QString& label, const QStringList& items,
                                std::function<int(const Project&)> get, std::function<void(Project&, int)> set,
                                std::function<void()> edited)
{
    auto* combo = new QComboBox;
    combo->setObjectName(objectName);
    combo->addItems(items);
    layout->addWidget(new QLabel(label));
    layout->addWidget(combo);
    // The undo step is named by the label's head ("Undo Method", not its whole explanation, which
    // pushed Undo off the toolbar).
    const QString step = label.section(QStringLiteral(" ("), 0, 0);
    connect(combo, &QComboBox::activated, this, [this, step, set, edited](int i) {
        doc_.edit(step, [&](Project& p) { set(p, i); });
        if (edited) edited();
    });
    choices_.emplace_back(combo, std::move(get));
    return combo;
}

QCheckBox* EditorKit::addSwitch(QBoxLayout* layout, const char* objectName, const QString& text,
                                std::function<bool(const Project&)> get, std::function<void(Project&, bool)> set)
{
    auto* box = new QCheckBox(text);
    box->setObjectName(objectName);
    layout->addWidget(box);
    // clicked, not toggled: only the user's clicks are edits (show() sets the state too).
    const QString step = text.section(QStringLiteral(" ("), 0, 0);
    connect(box, &QCheckBox::clicked, this, [this, step, set](bool on) { doc_.edit(step, [&](Project& p) { set(p, on); }); });
    switches_.emplace_back(box, std::move(get));
    return box;
}

void EditorKit::show(const Project& p)
{
    for (const auto& [combo, get] : choices_) combo->setCurrentIndex(get(p));
    for (const auto& [box, get] : switches_) box->setChecked(get(p));
    for (auto it = forms_.cbegin(); it != forms_.cend(); ++it)
        for (const ProjectField& f : *formFields_[it.key()]) it.value()->setValue(f.spec.key, f.get(p));
}

void EditorKit::showIssues(const ValidationReport& r)
{
    for (auto it = forms_.cbegin(); it != forms_.cend(); ++it) {
        QMap<QString, QString> marked;
        for (const ProjectField& f : *formFields_[it.key()])
            if (const FieldIssue* issue = r.covering(f.spec.key.toStdString()))
                marked[f.spec.key] = QString::fromStdString(issue->message);
        it.value()->setIssues(marked);
    }
}

void enableControl(QWidget* w, bool on)
{
    if (!w) return;
    if (!on && w->hasFocus()) w->clearFocus();
    w->setEnabled(on);
}

QMap<QString, QString> issuesUnder(const ValidationReport& r, const std::string& prefix)
{
    QMap<QString, QString> out;
    for (const FieldIssue& i : r.issues())
        if (i.key.rfind(prefix, 0) == 0) out[QString::fromStdString(i.key.substr(prefix.size()))] = QString::fromStdString(i.message);
    return out;
}

QString refusedMachineIssue(const ValidationReport& r)
{
    return r.ok() ? QString() : QString::fromStdString(r.issues().front().message);
}

QBoxLayout* editorBox(QWidget*& box)
{
    box = new QWidget;
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    return layout;
}

}  // namespace variplan::gui
