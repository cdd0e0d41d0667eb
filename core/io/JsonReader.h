#pragma once
// Typed, validating access to a JSON object that knows its own dotted path, so every error names
// the field ("robot.links[2].mass: expected a number"). Unknown keys are reported too: a typo in a
// scenario file must not be silently ignored.

#include "common/ValidationReport.h"

#include <QJsonArray>
#include <QJsonObject>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace variplan {

class JsonReader {
public:
    JsonReader(const QJsonObject& object, std::string path);

    bool has(const char* key) const;
    double number(const char* key) const;                         ///< required
    double number(const char* key, double fallback) const;        ///< optional
    double positive(const char* key, double fallback) const;      ///< optional, > 0
    int integer(const char* key, int fallback, int min, int max) const;
    /// An integer of any value an int holds, for fields whose range the settings' validation checks
    /// (planning.intervals, a passage's sample): a project keeps a count out of range as it keeps a
    /// negative length, and its load lists it with the other values' problems, where a range here
    /// refused the whole file (a broken count in a robot not run stopped every robot's load).
    int wholeNumber(const char* key, int fallback) const;
    bool boolean(const char* key, bool fallback) const;
    std::string string(const char* key) const;
    std::string string(const char* key, const std::string& fallback) const;
    QJsonArray array(const char* key) const;
    JsonReader object(const char* key) const;       ///< required
    JsonReader objectOrEmpty(const char* key) const;
    /// [x, y] pair of numbers.
    std::pair<double, double> pair(const char* key) const;
    /// The value itself, marked as read (undefined when absent): for fields of several shapes.
    QJsonValue raw(const char* key) const { return value(key); }

    std::string field(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
    [[noreturn]] void fail(const char* key, const std::string& message) const;
    /// Throws if the object holds a key that was never asked for.
    void rejectUnknownKeys() const;

private:
    QJsonValue value(const char* key) const;
    /// The value of an optional integer field, read as a double (nullopt when absent or not whole:
    /// the caller then takes its fallback).
    std::optional<double> integral(const char* key, int fallback) const;
    /// A wrong type or an out-of-range scalar: recorded by the active JsonIssueCollector (the load
    /// goes on with the default) or thrown when there is none.
    void scalarError(const char* key, const std::string& message) const;
    QJsonObject object_;
    std::string path_;
    mutable std::set<std::string> seen_;
};

/// Thrown by JsonReader; ArmScenario wraps it into a ScenarioError with the file name.
class JsonFieldError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// While one is alive on this thread, JsonReader records scalar type and range errors ("expected a
/// number", "must be in 2 .. 100000") and unknown fields here and goes on with the default, so a
/// file's problems are listed together, not one per attempt. Errors of structure (a missing object,
/// an array that is not one) still stop the load. A collector created while another is active
/// leaves the work to the outer one.
class JsonIssueCollector {
public:
    JsonIssueCollector();
    ~JsonIssueCollector();
    JsonIssueCollector(const JsonIssueCollector&) = delete;
    JsonIssueCollector& operator=(const JsonIssueCollector&) = delete;

    static JsonIssueCollector* active();
    /// How many issues the active collector holds (0 without one): a section read cleanly when the
    /// count did not move while it was read (value checks that would only repeat a type error's
    /// fallback, "length must be > 0" after "expected a number", wait for a clean section).
    static std::size_t recorded();
    void add(const std::string& message);
    /// Throws JsonFieldError with every recorded message, one per line (outermost collector only),
    /// and forgets them.
    void throwIfAny();
    /// Throws JsonFieldError with the recorded messages and then `stopping` (the error that ended
    /// the load); a nested collector rethrows `stopping` alone.
    [[noreturn]] void throwWith(const std::string& stopping) const;

    /// Nested documents (a robot's section of a project): their fields are recorded as "<section>.<field>".
    class Section {
    public:
        explicit Section(std::string prefix);
        ~Section();
        Section(const Section&) = delete;
        Section& operator=(const Section&) = delete;
    };

private:
    bool owner_ = false;
    mutable std::vector<std::string> messages_;
    std::vector<std::string> prefixes_;
};

/// A file's value checks (a model's collectIssues) beside its reading's issues: each message, its field
/// names after `prefix` ("robot."), recorded in the active collector so that every error is listed at
/// once (a scenario file listed only the first); without a collector, thrown together. The caller runs
/// a section's checks only when that section read cleanly (a type error's fallback is not the value
/// typed: "h_max must be >= h_min" beside "h_max: expected a number" named a value never given).
void recordValueIssues(const ValidationReport& report, const std::string& prefix);

/// Runs a whole document's reader under one collector: `read(issues)` ends with
/// issues.throwIfAny(), and an error that stops it comes out after the issues recorded before it.
template <class Read>
auto readCollectingIssues(Read&& read) -> decltype(read(std::declval<JsonIssueCollector&>()))
{
    JsonIssueCollector issues;
    try {
        return read(issues);
    } catch (const JsonFieldError& e) {
        issues.throwWith(e.what());
    }
}

/// Runs the reader of a nested document (a robot's section of a project) with its field names prefixed by
/// the section's key: recorded issues read "serial-arm.robot.links[1].length", a stopping error too.
template <class Read>
auto readSection(const std::string& section, Read&& read) -> decltype(read())
{
    const JsonIssueCollector::Section prefix(section + ".");
    try {
        return read();
    } catch (const std::exception& e) {
        throw JsonFieldError(section + "." + e.what());
    }
}

}  // namespace variplan
