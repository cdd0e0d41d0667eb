#include "RunStatusBar.h"

#include "StatusSummary.h"

#include <QLabel>
#include <QProgressBar>
#include <QStatusBar>
#include <QTimer>
#include <algorithm>

namespace variplan::gui {

RunStatusBar::RunStatusBar(QStatusBar* bar, RunController& runs, QObject* parent) : QObject(parent), runs_(runs)
{
    progress_ = new QProgressBar;
    progress_->setMaximumWidth(220);
    elapsed_ = new QLabel;
    elapsed_->setObjectName("elapsed");
    // A fixed size: a label whose text changes on every tick would otherwise lay the whole window
    // out again each time (measured: ~0.5 ms of the GUI thread per tick during a run).
    elapsed_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    elapsed_->setFixedSize(elapsed_->fontMetrics().horizontalAdvance(QStringLiteral("000000.00 s")) + 8, elapsed_->sizeHint().height());
    summary_ = new StatusSummary(tr("Ready"));
    summary_->setObjectName("runSummary");
    validation_ = new QLabel;
    validation_->setStyleSheet("color: #b00020;");
    validation_->setObjectName("validationStatus");
    cursor_ = new QLabel;
    cursor_->setObjectName("cursorPosition");
    cursor_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    cursor_->setFixedWidth(cursor_->fontMetrics().horizontalAdvance(QStringLiteral("x -00000.0 mm, y -00000.0 mm")) + 8);
    // Long lines are cut, never drawn over each other.
    summary_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    validation_->setMaximumWidth(520);
    bar->addWidget(summary_, 1);
    bar->addPermanentWidget(cursor_);
    bar->addPermanentWidget(validation_);
    bar->addPermanentWidget(elapsed_);
    bar->addPermanentWidget(progress_);

    // The elapsed time of the run going on, whatever kind it is (not the last one's).
    ticker_ = new QTimer(this);
    ticker_->setInterval(250);
    connect(ticker_, &QTimer::timeout, this, &RunStatusBar::showElapsed);
    connect(&runs_, &RunController::started, this, [this](RunController::Kind kind, const QString& what) {
        clock_.start();
        runOffScreen_ = false;
        showElapsed();
        ticker_->start();
        summary_->setText(what + "...");
        // An IK run counts its points from the first batch on; the others show a busy bar (its
        // animation repaints continuously, so not while the IK workers need every core).
        if (kind == RunController::Kind::Ik) {
            progress_->setRange(0, std::max(1, progress_->maximum()));
            progress_->setValue(0);
        } else {
            progress_->setRange(0, 0);
        }
    });
    connect(&runs_, &RunController::ikPoints, this, [this](const LiveIkBatch& b) {
        progress_->setRange(0, static_cast<int>(b.total));
        progress_->setValue(static_cast<int>(b.solved));
        showElapsed();
    });
    connect(&runs_, &RunController::planProgress, this, [this](const std::vector<PlanProgress>& r) {
        const PlanProgress& last = r.back();
        const QString who = last.solver == PlanProgress::Solver::Ipopt           ? tr("Ipopt")
                            : last.solver == PlanProgress::Solver::InteriorPoint ? tr("interior point")
                            : last.coarseIntervals > 0 ? tr("AL, continuation at N = %1").arg(last.coarseIntervals)
                                                       : tr("AL");
        // Under another robot, the line says whose run it is ("AL: iteration 1239" read as the PKM's).
        const QString whose = runOffScreen_ && !runRobot_.isEmpty() ? runRobot_ + tr(" (not on screen), ") : QString();
        summary_->setText(whose + tr("%1: iteration %2, objective %3, violation %4")
                              .arg(who).arg(last.inner)
                              .arg(last.objective, 0, 'g', 8).arg(std::max(last.equalityViolation, last.inequalityViolation), 0, 'e', 1));
        showElapsed();
    });
    connect(&runs_, &RunController::finished, this, [this](RunController::Kind kind, bool cancelled, const QString& error) {
        ticker_->stop();
        // Full when the run ended; empty when it was cancelled or failed (nothing finished), or when
        // its robot is no longer the one on screen.
        progress_->setRange(0, 1);
        progress_->setValue(1);
        if (runOffScreen_ || cancelled || !error.isEmpty()) progress_->reset();  // no "0 %" of a run that stopped
        runOffScreen_ = false;
        showElapsed();
        if (!error.isEmpty()) summary_->setText(tr("Run failed: %1").arg(error));
        else if (kind == RunController::Kind::Study) return;  // the StudyController says what it kept
        else if (cancelled && kind != RunController::Kind::Ik && kind != RunController::Kind::Plan)
            summary_->setText(tr("Cancelled: partial results shown"));
        else if (kind == RunController::Kind::SpeedUp) summary_->setText(tr("Speed-up measured (every repeat plotted)"));
    });
}

void RunStatusBar::setValidation(const QString& issue)
{
    // Cut to the room it has with "..." where it is cut (it was clipped mid-word), whole in its tooltip.
    const QString whole = issue.isEmpty() ? QString() : tr("Cannot run: %1").arg(issue);
    validation_->setToolTip(whole);
    validation_->setText(validation_->fontMetrics().elidedText(whole, Qt::ElideRight, validation_->maximumWidth() - 4));
}

void RunStatusBar::showCursor(QPointF world)
{
    cursor_->setText(tr("x %1 mm, y %2 mm").arg(world.x() * 1e3, 0, 'f', 1).arg(world.y() * 1e3, 0, 'f', 1));
}

void RunStatusBar::clearCursor() { cursor_->clear(); }

void RunStatusBar::expectIkPoints(int points) { progress_->setRange(0, std::max(1, points)); }

void RunStatusBar::clearReadouts()
{
    cursor_->clear();
    elapsed_->clear();
    if (runs_.isRunning()) runOffScreen_ = true;  // busy while it goes on, empty when it ends
    else progress_->reset();
}

void RunStatusBar::showElapsed() { elapsed_->setText(tr("%1 s").arg(clock_.isValid() ? clock_.elapsed() / 1000.0 : 0.0, 0, 'f', 2)); }

}  // namespace variplan::gui
