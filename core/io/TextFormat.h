#pragma once
// printf-style formatting into a std::string of exactly the needed length (summaries, tables).

#include <string>

namespace variplan {

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

/// x with `decimals` after the point ("%.*f"), or in exponent form where that would be more than
/// fifteen digits before it: a plan of a 1e300 kg payload printed its work as a 300-digit number.
std::string fixedOrExponent(double x, int decimals);

}  // namespace variplan
