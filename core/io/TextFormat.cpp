#include "io/TextFormat.h"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>

namespace variplan {

std::string format(const char* fmt, ...)
{
    va_list args, again;
    va_start(args, fmt);
    va_copy(again, args);
    const int n = std::vsnprintf(nullptr, 0, fmt, args);
    va_end(args);
    std::string s(static_cast<std::size_t>(n > 0 ? n : 0), '\0');
    std::vsnprintf(s.data(), s.size() + 1, fmt, again);
    va_end(again);
    return s;
}

std::string fixedOrExponent(double x, int decimals)
{
    return std::abs(x) >= 1e15 ? format("%.*e", decimals, x) : format("%.*f", decimals, x);
}

std::string significantOrExponent(double x, int digits)
{
    const int decimals = std::isfinite(x) && x != 0.0
                             ? std::clamp(digits - 1 - static_cast<int>(std::floor(std::log10(std::abs(x)))), 1, 9)
                             : 1;
    return fixedOrExponent(x, decimals);
}

}  // namespace variplan
