#include "PlanResults.h"

#include <QCoreApplication>
#include <algorithm>

namespace variplan::gui {

int PlanResults::planCount(const std::string& robot) const
{
    const OfRobot* r = of(robot);
    return r ? static_cast<int>(r->plans.size()) : 0;
}

const PlanResults::OfRobot* PlanResults::of(const std::string& robot) const
{
    const auto it = robots_.find(robot);
    return it == robots_.end() ? nullptr : &it->second;
}

PlanResults::Arrival PlanResults::add(std::shared_ptr<const PlanRun> run, bool ofCompare)
{
    // A run started before clear() (File > Open or New replaced the project): of no inputs held.
    if (!pending_) return Arrival::Refused;
    OfRobot& r = robots_[run->robot];
    const std::string fingerprint = r.inputs == pending_ ? r.fingerprint : inputsFingerprint(*pending_, run->robot);
    // A run of inputs an undo has left since it started adds to their set, brought back from the
    // earlier ones (a Compare's three plans arrived one by one into three sets, and Redo found one).
    if (fingerprint != r.fingerprint) bringBack(run->robot, fingerprint);
    // A cancelled run replaces no finished plan (measured: a finished plan, then a Compare cancelled
    // in its AL, left the canvas and the exports on the AL's cancelled last iterate).
    if (run->result.status == PlanStatus::Cancelled && !r.plans.empty()) {
        const bool sameInputs = fingerprint == r.fingerprint;
        const auto finished = [](const auto& entry) { return entry.second->result.usable(); };
        const auto own = r.plans.find(run->solver);
        if (sameInputs ? own != r.plans.end() && own->second->result.usable() : std::any_of(r.plans.begin(), r.plans.end(), finished))
            return Arrival::FinishedKept;
    }
    // Plans of other inputs than the ones held go (a Compare's three share theirs): a robot's plans
    // are always of one set of inputs, the ones a save writes them with and the stale mark compares
    // against (kept, an AL plan of N = 30 was saved beside an Ipopt plan of N = 200 as if of N = 200,
    // and refused when the file was opened again). They are kept among the earlier sets.
    if (r.inputs != pending_) {
        if (fingerprint != r.fingerprint) {
            if (!r.plans.empty()) keepEarlier(run->robot, r);  // for an undo back to them (recall)
            r.plans.clear();
            r.latest.reset();
            r.compared = false;
        }
        r.inputs = pending_;
        r.fingerprint = fingerprint;
    }
    r.plans[run->solver] = run;
    r.latest = run;
    // Compare: Ipopt comes last. The AL's plan of the same inputs is the one shown (plots, canvas,
    // export), Ipopt's dashed over its plots as the reference, the three in the table.
    const auto al = last(run->robot, PlannerKind::AugmentedLagrangian), ipm = last(run->robot, PlannerKind::InteriorPoint);
    r.compared = ofCompare && run->solver == PlannerKind::Ipopt && al && (ipm || al->alongPath());
    if (r.compared) r.latest = al;
    return Arrival::Held;
}

std::shared_ptr<const PlanRun> PlanResults::last(const std::string& robot, PlannerKind solver) const
{
    const OfRobot* r = of(robot);
    if (!r) return nullptr;
    const auto it = r->plans.find(solver);
    return it == r->plans.end() ? nullptr : it->second;
}

std::shared_ptr<const PlanRun> PlanResults::shownFor(const std::string& robot) const
{
    const OfRobot* r = of(robot);
    return r ? r->latest : nullptr;
}

bool PlanResults::compared(const std::string& robot) const
{
    const OfRobot* r = of(robot);
    const auto al = last(robot, PlannerKind::AugmentedLagrangian);
    return r && r->compared && al && (last(robot, PlannerKind::InteriorPoint) || al->alongPath()) && last(robot, PlannerKind::Ipopt);
}

bool PlanResults::staleAgainst(const std::string& robot, const std::string& now) const
{
    const OfRobot* r = of(robot);
    return r && now != r->fingerprint;
}

void PlanResults::keepEarlier(const std::string& robot, OfRobot set)
{
    std::vector<OfRobot>& sets = earlier_[robot];
    std::erase_if(sets, [&](const OfRobot& s) { return s.fingerprint == set.fingerprint; });
    sets.push_back(std::move(set));
    if (sets.size() > kEarlierSets) sets.erase(sets.begin());
}

bool PlanResults::recall(const std::string& robot, const std::string& now)
{
    const auto current = robots_.find(robot);
    if (current != robots_.end() && current->second.fingerprint == now) return false;  // held already
    return bringBack(robot, now);
}

bool PlanResults::bringBack(const std::string& robot, const std::string& fingerprint)
{
    const auto found = earlier_.find(robot);
    if (found == earlier_.end()) return false;
    std::vector<OfRobot>& sets = found->second;
    const auto it = std::find_if(sets.begin(), sets.end(), [&](const OfRobot& s) { return s.fingerprint == fingerprint; });
    if (it == sets.end()) return false;
    OfRobot back = std::move(*it);
    sets.erase(it);
    OfRobot& held = robots_[robot];  // (assigned in place: a reference to it stays valid)
    if (!held.plans.empty()) keepEarlier(robot, std::move(held));
    held = std::move(back);
    return true;
}

std::vector<SavedPlans> PlanResults::toSave() const
{
    std::vector<SavedPlans> out;
    for (const auto& [robot, r] : robots_) {
        if (r.plans.empty() || !r.inputs) continue;
        SavedPlans saved;
        saved.inputs = *r.inputs;
        saved.inputs.activate(robot);  // the inputs of this robot's plans
        saved.compared = r.compared;
        for (const auto& [solver, run] : r.plans) {
            if (run == r.latest) saved.shown = static_cast<int>(saved.runs.size());
            saved.runs.push_back({run->robot, solver, run->result});
        }
        out.push_back(std::move(saved));
    }
    return out;
}

int PlanResults::restore(const std::vector<SavedPlans>& groups, const std::string& folder, QStringList& failed)
{
    clear();
    int count = 0;
    for (const SavedPlans& saved : groups) {
        if (saved.empty()) continue;
        // Rebuilt from the inputs they were planned from (a path file relative to the project's folder found there).
        auto inputs = std::make_shared<Project>(saved.inputs);
        if (!folder.empty())
            for (auto& c : inputs->cases()) c->setBaseDirectory(folder);
        std::vector<std::shared_ptr<const PlanRun>> restored;
        for (const SavedPlan& s : saved.runs) {
            try {
                Project of = *inputs;
                of.activate(s.robot);
                restored.push_back(std::make_shared<const PlanRun>(restorePlan(of, s.solver, s.result)));
                OfRobot& r = robots_[s.robot];
                r.plans[s.solver] = restored.back();
                if (!r.inputs) {
                    r.inputs = inputs;
                    r.fingerprint = inputsFingerprint(*inputs, s.robot);
                    r.compared = saved.compared;
                }
                ++count;
            } catch (const std::exception& e) {
                failed << QCoreApplication::translate("PlanResults", "%1 plan: %2").arg(QString::fromStdString(toString(s.solver)), QString::fromUtf8(e.what()));
                restored.push_back(nullptr);
            }
        }
        // The one the window showed, else the last that was rebuilt.
        std::shared_ptr<const PlanRun> shown;
        if (saved.shown >= 0 && restored[static_cast<std::size_t>(saved.shown)]) shown = restored[static_cast<std::size_t>(saved.shown)];
        for (auto it = restored.rbegin(); !shown && it != restored.rend(); ++it) shown = *it;
        if (shown) robots_[shown->robot].latest = shown;
    }
    return count;
}

void PlanResults::clear()
{
    robots_.clear();
    earlier_.clear();
    pending_.reset();
}

}  // namespace variplan::gui
