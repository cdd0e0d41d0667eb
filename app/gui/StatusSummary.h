#pragma once
// The status line's summary of the last run ("Ipopt optimal: T = 1.1195 s, work ..., 0.47 s"): as
// long as the run has things to say, and cut at the status bar's width beside the cursor read-out,
// the validation and the progress bar. The whole line is its tooltip, and it is elided with "..."
// where it is cut, so a cut line says so. While it is the plan's own line (setPlanText), it carries
// the plan's stale mark when the set-up has changed since (setPlanStale): the line is cut before the
// mark so the mark stays visible; any other message drops it. A line is cut between words, never
// inside a number ("T = 1.1…95 s" read as another time).

#include <QLabel>

namespace variplan::gui {

class StatusSummary : public QLabel {
    Q_OBJECT
public:
    explicit StatusSummary(const QString& text, QWidget* parent = nullptr);
    /// The whole text (what text() returns); shown elided to the width, whole in the tooltip.
    void setText(const QString& text);
    /// The shown plan's line ("AL optimal: T = ..."): the one the stale mark goes on.
    void setPlanText(const QString& text);
    /// Marks the plan's line stale or current again (nothing while another message is shown).
    void setPlanStale(bool stale);
    QString text() const;
    /// What the label shows now: the text cut to its width.
    QString shownText() const { return QLabel::text(); }

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    void showElided();
    static QString staleMark();
    QString full_;
    bool aboutPlan_ = false, stale_ = false;
};

}  // namespace variplan::gui
