#pragma once
// The file I/O every format of the project shares: whole-file reads, whole-file atomic writes
// (QSaveFile: a failed save leaves the previous file untouched) and JSON objects.
// Both throw FileFormatError with the file name in the message.

#include "io/PathCsv.h"

#include <QJsonObject>
#include <string>

namespace variplan {

/// The largest file any loader reads (256 MiB: a path CSV at the point limit is ~160 MB): a
/// larger one is refused before a byte is read, naming its size.
inline constexpr qint64 kMaxReadBytes = qint64(256) << 20;

/// The whole file as bytes.
std::string readFileText(const std::string& fileName);
void writeFileAtomically(const std::string& fileName, const std::string& contents);
/// The top-level JSON object of a file (a Qt resource path such as ":/scenarios/x.json" works too).
QJsonObject readJsonObjectFile(const std::string& fileName);

}  // namespace variplan
