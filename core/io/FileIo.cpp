#include "io/FileIo.h"

#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QSaveFile>
#include <algorithm>

namespace variplan {

void writeFileAtomically(const std::string& fileName, const std::string& contents)
{
    QSaveFile file(QString::fromStdString(fileName));
    const auto size = static_cast<qint64>(contents.size());
    // Asked before the write: after a failed one a file that is there is the previous one, untouched.
    const bool existed = QFileInfo::exists(QString::fromStdString(fileName));
    if (!file.open(QIODevice::WriteOnly) || file.write(contents.data(), size) != size || !file.commit())
        throw FileFormatError(fileName + ": cannot write (" + file.errorString().toStdString() + ")" +
                              (existed ? "; the previous file is unchanged" : "; nothing was written"));
}

std::string readFileText(const std::string& fileName)
{
    const QString name = QString::fromStdString(fileName);
    // Only regular files (and Qt resources) are read: a device or a pipe has no size to check and may
    // never end (/dev/zero, /dev/urandom), and opening a FIFO with no writer blocks in open() itself.
    const QFileInfo info(name);
    if (info.exists() && !info.isFile())
        throw FileFormatError(fileName + ": not a regular file (a directory, device, pipe or socket)");
    QFile file(name);
    if (!file.open(QIODevice::ReadOnly))
        throw FileFormatError(fileName + ": cannot open (" + file.errorString().toStdString() + ")");
    const auto tooLarge = [&](qint64 bytes) {
        return FileFormatError(fileName + ": " + std::to_string(bytes >> 20) + " MiB is larger than the " +
                               std::to_string(kMaxReadBytes >> 20) + " MiB a VariPlan file may have");
    };
    if (file.size() > kMaxReadBytes) throw tooLarge(file.size());
    // The size it has, then whatever it grew by while open, never more than one byte past the
    // limit (a read(limit + 1) would allocate the whole 256 MiB up front for every file: found by
    // the fuzzers, which ASan made pay for the memset).
    QByteArray bytes = file.read(std::min(file.size(), kMaxReadBytes) + 1);
    while (!file.atEnd() && bytes.size() <= kMaxReadBytes) {
        const QByteArray more = file.read(std::min<qint64>(qint64(1) << 20, kMaxReadBytes + 1 - bytes.size()));
        if (more.isEmpty()) break;
        bytes += more;
    }
    if (bytes.size() > kMaxReadBytes) throw tooLarge(bytes.size());
    return bytes.toStdString();
}

QJsonObject readJsonObjectFile(const std::string& fileName)
{
    QJsonParseError err{};
    const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(readFileText(fileName)), &err);
    if (err.error != QJsonParseError::NoError)
        throw FileFormatError(fileName + ": invalid JSON at offset " + std::to_string(err.offset) + ": " +
                              err.errorString().toStdString());
    if (!doc.isObject()) throw FileFormatError(fileName + ": the top level must be a JSON object");
    return doc.object();
}

}  // namespace variplan
