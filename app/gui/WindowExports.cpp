#include "WindowExports.h"

#include "Dialogs.h"
#include "PlotBoard.h"
#include "PlotPanel.h"
#include "ProjectDocument.h"
#include "ProjectFiles.h"
#include "io/JointCsv.h"
#include "robots/RobotRuns.h"
#include "robots/RobotWorkbench.h"
#include "run/ProjectRuns.h"
#include "studies/PlanningStudies.h"
#include "studies/SavedStudies.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QFileInfo>

namespace variplan::gui {

WindowExports::WindowExports(QWidget* parent, Dialogs& dialogs, const ProjectDocument& doc, ProjectFiles& files, PlotBoard& plots,
                             Window window)
    : parent_(parent), dialogs_(dialogs), doc_(doc), files_(files), plots_(plots), window_(std::move(window))
{
}

void WindowExports::askAndExportJoints()
{
    // What there is to export (and whether it is stale) is asked before a file name is.
    const auto label = jointsLabel();
    if (!label) return;
    const auto ik = window_.lastIk();  // the IK the label is of: a run may end while the dialog is open
    const QString f = files_.askSaveFile(tr("Export joints CSV"), "CSV (*.csv)", fileName("joints"));
    if (!f.isEmpty()) writeJointsCsv(f, *label, *ik);
}

void WindowExports::askAndExportPlan()
{
    const auto run = window_.shownRun();  // the plan the label is of (a run may end while its dialog is open)
    const auto label = planLabel(run.get());
    if (!label) return;
    const QString f = files_.askSaveFile(tr("Export plan CSV"), "CSV (*.csv)",
                                         fileName(QString::fromStdString(solverLabel(*run)) + "-plan"));
    if (!f.isEmpty()) writePlanCsv(f, *label, *run);
}

void WindowExports::askAndExportStudies()
{
    const std::string robot = doc_.project().activeKind();
    // Copies: the dialogs below run event loops, where a study that ends replaces the kept ones.
    const StudyResults& studies = window_.studies();
    std::vector<StudyResults::Entry> shown;
    for (const bool timeWeight : {true, false})
        if (const StudyResults::Entry* e = studies.find(robot, timeWeight)) shown.push_back(*e);
    if (shown.empty()) {
        dialogs_.showError(parent_, tr("Export study CSV"), tr("There is no study of %1 to export: run one first (F9).")
                                                               .arg(QString::fromStdString(doc_.project().active().title())));
        return;
    }
    for (const StudyResults::Entry& e : shown) {
        const auto label = studyLabel(e);
        if (!label) continue;
        const QString f = files_.askSaveFile(tr("Export the study of the %1").arg(QString::fromStdString(e.study.run.axis)), "CSV (*.csv)",
                                             fileName("study-" + QString::fromStdString(e.study.run.settings.parameter)));
        if (!f.isEmpty()) writeStudyCsv(f, *label, e);
    }
}

bool WindowExports::exportStudyCsv(const QString& file, bool timeWeight)
{
    const StudyResults::Entry* found = window_.studies().find(doc_.project().activeKind(), timeWeight);
    if (!found) return false;
    const StudyResults::Entry e = *found;  // (the question's event loop may replace the kept studies)
    const auto label = studyLabel(e);
    return label && writeStudyCsv(file, *label, e);
}

std::optional<QString> WindowExports::studyLabel(const StudyResults::Entry& e)
{
    // As a plan's: a study of other inputs only if the user says so, marked; a cancelled one's points
    // are results, marked as the part they are.
    const StudyRun& run = e.study.run;
    QString label;
    if (run.cancelled)
        label = tr("# cancelled: %1 of %2 values finished\n").arg(run.points.size()).arg(run.settings.values.size());
    if (e.fingerprint == studyInputsFingerprint(doc_.project(), run.robot, run.settings)) return label;
    if (!dialogs_.ask(parent_, tr("Export study CSV"), tr("The study of the %1 is stale: the set-up changed since it ran. Export it "
                                                         "anyway, marked as stale?").arg(QString::fromStdString(run.axis))))
        return std::nullopt;
    return label + tr("# stale: run on an earlier set-up\n");
}

bool WindowExports::writeStudyCsv(const QString& file, const QString& label, const StudyResults::Entry& e)
{
    const StudyRun& run = e.study.run;
    return files_.writeExport(file, tr("study CSV of the %1").arg(QString::fromStdString(run.axis)),
                              [&] { return label.toStdString() + studyCsvText(run.settings.parameter, run.points); });
}

void WindowExports::askAndExportPlots()
{
    const QString d = files_.askDirectory(tr("Export every plot as PNG and PDF"));
    if (!d.isEmpty()) window_.say(tr("%1 plot files written to %2").arg(exportPlots(d).size()).arg(d));
}

std::optional<QString> WindowExports::jointsLabel()
{
    // Nothing to export says why; a result of other inputs is exported only if the user says so,
    // labelled as such in its first line (the CSV readers skip lines starting with #).
    const auto ik = window_.lastIk();
    if (!ik) {
        dialogs_.showError(parent_, tr("Export joints CSV"), tr("There is no IK to export: solve the IK first (F5)."));
        return std::nullopt;
    }
    std::string why;
    if (ikMatchesProject(*ik, doc_.project(), &why)) return QString();
    if (!dialogs_.ask(parent_, tr("Export joints CSV"), tr("The IK on screen is not of this path and robot (%1). Export it anyway, "
                                                          "marked as stale?").arg(QString::fromStdString(why))))
        return std::nullopt;
    return tr("# stale: the IK of another set-up (%1)\n").arg(QString::fromStdString(why));
}

std::optional<QString> WindowExports::planLabel(const PlanRun* run)
{
    if (!run) {
        dialogs_.showError(parent_, tr("Export plan CSV"), tr("There is no plan of %1 to export: plan first (F6).")
                                                             .arg(QString::fromStdString(doc_.project().active().title())));
        return std::nullopt;
    }
    // A solve that did not succeed is exported only if the user says so, marked in its first line
    // (the CLI writes it as NAME.failed.csv; the window wrote it unmarked, as if a plan).
    QString label;
    const PlanResult& r = run->result;
    if (!r.usable()) {
        // A cancelled run is marked so, as the CLI names its file NAME.cancelled.csv; its message
        // starts with the word ("cancelled during outer iteration 2"): said once.
        const bool cancelled = r.status == PlanStatus::Cancelled;
        const QString status = QString::fromStdString(toString(r.status)), message = QString::fromStdString(r.message);
        const QString how = message.startsWith(status) ? message : status + " (" + message + ")";
        if (!dialogs_.ask(parent_, tr("Export plan CSV"), tr("The plan did not succeed: %1. Export its last iterate anyway, marked as "
                                                            "%2?").arg(how, cancelled ? tr("cancelled") : tr("failed"))))
            return std::nullopt;
        label = tr("# %1%2; the last iterate, not a plan\n").arg(cancelled ? QString() : tr("failed: "), how);
    }
    if (!window_.planStale()) return label;
    if (!dialogs_.ask(parent_, tr("Export plan CSV"), tr("The plan is stale: the set-up changed since it was planned. Export it anyway, "
                                                        "marked as stale?")))
        return std::nullopt;
    return label + tr("# stale: planned for an earlier set-up\n");
}

void WindowExports::refreshAnimationAction(QAction* a) const
{
    const QString missing = ffmpegMissingNote();
    a->setText(missing.isEmpty() ? tr("Export &animation (PNG frames, MP4, GIF)...")
                                 : tr("Export &animation (PNG frames; no ffmpeg for MP4/GIF)..."));
    a->setStatusTip(missing.isEmpty() ? tr("The robot moving along the plan, in real time, as PNG frames and video (ffmpeg)")
                                      : tr("The robot moving along the plan as PNG frames: %1").arg(missing));
}

QString WindowExports::stem() const
{
    // The project's name when it has its own, else the built-in case it started from.
    const Project& p = doc_.project();
    return ProjectFiles::fileStem(QString::fromStdString(namesItself(p) ? p.name : activeCaseName(p)));
}

QString WindowExports::fileName(const QString& what) const { return stem() + "-" + what + ".csv"; }

void WindowExports::askAndExportAnimation()
{
    // What is animated: the plan on screen (asked first when stale), else the IK path it shows.
    const auto run = window_.shownRun();
    const QString title = tr("Export animation");
    if (run && window_.planStale() &&
        !dialogs_.ask(parent_, title, tr("The plan is stale: the set-up changed since it was planned. Animate it anyway?")))
        return;
    const auto ik = window_.lastIk();
    if (!run && !(ik && hasIkPath(doc_.project()) && ikMatchesProject(*ik, doc_.project()))) {
        dialogs_.showError(parent_, title,
                           hasIkPath(doc_.project()) ? tr("There is nothing to animate: solve the IK (F5) or plan (F6) first.")
                                                     : tr("There is nothing to animate: plan first (F6)."));
        return;
    }
    if (animationDefaults_.directory.isEmpty())
        animationDefaults_.directory = doc_.fileName().isEmpty() ? QDir::homePath() : QFileInfo(doc_.fileName()).absolutePath();
    animationDefaults_.stem = stem() + (run ? "-" + QString::fromStdString(solverLabel(*run)) : QString("-ik")) + "-animation";
    const auto settings = dialogs_.animationSettings(parent_, animationDefaults_, run ? run->travelTime : 0.0);
    if (!settings) return;
    animationDefaults_ = *settings;
    const AnimationResult r = exportAnimation(*settings);
    if (!r.ok) dialogs_.showError(parent_, title, r.message);
}

AnimationResult WindowExports::exportAnimation(const AnimationSettings& settings)
{
    const auto run = window_.shownRun();
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const auto ik = run ? nullptr : window_.lastIk();  // without a plan, the IK path is animated
    const AnimationResult r = gui::exportAnimation(window_.activeRobot(), doc_.project(), run.get(), ik.get(), settings);
    QApplication::restoreOverrideCursor();
    window_.redrawAtPlayer();  // the robot where the player had it
    window_.say(r.ok ? tr("Animation: %1").arg(r.message) : tr("Animation not written: %1").arg(r.message));
    return r;
}

bool WindowExports::exportJointsCsv(const QString& file)
{
    const auto label = jointsLabel();
    return label && writeJointsCsv(file, *label, *window_.lastIk());
}

bool WindowExports::writeJointsCsv(const QString& file, const QString& label, const IkRun& ik)
{
    return files_.writeExport(file, tr("joints CSV"), [&] { return label.toStdString() + jointCsvText(ik.path, ik.result); });
}

bool WindowExports::exportPlanCsv(const QString& file)
{
    const auto run = window_.shownRun();
    const auto label = planLabel(run.get());
    return label && writePlanCsv(file, *label, *run);
}

bool WindowExports::writePlanCsv(const QString& file, const QString& label, const PlanRun& run)
{
    const QString what = run.result.usable()                          ? tr("plan CSV")
                         : run.result.status == PlanStatus::Cancelled ? tr("plan CSV of a cancelled solve (its last iterate)")
                                                                      : tr("plan CSV of a failed solve (its last iterate)");
    return files_.writeExport(file, what, [&] { return label.toStdString() + planCsvText(doc_.project(), run); });
}

QStringList WindowExports::exportPlots(const QString& dir)
{
    QStringList files;
    QDir().mkpath(dir);
    // The active robot's plots only: the others' keep their last results off screen.
    const QStringList shown = window_.activeRobot().plotTabs();
    for (widgets::PlotPanel* p : plots_.panels()) {
        if (!shown.contains(p->title()) || !p->hasData()) continue;  // an empty plot's file showed its hint alone
        const QString base = QDir(dir).filePath(p->shownTitle().toLower().replace(' ', '-'));
        if (p->exportPng(base + ".png")) files << base + ".png";
        if (p->exportPdf(base + ".pdf")) files << base + ".pdf";
    }
    return files;
}

}  // namespace variplan::gui
