#pragma once
// The file I/O every format of the project shares: whole-file reads, whole-file atomic writes
// (QSaveFile: a failed save leaves the previous file untouched) and JSON objects.
// Both throw FileFormatError with the file name in the message.

#include "io/PathCsv.h"

#include <QJsonObject>
#include <string>

namespace variplan {

/// The whole file as bytes.
std::string readFileText(const std::string& fileName);
void writeFileAtomically(const std::string& fileName, const std::string& contents);
/// The top-level JSON object of a file (a Qt resource path such as ":/scenarios/x.json" works too).
QJsonObject readJsonObjectFile(const std::string& fileName);

}  // namespace variplan
