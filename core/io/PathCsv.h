#pragma once
// Path import: one point per row, "x,y" in metres; an optional header row (any non-numeric first
// row, e.g. "x,y"); blank lines and lines starting with '#' are skipped.

#include "path/Path.h"

#include <stdexcept>
#include <string>

namespace variplan {

/// Thrown for a file that cannot be read or parsed; the message names the file and the line.
class FileFormatError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A row longer than this is an error (a valid row is two numbers: under 60 characters).
inline constexpr std::size_t kMaxPathCsvLine = 4096;

/// At most kMaxPathPoints rows; the file itself at most kMaxReadBytes (FileIo.h).
Path loadPathCsv(const std::string& fileName);
Path parsePathCsv(const std::string& text, const std::string& sourceName);

}  // namespace variplan
