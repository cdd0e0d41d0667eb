#include "StudyController.h"

#include "project/SavedPlans.h"
#include "studies/SavedStudies.h"

#include <algorithm>

namespace variplan::gui {

namespace {
/// The axis label ("platform mass [kg]") of study parameter `id`, empty when the robot has none.
std::string axisOf(const std::vector<StudyParameterSpec>& parameters, const std::string& id)
{
    for (const StudyParameterSpec& s : parameters)
        if (s.id == id) return s.axis;
    return {};
}
}  // namespace

StudyController::StudyController(ProjectDocument& document, RunController& runs, PlotBoard& plots, Dialogs& dialogs, QWidget* window)
    : QObject(window), document_(document), runs_(runs), plots_(plots), dialogs_(dialogs), window_(window)
{
    connect(&runs_, &RunController::studySamples, this, [this](const std::vector<StudySample>& samples) {
        results_.add(samples);
        show();
    });
    connect(&runs_, &RunController::finished, this, [this](RunController::Kind kind, bool cancelled, const QString& error) {
        if (kind == RunController::Kind::Study) onFinished(cancelled, error);
    });
}

void StudyController::askAndRun(std::shared_ptr<const IkRun> ik)
{
    const Project& p = document_.project();
    const std::vector<StudyParameterSpec> parameters = p.active().studyParameters();
    StudySettings offered = results_.lastSettings(p.activeKind());
    const auto spec = std::find_if(parameters.begin(), parameters.end(), [&](const StudyParameterSpec& s) { return s.id == offered.parameter; });
    if (spec == parameters.end()) offered = StudySettings{};
    if (offered.values.empty()) offered.values = parameters.front().values;
    // The dialog says which value the robot refuses before Run (the check runStudy makes).
    const Project base = p;
    // Named as the dialog names it ("platform mass [kg]", not the CLI's "ee-mass").
    const auto check = [base, parameters](const StudySettings& s) { return QString::fromStdString(studyValueIssue(base, s, axisOf(parameters, s.parameter))); };
    if (const std::optional<StudySettings> chosen = dialogs_.studySettings(window_, parameters, offered, check)) run(*chosen, std::move(ik));
}

bool StudyController::run(const StudySettings& settings, std::shared_ptr<const IkRun> ik)
{
    const Project& p = document_.project();
    const std::vector<StudyParameterSpec> parameters = p.active().studyParameters();
    const auto spec = std::find_if(parameters.begin(), parameters.end(), [&](const StudyParameterSpec& s) { return s.id == settings.parameter; });
    if (spec == parameters.end()) {
        emit status(tr("%1 has no study parameter '%2'").arg(QString::fromStdString(p.active().title()), QString::fromStdString(settings.parameter)));
        return false;
    }
    if (settings.values.empty() || settings.values.size() > kMaxStudyValues) {
        emit status(tr("A study takes 1 .. %1 values").arg(kMaxStudyValues));
        return false;
    }
    if (const ValidationReport r = validateProject(p); !r.ok()) {
        emit status(tr("Cannot run the study: %1").arg(QString::fromStdString(r.text())));
        return false;
    }
    if (const std::string issue = studyValueIssue(p, settings, spec->axis); !issue.empty()) {
        emit status(tr("Study not run: %1").arg(QString::fromStdString(issue)));
        return false;
    }
    results_.begin(p, settings, spec->axis);
    shown_.clear();
    show();
    runs_.startStudy(p, settings, QString::fromStdString(spec->axis), std::move(ik));
    return true;
}

void StudyController::onFinished(bool cancelled, const QString& error)
{
    const StudyResults::Entry* kept = results_.finish(cancelled || !error.isEmpty());
    if (kept) document_.markResultsChanged();  // the file keeps studies: not to be lost unasked
    shown_.clear();
    show();
    if (!error.isEmpty()) return;  // the window's status line says "Run failed: ..."
    if (!kept) {
        emit status(tr("Study cancelled before any plan finished: nothing kept"));
        return;
    }
    const StudyRun& run = kept->study.run;
    const auto ok = std::count_if(run.points.begin(), run.points.end(), [](const StudyPoint& pt) {
        return pt.status == PlanStatus::Optimal || pt.status == PlanStatus::Acceptable;
    });
    emit status(tr("Study of the %1 with %2: %3 of %4 plans succeeded%5 (%6)")
                    .arg(QString::fromStdString(run.axis), QString::fromStdString(displayName(run.settings.solver)))
                    .arg(ok)
                    .arg(run.settings.values.size())
                    .arg(run.cancelled ? tr(", cancelled after %1").arg(run.points.size()) : QString())
                    .arg(kept->timeWeight() ? tr("the Pareto front tab") : tr("the Sensitivity tab")));
}

void StudyController::show()
{
    const std::string robot = document_.project().activeKind();
    const StudyResults::Entry* running = results_.running();
    if (running && running->study.run.robot != robot) running = nullptr;  // another robot's study runs: not drawn on this one
    QString key = QString::fromStdString(robot);
    struct Shown {
        const StudyResults::Entry* entry;
        QString note;
    };
    Shown shownSlots[2];
    for (const bool timeWeight : {true, false}) {
        Shown& s = shownSlots[timeWeight ? 0 : 1];
        if (running && running->timeWeight() == timeWeight) {
            s = {running, tr("running: %1 of %2 plans done").arg(running->study.run.points.size()).arg(running->study.run.settings.values.size())};
        } else if (const StudyResults::Entry* e = results_.find(robot, timeWeight)) {
            QStringList notes;
            // Against the project with the swept parameter left out (a payload sweep stays current
            // when only the payload is edited).
            if (e->fingerprint != studyInputsFingerprint(document_.project(), robot, e->study.run.settings))
                notes << tr("stale: the set-up changed since this study");
            if (e->study.run.cancelled)
                notes << tr("partial: cancelled after %1 of %2 plans").arg(e->study.run.points.size()).arg(e->study.run.settings.values.size());
            s = {e, notes.join("; ")};
        } else {
            s = {nullptr, QString()};
        }
        key += QStringLiteral("|%1|%2").arg(reinterpret_cast<quintptr>(s.entry)).arg(s.note);
    }
    if (key == shown_ && !running) return;
    shown_ = key;
    plots_.showStudy(true, shownSlots[0].entry ? &shownSlots[0].entry->study.run : nullptr, shownSlots[0].note);
    plots_.showStudy(false, shownSlots[1].entry ? &shownSlots[1].entry->study.run : nullptr, shownSlots[1].note);
}

QString StudyController::restore(const Project& project)
{
    shown_.clear();
    try {
        results_.restore(project);
    } catch (const std::exception& e) {
        results_.clear();
        return tr("The studies saved in the project could not be read: %1").arg(QString::fromUtf8(e.what()));
    }
    // Said beside the plans restored (the status line named the plans alone, and a study came back unsaid).
    const auto n = results_.count();
    return n == 0 ? QString() : n == 1 ? tr("1 study restored (not re-run)") : tr("%1 studies restored (not re-run)").arg(n);
}

}  // namespace variplan::gui
