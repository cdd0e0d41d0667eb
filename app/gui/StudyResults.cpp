#include "StudyResults.h"

#include "project/SavedPlans.h"
#include "studies/SavedStudies.h"

#include <algorithm>

namespace variplan::gui {

void StudyResults::begin(const Project& inputs, const StudySettings& settings, const std::string& axis)
{
    Entry e;
    e.study.inputs = inputs;
    e.study.inputs.results = {};
    e.study.run.robot = inputs.activeKind();
    e.study.run.settings = settings;
    e.study.run.axis = axis;
    e.fingerprint = studyInputsFingerprint(e.study.inputs, e.study.run.robot, settings);
    running_ = std::move(e);
    runningPoints_.assign(settings.values.size(), std::nullopt);
}

void StudyResults::add(const std::vector<StudySample>& samples)
{
    if (!running_) return;
    for (const StudySample& s : samples)
        if (s.index >= 0 && static_cast<std::size_t>(s.index) < runningPoints_.size()) runningPoints_[static_cast<std::size_t>(s.index)] = s.point;
    std::vector<StudyPoint>& points = running_->study.run.points;
    points.clear();
    for (const auto& p : runningPoints_)
        if (p) points.push_back(*p);
}

const StudyResults::Entry* StudyResults::finish(bool cancelled)
{
    if (!running_) return nullptr;
    Entry e = std::move(*running_);
    running_.reset();
    runningPoints_.clear();
    if (e.study.run.points.empty()) return nullptr;
    e.study.run.cancelled = cancelled || e.study.run.points.size() < e.study.run.settings.values.size();
    std::erase_if(kept_, [&](const Entry& k) { return k.study.run.robot == e.study.run.robot && k.timeWeight() == e.timeWeight(); });
    kept_.push_back(std::move(e));
    return &kept_.back();
}

const StudyResults::Entry* StudyResults::find(const std::string& robot, bool timeWeight) const
{
    for (const Entry& e : kept_)
        if (e.study.run.robot == robot && e.timeWeight() == timeWeight) return &e;
    return nullptr;
}

StudySettings StudyResults::lastSettings(const std::string& robot) const
{
    for (auto it = kept_.rbegin(); it != kept_.rend(); ++it)
        if (it->study.run.robot == robot) return it->study.run.settings;
    return StudySettings{};
}

std::vector<SavedStudy> StudyResults::toSave() const
{
    std::vector<SavedStudy> out;
    for (const Entry& e : kept_) out.push_back(e.study);
    return out;
}

void StudyResults::restore(const Project& project)
{
    clear();
    for (SavedStudy& s : savedStudies(project)) {
        Entry e{std::move(s), {}};
        e.fingerprint = studyInputsFingerprint(e.study.inputs, e.study.run.robot, e.study.run.settings);
        std::erase_if(kept_, [&](const Entry& k) { return k.study.run.robot == e.study.run.robot && k.timeWeight() == e.timeWeight(); });
        kept_.push_back(std::move(e));
    }
}

void StudyResults::clear()
{
    kept_.clear();
    running_.reset();
    runningPoints_.clear();
}

}  // namespace variplan::gui
