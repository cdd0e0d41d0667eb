#include "io/FileIo.h"

#include <QFile>
#include <QJsonDocument>
#include <QSaveFile>

namespace variplan {

void writeFileAtomically(const std::string& fileName, const std::string& contents)
{
    QSaveFile file(QString::fromStdString(fileName));
    const auto size = static_cast<qint64>(contents.size());
    if (!file.open(QIODevice::WriteOnly) || file.write(contents.data(), size) != size || !file.commit())
        throw FileFormatError(fileName + ": cannot write (" + file.errorString().toStdString() +
                              "); the previous file is unchanged");
}

std::string readFileText(const std::string& fileName)
{
    QFile file(QString::fromStdString(fileName));
    if (!file.open(QIODevice::ReadOnly))
        throw FileFormatError(fileName + ": cannot open (" + file.errorString().toStdString() + ")");
    if (file.size() > kMaxReadBytes)
        throw FileFormatError(fileName + ": " + std::to_string(file.size() >> 20) + " MiB is larger than the " +
                              std::to_string(kMaxReadBytes >> 20) + " MiB a VariPlan file may have");
    return file.readAll().toStdString();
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
