#pragma once
// Run > Run study's question: which parameter of the active robot to sweep (the CLI's study
// kinds: the time weight for the Pareto front, or a sensitivity), its values, the solver and, for
// the AL, whether each value starts from its neighbour's plan. Values that do not parse say which
// entry and keep Run disabled.

#include "studies/PlanningStudies.h"
#include "robots/RobotCase.h"

#include <QDialog>

#include <functional>
#include <map>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QPushButton;

namespace variplan::gui {

class StudyDialog : public QDialog {
    Q_OBJECT
public:
    /// `parameters`: the robot's (RobotCase::studyParameters); `defaults`: what is offered (its
    /// parameter selected with its values; another parameter starts from its own default sweep).
    /// `check`: why settings cannot run on the project ("" when they can; StudyController passes
    /// studyValueIssue), shown as the user types; none: only the values' syntax is checked.
    StudyDialog(const std::vector<StudyParameterSpec>& parameters, const StudySettings& defaults, QWidget* parent = nullptr,
                std::function<QString(const StudySettings&)> check = {});
    /// What the user chose (values as parsed; check valid() first).
    StudySettings settings() const;
    bool valid() const;
    /// "6 plans with Ipopt" or why the values cannot be read.
    QString note() const;

private:
    void refresh();
    std::vector<StudyParameterSpec> parameters_;
    std::function<QString(const StudySettings&)> check_;
    std::map<std::string, QString> typed_;  ///< the values typed per parameter, kept across a change of parameter
    QComboBox* parameter_ = nullptr;
    QLineEdit* values_ = nullptr;
    QComboBox* solver_ = nullptr;
    QCheckBox* warmStart_ = nullptr;
    QLabel* note_ = nullptr;
    QPushButton* run_ = nullptr;
};

}  // namespace variplan::gui
