#include "io/CsvNumber.h"

#include <charconv>
#include <cmath>

namespace variplan {

std::string formatDouble(double value)
{
    if (std::isnan(value)) return "nan";
    if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
    char buffer[32];
    const auto res = std::to_chars(buffer, buffer + sizeof buffer, value);
    return std::string(buffer, res.ptr);
}

bool parseDouble(const std::string& text, double& value)
{
    std::size_t b = 0, e = text.size();
    while (b < e && (text[b] == ' ' || text[b] == '\t')) ++b;
    while (e > b && (text[e - 1] == ' ' || text[e - 1] == '\t' || text[e - 1] == '\r')) --e;
    if (b == e) return false;
    const char* first = text.data() + b;
    if (*first == '+') ++first;  // from_chars rejects a leading '+'
    const auto res = std::from_chars(first, text.data() + e, value);
    return res.ec == std::errc() && res.ptr == text.data() + e;
}

}  // namespace variplan
