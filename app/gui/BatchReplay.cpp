#include "BatchReplay.h"

#include "ArmCanvas.h"
#include "IkPointColours.h"
#include "WorkerColours.h"

#include <QSpinBox>

namespace variplan::gui {

BatchReplay::BatchReplay(widgets::ArmCanvas* canvas, QObject* parent) : QObject(parent), canvas_(canvas)
{
    pace_ = new QSpinBox;
    pace_->setObjectName("replayPace");
    pace_->setRange(1, 1000);
    pace_->setValue(10);
    pace_->setSuffix(tr(" batches/s"));
    pace_->setToolTip(tr("Pace of Run > Replay last IK batches (a replay of the recorded batches, not a solve)"));
    connect(&timer_, &QTimer::timeout, this, &BatchReplay::tick);
}

void BatchReplay::clear() { log_.clear(); }

void BatchReplay::record(const LiveIkBatch& b)
{
    log_.indices.insert(log_.indices.end(), b.indices.begin(), b.indices.end());
    for (int size : b.batchSizes) log_.ends.push_back((log_.ends.empty() ? 0 : log_.ends.back()) + static_cast<std::size_t>(size));
}

void BatchReplay::start(std::shared_ptr<const IkRun> run)
{
    if (!run || log_.ends.empty()) return;
    run_ = std::move(run);
    playing_ = log_;
    next_ = 0;
    due_ = 0.0;
    canvas_->pointColours().fill(kNotSolvedColour);
    canvas_->refreshPointColours();
    timer_.start(40);
    emit started();
}

void BatchReplay::stop()
{
    if (!timer_.isActive()) return;
    timer_.stop();
    // The status line said "k of n" as if it went on.
    emit status(tr("Replay stopped at %1 of %2 recorded batches (not a solve)").arg(next_).arg(playing_.batches()));
    emit finished();
}

void BatchReplay::tick()
{
    // Replays the solver's recorded batches at the chosen pace (batches per second).
    due_ += pace_->value() * timer_.interval() / 1000.0;
    QVector<QRgb>& colours = canvas_->pointColours();
    const std::size_t first = playing_.begin(next_);
    for (; due_ >= 1.0 && next_ < playing_.batches(); due_ -= 1.0, ++next_)
        for (std::size_t k = playing_.begin(next_); k < playing_.ends[next_]; ++k) {
            const int i = playing_.indices[k];
            if (i < colours.size() && static_cast<std::size_t>(i) < run_->result.points.size())
                colours[i] = workerColour(run_->result.points[static_cast<std::size_t>(i)].worker);
        }
    canvas_->pointsRecoloured(playing_.indices, first, playing_.begin(next_));
    if (next_ < playing_.batches()) {
        emit status(tr("Replay of the recorded batches (not a solve): %1 of %2").arg(next_).arg(playing_.batches()));
        return;
    }
    // Its last batch painted: "n of n" would read as if it went on.
    timer_.stop();
    emit status(tr("Replay done: all %1 recorded batches shown (not a solve); the points are coloured as before").arg(playing_.batches()));
    emit finished();
}

}  // namespace variplan::gui
