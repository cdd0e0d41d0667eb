#pragma once
// printf-style formatting into a std::string of exactly the needed length (summaries, tables).

#include <string>

namespace variplan {

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

/// x with `decimals` after the point ("%.*f"), or in exponent form where that would be more than
/// fifteen digits before it: a plan of a 1e300 kg payload printed its work as a 300-digit number.
std::string fixedOrExponent(double x, int decimals);

/// x to `digits` significant digits without an exponent (0.7282, 1234.6: at least one decimal, at
/// most nine), or fixedOrExponent's exponent form where it is huge; for columns whose values range
/// over orders of magnitude (a study's largest force: the five-bar's 0.73 N m showed as 0.7).
std::string significantOrExponent(double x, int digits);

}  // namespace variplan
