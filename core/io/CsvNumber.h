#pragma once
// Shortest round-trip decimal text for doubles ('.' decimal point whatever the locale), as every
// CSV of the project writes them: reading the text back gives the identical double.

#include <string>

namespace variplan {

std::string formatDouble(double value);
/// Parses a whole field as a double (locale independent); false when it is not a number.
bool parseDouble(const std::string& text, double& value);

}  // namespace variplan
