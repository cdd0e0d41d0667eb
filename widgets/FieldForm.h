#pragma once
// A form of numeric fields described once (key = the project's JSON path, label, unit shown,
// display scale from SI, help). The user types in display units (mm, degrees, the paper's K0 in
// mm units); the form hands SI values on, shows the SI value beside each field, and marks the
// fields the core's validation names (red, with the message as tooltip and under the form).

#include <QMap>
#include <QString>
#include <QWidget>
#include <optional>

class QLabel;
class QLineEdit;
class QFormLayout;

namespace variplan::widgets {

struct FieldSpec {
    QString key;           ///< e.g. "serial-arm-planning.torque_limit"
    QString label;         ///< e.g. "Torque limit"
    QString unit;          ///< shown unit, e.g. "N m", "mm", "deg"
    double scale = 1.0;    ///< shown value = SI value * scale
    QString help;          ///< one line, the tooltip
    bool integer = false;
    QString siUnit;        ///< when set, the SI value is shown beside the field in this unit
};

class FieldForm : public QWidget {
    Q_OBJECT
public:
    explicit FieldForm(QWidget* parent = nullptr);

    void addField(const FieldSpec& spec);
    void addSection(const QString& title);
    /// Changes a field's display scale (a unit that depends on another setting); shown values
    /// follow at the next setValue.
    void setScale(const QString& key, double scale);
    /// Shows an SI value (does not emit).
    void setValue(const QString& key, double si);
    /// Marks the fields with issues (key -> message); clears the others.
    void setIssues(const QMap<QString, QString>& issues);
    QLineEdit* editor(const QString& key) const { return editors_.value(key); }
    /// The label the form shows for a key ("Torque limit"); empty when the form has no such field.
    QString labelOf(const QString& key) const { return specs_.contains(key) ? specs_[key].label : QString(); }
    /// A field's tooltip: its help, the unit it is typed in and the SI unit it is kept in, its key.
    static QString tooltipOf(const FieldSpec& spec);
    bool isMarked(const QString& key) const;
    QString message() const;
    /// Before a run: marks every field typed in whose text is no number, without entering anything,
    /// and returns the first such field's message (empty: every field holds a number).
    QString checkTyped();
    /// The first field marked for text that is no number (what checkTyped() or an entry found, until
    /// fixed): its message ("Leg mass: 'abc' is not a number"), empty when none.
    QString textThatIsNoNumber() const { return notNumbers_.isEmpty() ? QString() : notNumbers_.first(); }
    /// Enters what was typed in a field and not yet entered (Return or leaving the field do it): a run
    /// started by a shortcut would otherwise use the value the document still holds, not the one on
    /// screen.
    void commitTyped();

signals:
    /// The user finished editing a field with a number: its SI value. Text that is not a number
    /// is marked at the field and not sent on (the document keeps its value).
    void edited(const QString& key, double si);
    /// A field came to be marked for text that is no number, or the last such mark went (the
    /// window greys out its runs while one is marked, as it does for a value out of range).
    void textThatIsNoNumberChanged(bool marked);

private:
    QFormLayout* layout_;
    QMap<QString, FieldSpec> specs_;
    QMap<QString, QLineEdit*> editors_;
    QMap<QString, QLabel*> siLabels_;
    QLabel* message_;
    QMap<QString, QString> issues_, notNumbers_;
    bool notNumbersMarked_ = false;  ///< what textThatIsNoNumberChanged last said
    QMap<QString, double> shownSi_;  ///< the value each field shows, as last set (SI)
    /// The text a field shows for an SI value.
    QString shownText(const QString& key, double si) const;
    void mark();
    void showSi(const QString& key);
    /// The field's text entered: its SI value sent on, or it marked as not a number.
    void commit(const QString& key);
    /// The number a field's text holds (C locale, finite), if it holds one.
    static std::optional<double> numberIn(const QString& text);
    /// Records the field's text as not a number (its message; mark() shows it).
    void noteNotANumber(const QString& key);
    /// Whether the field's text is a number it can take (a whole one for a count).
    bool holdsItsNumber(const QString& key) const;
    /// Records why the field's text is refused: no number, or no whole one for a count.
    void noteTextProblem(const QString& key);
};

}  // namespace variplan::widgets
