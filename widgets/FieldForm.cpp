#include "FieldForm.h"

#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <algorithm>
#include <cmath>

namespace variplan::widgets {

FieldForm::FieldForm(QWidget* parent) : QWidget(parent), layout_(new QFormLayout(this)), message_(new QLabel(this))
{
    layout_->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    message_->setWordWrap(true);
    message_->setStyleSheet("color: #b00020;");
    message_->setObjectName("validationMessage");
    layout_->addRow(message_);
    message_->hide();
}

void FieldForm::addSection(const QString& title)
{
    auto* l = new QLabel("<b>" + title + "</b>", this);
    layout_->insertRow(layout_->rowCount() - 1, l);
}

QString FieldForm::tooltipOf(const FieldSpec& s)
{
    QString tip = s.help;
    if (!s.unit.isEmpty()) tip += tr("\nTyped in %1").arg(s.unit) + (s.siUnit.isEmpty() || s.siUnit == s.unit ? QString() : tr(", kept in %1").arg(s.siUnit));
    return tip + tr("\nIn the project file: %1").arg(s.key);
}

void FieldForm::addField(const FieldSpec& spec)
{
    auto* row = new QWidget(this);
    auto* h = new QHBoxLayout(row);
    h->setContentsMargins(0, 0, 0, 0);
    auto* edit = new QLineEdit(row);
    edit->setObjectName(spec.key);
    edit->setToolTip(tooltipOf(spec));
    // Room for "-1000.5" whole (squeezed beside a label, "-700" read "700" beside "= -0.7 m"); a row
    // that cannot have it beside its label puts the field under it (WrapLongRows, NarrowDocks).
    edit->setMinimumWidth(edit->fontMetrics().horizontalAdvance(QStringLiteral("-1000.5")) + 12);
    h->addWidget(edit, 1);
    auto* unit = new QLabel(spec.unit, row);
    unit->setMinimumWidth(40);
    h->addWidget(unit);
    if (!spec.siUnit.isEmpty()) {
        auto* si = new QLabel(row);
        si->setStyleSheet("color: #666;");
        si->setMinimumWidth(80);
        h->addWidget(si);
        si->setObjectName(spec.key + ".si");  // its value in SI units
        siLabels_[spec.key] = si;
    }
    specs_[spec.key] = spec;
    editors_[spec.key] = edit;
    layout_->insertRow(layout_->rowCount() - 1, spec.label, row);
    connect(edit, &QLineEdit::editingFinished, this, [this, key = spec.key] { commit(key); });
    // Text marked as not a number that becomes one again (typed, or the field's own Ctrl+Z) loses
    // its mark at once; it is entered as usual, by Return or by leaving the field.
    connect(edit, &QLineEdit::textChanged, this, [this, key = spec.key] {
        if (holdsItsNumber(key) && notNumbers_.remove(key)) mark();
    });
}

std::optional<double> FieldForm::numberIn(const QString& text)
{
    bool ok = false;
    const double v = QLocale::c().toDouble(text.trimmed(), &ok);
    return ok && std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

void FieldForm::noteNotANumber(const QString& key)
{
    notNumbers_[key] = tr("%1: '%2' is not a number").arg(specs_[key].label, editors_[key]->text());
}

bool FieldForm::holdsItsNumber(const QString& key) const
{
    // A count (N, threads, an iteration cap) takes whole numbers only: 2.5 was rounded to 3 unsaid.
    const std::optional<double> v = numberIn(editors_[key]->text());
    return v && (!specs_[key].integer || *v == std::round(*v));
}

void FieldForm::noteTextProblem(const QString& key)
{
    if (numberIn(editors_[key]->text())) notNumbers_[key] = tr("%1: '%2' is not a whole number").arg(specs_[key].label, editors_[key]->text());
    else noteNotANumber(key);
}

void FieldForm::commit(const QString& key)
{
    const FieldSpec& s = specs_[key];
    const std::optional<double> typed = numberIn(editors_[key]->text());
    if (!holdsItsNumber(key)) {
        noteTextProblem(key);
        mark();
        return;
    }
    const double shown = *typed;
    if (notNumbers_.remove(key)) mark();
    // Committed: the field is as the document has it from here (an undo may now replace its
    // text, InputGuard sends Ctrl+Z to the document). Leaving a field unchanged is no edit.
    editors_[key]->setModified(false);
    const double si = (s.integer ? std::round(shown) : shown) / s.scale;
    if (editors_[key]->text() == shownText(key, shownSi_.value(key, qQNaN()))) return;
    emit edited(key, si);
}

QString FieldForm::checkTyped()
{
    bool marked = false;
    for (auto it = editors_.cbegin(); it != editors_.cend(); ++it) {
        if (!it.value()->isModified() || holdsItsNumber(it.key())) continue;
        noteTextProblem(it.key());
        marked = true;
    }
    if (marked) mark();
    return notNumbers_.isEmpty() ? QString() : notNumbers_.first();
}

void FieldForm::commitTyped()
{
    for (auto it = editors_.cbegin(); it != editors_.cend(); ++it)
        if (it.value()->isModified()) commit(it.key());
}

void FieldForm::setScale(const QString& key, double scale)
{
    if (specs_.contains(key) && scale > 0) specs_[key].scale = scale;
}

QString FieldForm::shownText(const QString& key, double si) const
{
    const FieldSpec& s = specs_[key];
    if (std::isnan(si)) return QString();
    const double shown = si * s.scale;
    if (s.integer) return QLocale::c().toString(shown, 'g', 12);
    // The shortest text of up to ten digits that gives the value back (what was typed: "150",
    // "1234.5678", "0.5"); a value that none gives, such as 1 mrad in degrees, shows 7 significant
    // digits ("0.05729578", where ten showed 0.05729577951), more where its whole part has more. The
    // editor commits only a changed text, so the exact value stays until the user types another.
    // No exponent where ten digits need none: one digit of 700 is "7e+02".
    const bool plain = !QLocale::c().toString(shown, 'g', 10).contains('e');
    for (int digits = 1; digits <= 10; ++digits) {
        const QString text = QLocale::c().toString(shown, 'g', digits);
        if (plain && text.contains('e')) continue;
        if (std::abs(QLocale::c().toDouble(text) - shown) <= 1e-12 * std::abs(shown)) return text;
    }
    const int whole = std::abs(shown) >= 1.0 ? static_cast<int>(std::floor(std::log10(std::abs(shown)))) + 1 : 1;
    return QLocale::c().toString(shown, 'g', plain ? std::clamp(whole, 7, 15) : 7);
}

void FieldForm::setValue(const QString& key, double si)
{
    QLineEdit* e = editors_.value(key);
    if (!e) return;
    shownSi_[key] = si;
    const QString text = shownText(key, si);
    // A field being typed in keeps the user's text; a focused one not typed in since its last
    // commit shows what an undo or redo brought back.
    if (e->text() != text && (!e->hasFocus() || !e->isModified())) {
        e->setText(text);
        if (notNumbers_.remove(key)) mark();  // the text marked is gone: so is its mark
        if (!e->hasFocus()) e->setCursorPosition(0);  // a long number shows its leading digits, not "577951"
    }
    showSi(key);
}

void FieldForm::showSi(const QString& key)
{
    // The field's value in SI, or nothing while its text is no number ("abc" showed "= -0.2 m", the
    // value typed before it).
    QLabel* l = siLabels_.value(key);
    if (!l) return;
    const double si = shownSi_.value(key, qQNaN());
    l->setText(notNumbers_.contains(key) || std::isnan(si) ? QString() : QStringLiteral("= %1 %2").arg(si, 0, 'g', 6).arg(specs_[key].siUnit));
}

void FieldForm::setIssues(const QMap<QString, QString>& issues)
{
    issues_ = issues;
    mark();
}

void FieldForm::mark()
{
    QStringList lines;
    for (auto it = editors_.cbegin(); it != editors_.cend(); ++it) {
        const QString issue = notNumbers_.value(it.key(), issues_.value(it.key()));
        const bool bad = !issue.isEmpty();
        it.value()->setStyleSheet(bad ? "QLineEdit { border: 2px solid #d0303a; background: #fff0f0; }" : QString());
        it.value()->setProperty("invalid", bad);
        it.value()->setToolTip(bad ? issue : tooltipOf(specs_[it.key()]));
        if (bad) lines << issue;
        showSi(it.key());
    }
    message_->setText(lines.join("\n"));
    message_->setVisible(!lines.isEmpty());
    if (notNumbersMarked_ != !notNumbers_.isEmpty()) {
        notNumbersMarked_ = !notNumbers_.isEmpty();
        emit textThatIsNoNumberChanged(notNumbersMarked_);
    }
}

bool FieldForm::isMarked(const QString& key) const
{
    const QLineEdit* e = editors_.value(key);
    return e && e->property("invalid").toBool();
}

QString FieldForm::message() const { return message_->isVisible() ? message_->text() : QString(); }

}  // namespace variplan::widgets
