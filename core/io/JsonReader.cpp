#include "io/JsonReader.h"

#include <cmath>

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

double JsonReader::number(const char* key) const
{
    const QJsonValue v = value(key);
    if (v.isUndefined()) fail(key, "missing (a number is required)");
    if (!v.isDouble()) fail(key, "expected a number");
    const double d = v.toDouble();
    if (!std::isfinite(d)) fail(key, "must be finite");
    return d;
}

double JsonReader::number(const char* key, double fallback) const
{
    return has(key) ? number(key) : (seen_.insert(key), fallback);
}

double JsonReader::positive(const char* key, double fallback) const
{
    const double d = number(key, fallback);
    if (!(d > 0.0)) fail(key, "must be > 0 (got " + std::to_string(d) + ")");
    return d;
}

int JsonReader::integer(const char* key, int fallback, int min, int max) const
{
    if (!has(key)) { seen_.insert(key); return fallback; }
    const double d = number(key);
    if (d != std::floor(d)) fail(key, "expected an integer");
    if (d < min || d > max)
        fail(key, "must be in " + std::to_string(min) + " .. " + std::to_string(max));
    return static_cast<int>(d);
}

bool JsonReader::boolean(const char* key, bool fallback) const
{
    const QJsonValue v = value(key);
    if (v.isUndefined()) return fallback;
    if (!v.isBool()) fail(key, "expected true or false");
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
    return has(key) ? string(key) : (seen_.insert(key), fallback);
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
        if (!seen_.count(k)) throw JsonFieldError(field(k.c_str()) + ": unknown field");
    }
}

}  // namespace variplan
