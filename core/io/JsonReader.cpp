#include "io/JsonReader.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace variplan {

JsonReader::JsonReader(const QJsonObject& object, std::string path)
    : object_(object), path_(std::move(path))
{
}

QJsonValue JsonReader::value(const char* key) const
{
    seen_.insert(key);
    return object_.value(QLatin1String(key));
}

bool JsonReader::has(const char* key) const { return object_.contains(QLatin1String(key)); }

void JsonReader::fail(const char* key, const std::string& message) const
{
    throw JsonFieldError(field(key) + ": " + message);
}

void JsonReader::scalarError(const char* key, const std::string& message) const
{
    if (JsonIssueCollector* c = JsonIssueCollector::active()) c->add(field(key) + ": " + message);
    else fail(key, message);
}

namespace {
thread_local JsonIssueCollector* activeCollector = nullptr;
}

JsonIssueCollector::JsonIssueCollector()
{
    if (!activeCollector) {
        activeCollector = this;
        owner_ = true;
    }
}

JsonIssueCollector::~JsonIssueCollector()
{
    if (owner_) activeCollector = nullptr;
}

JsonIssueCollector* JsonIssueCollector::active() { return activeCollector; }

void JsonIssueCollector::add(const std::string& message)
{
    std::string prefix;
    for (const std::string& p : prefixes_) prefix += p;
    messages_.push_back(prefix + message);
}

void recordValueIssues(const ValidationReport& report, const std::string& prefix)
{
    if (report.ok()) return;
    ValidationReport prefixed;
    prefixed.merge(report, prefix);
    if (JsonIssueCollector* c = JsonIssueCollector::active())
        for (const FieldIssue& i : prefixed.issues()) c->add(i.message);
    else
        throw JsonFieldError(prefixed.text());
}

std::size_t JsonIssueCollector::recorded() { return activeCollector ? activeCollector->messages_.size() : 0; }


void JsonIssueCollector::throwIfAny()
{
    if (!owner_ || messages_.empty()) return;
    std::string all;
    for (const std::string& m : messages_) all += (all.empty() ? "" : "\n") + m;
    messages_.clear();
    throw JsonFieldError(all);
}

void JsonIssueCollector::throwWith(const std::string& stopping) const
{
    if (owner_) {
        std::string all;
        for (const std::string& m : messages_) all += m + "\n";
        throw JsonFieldError(all + stopping);
    }
    throw JsonFieldError(stopping);
}

JsonIssueCollector::Section::Section(std::string prefix)
{
    if (activeCollector) activeCollector->prefixes_.push_back(std::move(prefix));
}

JsonIssueCollector::Section::~Section()
{
    if (activeCollector) activeCollector->prefixes_.pop_back();
}

double JsonReader::number(const char* key) const
{
    const QJsonValue v = value(key);
    if (v.isUndefined()) fail(key, "missing (a number is required)");
    if (!v.isDouble()) {
        scalarError(key, "expected a number");
        return 0.0;
    }
    const double d = v.toDouble();
    if (!std::isfinite(d)) fail(key, "must be finite");
    return d;
}

double JsonReader::number(const char* key, double fallback) const
{
    if (!has(key)) {
        seen_.insert(key);
        return fallback;
    }
    if (!object_.value(QLatin1String(key)).isDouble()) {
        seen_.insert(key);
        scalarError(key, "expected a number");
        return fallback;
    }
    return number(key);
}

double JsonReader::positive(const char* key, double fallback) const
{
    const double d = number(key, fallback);
    if (!(d > 0.0)) {
        scalarError(key, "must be > 0 (got " + std::to_string(d) + ")");
        return fallback;
    }
    return d;
}

std::optional<double> JsonReader::integral(const char* key, int fallback) const
{
    if (!has(key)) {
        seen_.insert(key);
        return std::nullopt;
    }
    const double d = number(key, fallback);
    if (d != std::floor(d)) {
        scalarError(key, "expected an integer");
        return std::nullopt;
    }
    return d;
}

int JsonReader::integer(const char* key, int fallback, int min, int max) const
{
    const std::optional<double> d = integral(key, fallback);
    if (!d) return fallback;
    if (*d < min || *d > max) {
        scalarError(key, "must be in " + std::to_string(min) + " .. " + std::to_string(max));
        return fallback;
    }
    return static_cast<int>(*d);
}

int JsonReader::wholeNumber(const char* key, int fallback) const
{
    const std::optional<double> d = integral(key, fallback);
    if (!d) return fallback;
    // Beyond an int: the nearest int, which the validation's range refuses by its own message
    // ("intervals must be in 2 .. 100000" for 3e9, not "must be in -2147483648 .. 2147483647").
    return static_cast<int>(std::clamp(*d, double(std::numeric_limits<int>::min()), double(std::numeric_limits<int>::max())));
}

bool JsonReader::boolean(const char* key, bool fallback) const
{
    const QJsonValue v = value(key);
    if (v.isUndefined()) return fallback;
    if (!v.isBool()) {
        scalarError(key, "expected true or false");
        return fallback;
    }
    return v.toBool();
}

std::string JsonReader::string(const char* key) const
{
    const QJsonValue v = value(key);
    if (v.isUndefined()) fail(key, "missing (a string is required)");
    if (!v.isString()) fail(key, "expected a string");
    return v.toString().toStdString();
}

std::string JsonReader::string(const char* key, const std::string& fallback) const
{
    if (!has(key)) {
        seen_.insert(key);
        return fallback;
    }
    if (!object_.value(QLatin1String(key)).isString()) {
        seen_.insert(key);
        scalarError(key, "expected a string");
        return fallback;
    }
    return string(key);
}

QJsonArray JsonReader::array(const char* key) const
{
    const QJsonValue v = value(key);
    if (v.isUndefined()) fail(key, "missing (an array is required)");
    if (!v.isArray()) fail(key, "expected an array");
    return v.toArray();
}

JsonReader JsonReader::object(const char* key) const
{
    const QJsonValue v = value(key);
    if (v.isUndefined()) fail(key, "missing (an object is required)");
    if (!v.isObject()) fail(key, "expected an object");
    return JsonReader(v.toObject(), field(key));
}

JsonReader JsonReader::objectOrEmpty(const char* key) const
{
    return has(key) ? object(key) : (seen_.insert(key), JsonReader(QJsonObject(), field(key)));
}

std::pair<double, double> JsonReader::pair(const char* key) const
{
    const QJsonArray a = array(key);
    if (a.size() != 2 || !a[0].isDouble() || !a[1].isDouble())
        fail(key, "expected [x, y] in metres");
    const double x = a[0].toDouble(), y = a[1].toDouble();
    if (!std::isfinite(x) || !std::isfinite(y)) fail(key, "must be finite");
    return {x, y};
}

void JsonReader::rejectUnknownKeys() const
{
    for (auto it = object_.begin(); it != object_.end(); ++it) {
        const std::string k = it.key().toStdString();
        if (!seen_.count(k)) scalarError(k.c_str(), "unknown field");
    }
}

}  // namespace variplan
