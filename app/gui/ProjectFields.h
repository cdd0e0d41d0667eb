#pragma once
// A scalar field the window edits, described once: its key in the project document (the JSON path
// the core's validation uses), label, shown unit and scale, help, and how to read and write it on a
// Project. The editors are built from tables of these (each robot's in its own files under robots/,
// the planner's here), so a field's name, unit and checks are the same in the file, the CLI's
// messages and the window.

#include "FieldForm.h"
#include "project/Project.h"

#include <QObject>
#include <functional>
#include <numbers>
#include <type_traits>
#include <vector>

namespace variplan::gui {

struct ProjectField {
    widgets::FieldSpec spec;
    std::function<double(const Project&)> get;
    std::function<void(Project&, double)> set;
};

/// Display scales from SI.
inline constexpr double kShownMm = 1000.0;
inline constexpr double kShownDeg = 180.0 / std::numbers::pi;

/// A field read and written through a member path on the project (`access` returns a reference).
template <class Access>
ProjectField memberField(const char* key, const char* label, const char* unit, double scale, const char* help, Access access,
                         const char* siUnit = "", bool integer = false)
{
    return {{key, QObject::tr(label), unit, scale, QObject::tr(help), integer, siUnit},
            [access](const Project& p) { return static_cast<double>(access(const_cast<Project&>(p))); },
            [access](Project& p, double v) {
                auto& target = access(p);
                target = static_cast<std::remove_reference_t<decltype(target)>>(v);
            }};
}

/// A field that sets several numbers at once (all six leg limits, a weight times the identity).
inline ProjectField compoundField(const char* key, const char* label, const char* unit, const char* help,
                                  std::function<double(const Project&)> get, std::function<void(Project&, double)> set)
{
    return {{key, QObject::tr(label), unit, 1.0, QObject::tr(help), false, ""}, std::move(get), std::move(set)};
}

/// The AL's and Ipopt's options (the planner's, shared by every robot).
const std::vector<ProjectField>& solverFields();

}  // namespace variplan::gui
