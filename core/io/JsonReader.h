#pragma once
// Typed, validating access to a JSON object that knows its own dotted path, so every error names
// the field ("robot.links[2].mass: expected a number"). Unknown keys are reported too: a typo in a
// scenario file must not be silently ignored.

#include <QJsonArray>
#include <QJsonObject>
#include <set>
#include <stdexcept>
#include <string>

namespace variplan {

class JsonReader {
public:
    JsonReader(const QJsonObject& object, std::string path);

    bool has(const char* key) const;
    double number(const char* key) const;                         ///< required
    double number(const char* key, double fallback) const;        ///< optional
    double positive(const char* key, double fallback) const;      ///< optional, > 0
    int integer(const char* key, int fallback, int min, int max) const;
    bool boolean(const char* key, bool fallback) const;
    std::string string(const char* key) const;
    std::string string(const char* key, const std::string& fallback) const;
    QJsonArray array(const char* key) const;
    JsonReader object(const char* key) const;       ///< required
    JsonReader objectOrEmpty(const char* key) const;
    /// [x, y] pair of numbers.
    std::pair<double, double> pair(const char* key) const;

    std::string field(const char* key) const { return path_.empty() ? key : path_ + "." + key; }
    [[noreturn]] void fail(const char* key, const std::string& message) const;
    /// Throws if the object holds a key that was never asked for.
    void rejectUnknownKeys() const;

private:
    QJsonValue value(const char* key) const;
    QJsonObject object_;
    std::string path_;
    mutable std::set<std::string> seen_;
};

/// Thrown by JsonReader; Scenario wraps it into a ScenarioError with the file name.
class JsonFieldError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace variplan
