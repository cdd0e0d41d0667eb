#include "StudyDialog.h"

#include "io/PlannerSettings.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

namespace variplan::gui {

StudyDialog::StudyDialog(const std::vector<StudyParameterSpec>& parameters, const StudySettings& defaults, QWidget* parent,
                         std::function<QString(const StudySettings&)> check)
    : QDialog(parent), parameters_(parameters), check_(std::move(check))
{
    setWindowTitle(tr("Run study"));
    parameter_ = new QComboBox;
    parameter_->setObjectName("studyParameter");
    for (const StudyParameterSpec& spec : parameters_) {
        parameter_->addItem(QString::fromStdString(spec.axis), QString::fromStdString(spec.id));
        typed_[spec.id] = QString::fromStdString(formatStudyValues(spec.id == defaults.parameter && !defaults.values.empty() ? defaults.values : spec.values));
    }
    parameter_->setToolTip(tr("The time weight ι swept gives the time-energy Pareto front; any other parameter its sensitivity "
                              "(variplan-cli study PARAMETER)."));
    values_ = new QLineEdit;
    values_->setObjectName("studyValues");
    values_->setToolTip(tr("Comma-separated values in the unit of the parameter; each value is one whole plan (at most %1).")
                            .arg(kMaxStudyValues));
    solver_ = new QComboBox;
    solver_->setObjectName("studySolver");
    for (const PlannerKind k : {PlannerKind::Ipopt, PlannerKind::InteriorPoint, PlannerKind::AugmentedLagrangian})
        solver_->addItem(QString::fromStdString(displayName(k)), QString::fromStdString(toString(k)));
    solver_->setCurrentIndex(solver_->findData(QString::fromStdString(toString(defaults.solver))));
    warmStart_ = new QCheckBox(tr("Start each value from its neighbour's plan (AL)"));
    warmStart_->setObjectName("studyWarmStart");
    warmStart_->setChecked(defaults.warmStart);
    warmStart_->setToolTip(tr("In chains of %1 consecutive values, run in parallel: the results do not depend on the thread count.")
                               .arg(kWarmStartChain));
    note_ = new QLabel;
    note_->setObjectName("studyNote");
    note_->setWordWrap(true);
    auto* form = new QFormLayout;
    form->addRow(tr("Parameter"), parameter_);
    form->addRow(tr("Values"), values_);
    form->addRow(tr("Solver"), solver_);
    form->addRow(QString(), warmStart_);
    form->addRow(QString(), note_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    run_ = buttons->button(QDialogButtonBox::Ok);
    run_->setText(tr("Run"));
    connect(buttons, &QDialogButtonBox::accepted, this, [this] {
        if (valid()) accept();
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(buttons);

    const int at = parameter_->findData(QString::fromStdString(defaults.parameter));
    parameter_->setCurrentIndex(at >= 0 ? at : 0);
    values_->setText(typed_[parameter_->currentData().toString().toStdString()]);
    connect(parameter_, &QComboBox::currentIndexChanged, this, [this] {
        values_->setText(typed_[parameter_->currentData().toString().toStdString()]);
        refresh();
    });
    connect(values_, &QLineEdit::textEdited, this, [this](const QString& text) {
        typed_[parameter_->currentData().toString().toStdString()] = text;
        refresh();
    });
    connect(solver_, &QComboBox::currentIndexChanged, this, &StudyDialog::refresh);
    refresh();
}

StudySettings StudyDialog::settings() const
{
    StudySettings s;
    s.parameter = parameter_->currentData().toString().toStdString();
    try {
        s.values = parseStudyValues(values_->text().toStdString());
    } catch (const std::invalid_argument&) {
        s.values.clear();
    }
    s.solver = plannerKindFromString(solver_->currentData().toString().toStdString());
    s.warmStart = warmStart_->isChecked();
    return s;
}

bool StudyDialog::valid() const { return !settings().values.empty() && (!check_ || check_(settings()).isEmpty()); }

QString StudyDialog::note() const { return note_->text(); }

void StudyDialog::refresh()
{
    const bool al = solver_->currentData().toString().toStdString() == toString(PlannerKind::AugmentedLagrangian);
    warmStart_->setEnabled(al);
    QString why;
    std::size_t count = 0;
    try {
        count = parseStudyValues(values_->text().toStdString()).size();
    } catch (const std::invalid_argument& e) {
        why = tr("Values: %1").arg(QString::fromUtf8(e.what()));
    }
    if (why.isEmpty() && check_) why = check_(settings());
    note_->setText(why.isEmpty() ? (count == 1 ? tr("1 plan with %1").arg(solver_->currentText())
                                               : tr("%1 plans with %2, one per value").arg(count).arg(solver_->currentText()))
                                 : why);
    note_->setStyleSheet(why.isEmpty() ? QString() : QStringLiteral("color: #b00000"));
    run_->setEnabled(why.isEmpty());
}

}  // namespace variplan::gui
