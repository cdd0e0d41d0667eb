#include "PlanResults.h"

#include <QCoreApplication>

namespace variplan::gui {

void PlanResults::add(std::shared_ptr<const PlanRun> run, bool ofCompare)
{
    plans_[run->solver] = run;
    latest_ = run;
    if (pending_) inputs_ = pending_;
    fingerprint_ = inputs_ ? inputsFingerprint(*inputs_) : std::string();
    // Compare: Ipopt comes last. The AL's plan of the same inputs is the one shown (plots, canvas,
    // export), Ipopt's dashed over its plots as the reference, the three in the table.
    const auto al = last(PlannerKind::AugmentedLagrangian), ipm = last(PlannerKind::InteriorPoint);
    compared_ = ofCompare && run->solver == PlannerKind::Ipopt && al && ipm && al->robot == run->robot && ipm->robot == run->robot;
    if (compared_) latest_ = al;
}

std::shared_ptr<const PlanRun> PlanResults::last(PlannerKind solver) const
{
    const auto it = plans_.find(solver);
    return it == plans_.end() ? nullptr : it->second;
}

std::shared_ptr<const PlanRun> PlanResults::shownFor(const std::string& robot) const
{
    if (latest_ && latest_->robot == robot) return latest_;
    for (const auto& [solver, run] : plans_)
        if (run->robot == robot) return run;
    return nullptr;
}

bool PlanResults::compared() const
{
    return compared_ && last(PlannerKind::AugmentedLagrangian) && last(PlannerKind::InteriorPoint) && last(PlannerKind::Ipopt);
}

SavedPlans PlanResults::toSave() const
{
    SavedPlans saved;
    if (plans_.empty() || !inputs_) return saved;
    saved.inputs = *inputs_;
    saved.compared = compared_;
    for (const auto& [solver, run] : plans_) {
        if (run == latest_) saved.shown = static_cast<int>(saved.runs.size());
        saved.runs.push_back({run->robot, solver, run->result});
    }
    return saved;
}

int PlanResults::restore(const SavedPlans& saved, const std::string& folder, QStringList& failed)
{
    clear();
    if (saved.empty()) return 0;
    // Rebuilt from the inputs they were planned from (a path file relative to the project's folder found there).
    Project inputs = saved.inputs;
    if (!folder.empty())
        for (auto& c : inputs.cases()) c->setBaseDirectory(folder);
    std::vector<std::shared_ptr<const PlanRun>> restored;
    for (const SavedPlan& s : saved.runs) {
        try {
            Project of = inputs;
            of.activate(s.robot);
            restored.push_back(std::make_shared<const PlanRun>(restorePlan(of, s.solver, s.result)));
            plans_[s.solver] = restored.back();
        } catch (const std::exception& e) {
            failed << QCoreApplication::translate("PlanResults", "%1 plan: %2").arg(QString::fromStdString(toString(s.solver)), QString::fromUtf8(e.what()));
            restored.push_back(nullptr);
        }
    }
    if (saved.shown >= 0 && restored[static_cast<std::size_t>(saved.shown)]) latest_ = restored[static_cast<std::size_t>(saved.shown)];
    for (auto it = restored.rbegin(); !latest_ && it != restored.rend(); ++it) latest_ = *it;
    if (!latest_) {
        plans_.clear();
        return 0;
    }
    inputs_ = std::make_shared<const Project>(inputs);
    fingerprint_ = inputsFingerprint(inputs);
    compared_ = saved.compared;
    return static_cast<int>(restored.size()) - static_cast<int>(failed.size());
}

void PlanResults::clear()
{
    plans_.clear();
    latest_.reset();
    inputs_.reset();
    pending_.reset();
    fingerprint_.clear();
    compared_ = false;
}

}  // namespace variplan::gui
