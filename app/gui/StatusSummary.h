#pragma once
// The status line's summary of the last run ("Ipopt optimal: T = 1.1195 s, work ..., 0.47 s"): as
// long as the run has things to say, and cut at the status bar's width beside the cursor read-out,
// the validation and the progress bar. The whole line is its tooltip, and it is elided with "..."
// where it is cut, so a cut line says so. While it is the plan's own line (setPlanText), it carries
// the plan's stale mark when the set-up has changed since (setPlanStale), cut in the middle then so the
// mark at its end stays visible; any other message drops it.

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

protected:
    void resizeEvent(QResizeEvent* event) override;

private:
    void showElided();
    QString full_;
    bool aboutPlan_ = false, stale_ = false;
};

}  // namespace variplan::gui
