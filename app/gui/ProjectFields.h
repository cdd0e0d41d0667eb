#pragma once
// A scalar field the window edits, described once: its key in the project document (the JSON path
// the core's validation uses), label, shown unit and scale, help, and how to read and write it on a
// Project. The editors are built from tables of these (each robot's in its own files under robots/,
// the planner's here), so a field's name, unit and checks are the same in the file, the CLI's
// messages and the window.

#include "FieldForm.h"
#include "project/Project.h"

#include <QObject>
#include <algorithm>
#include <functional>
#include <limits>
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
                using T = std::remove_reference_t<decltype(target)>;
                if constexpr (std::is_integral_v<T>) {
                    // A count beyond an int is stored as the nearest int (the cast was undefined: 2e12
                    // showed as -2147483648 beside "must be >= 1"); the validation's range then says
                    // what is allowed, and a saved file reads it back (its counts are read as ints).
                    const double lo = std::max<double>(static_cast<double>(std::numeric_limits<T>::lowest()), std::numeric_limits<int>::min());
                    const double hi = std::min<double>(static_cast<double>(std::numeric_limits<T>::max()), std::numeric_limits<int>::max());
                    // A negative count held unsigned: the largest int, which every count's range
                    // refuses (stored as 0 it read as "the points as drawn": accepted, unmarked).
                    target = static_cast<T>(std::is_unsigned_v<T> && v < 0.0 ? hi : std::clamp(v, lo, hi));
                } else {
                    target = static_cast<T>(v);
                }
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
