#pragma once
// printf-style formatting into a std::string of exactly the needed length (summaries, tables).

#include <string>

namespace variplan {

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

}  // namespace variplan
