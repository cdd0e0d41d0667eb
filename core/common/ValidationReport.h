#pragma once
// Every problem of a document at once, each keyed by its field's JSON path (e.g.
// "robot.links[1].length"), so an editor can mark the right widget and a loader can list them all.
// The throwing validate() functions of the model are built on the same collectors.

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace variplan {

/// A number as an issue's message gives it: four significant digits (0.2154, 89.75, 1e+308), where
/// std::to_string wrote "10.000000".
inline std::string issueNumber(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", v);
    return text;
}

struct FieldIssue {
    std::string key;      ///< JSON path of the field, e.g. "robot.links[1].length"
    std::string message;  ///< whole sentence naming the field, e.g. "links[1].length must be > 0 m"
};

class ValidationReport {
public:
    void add(std::string key, std::string message) { issues_.push_back({std::move(key), std::move(message)}); }
    /// Adds another report's issues with `prefix` before their keys and messages' field names.
    void merge(const ValidationReport& other, const std::string& prefix)
    {
        for (const FieldIssue& i : other.issues_) add(prefix + i.key, prefix + i.message);
    }

    bool ok() const { return issues_.empty(); }
    const std::vector<FieldIssue>& issues() const { return issues_; }
    /// The first issue whose key is `key` or lies below it ("robot.links" matches "robot.links[1].mass").
    const FieldIssue* find(const std::string& key) const
    {
        for (const FieldIssue& i : issues_)
            if (i.key == key || (i.key.rfind(key, 0) == 0 && (i.key[key.size()] == '.' || i.key[key.size()] == '[')))
                return &i;
        return nullptr;
    }
    /// The first issue about the field `key` itself or about a field it belongs to (an issue on
    /// "weights.U" covers "weights.U[0]"): what an editor marks at that field.
    const FieldIssue* covering(const std::string& key) const
    {
        for (const FieldIssue& i : issues_)
            if (key == i.key || (key.rfind(i.key, 0) == 0 && (key[i.key.size()] == '.' || key[i.key.size()] == '[')))
                return &i;
        return nullptr;
    }
    /// All messages, one per line.
    std::string text() const
    {
        std::string out;
        for (const FieldIssue& i : issues_) out += (out.empty() ? "" : "\n") + i.message;
        return out;
    }
    /// Throws std::invalid_argument with the first message (the model's validate() contract).
    void throwIfAny() const
    {
        if (!issues_.empty()) throw std::invalid_argument(issues_.front().message);
    }

    /// Runs a throwing check (an options struct's validate()) whose message starts with its field's
    /// key ("seed.decrement_factor must be > 1"), recording it under prefix + key.
    template <class Check>
    void addThrown(const std::string& prefix, Check&& check)
    {
        try {
            check();
        } catch (const std::invalid_argument& e) {
            const std::string m = e.what();
            add(prefix + m.substr(0, m.find_first_of(" :")), prefix + m);
        }
    }

private:
    std::vector<FieldIssue> issues_;
};

}  // namespace variplan
