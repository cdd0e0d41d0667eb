#include "Autosave.h"

#include "io/FileIo.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>

namespace variplan::gui {

Autosave::Autosave(const QString& directory)
{
    QDir().mkpath(directory);
    lockFile_ = QDir(directory).filePath("variplan.lock");
    dataFile_ = QDir(directory).filePath("autosave.variplan.json");
}

bool Autosave::hasRecovery() const { return QFile::exists(lockFile_) && QFile::exists(dataFile_); }

QString Autosave::recoveryTime() const
{
    return QFileInfo(dataFile_).lastModified().toString("yyyy-MM-dd hh:mm:ss");
}

void Autosave::begin()
{
    QFile lock(lockFile_);
    if (lock.open(QIODevice::WriteOnly | QIODevice::Truncate)) lock.write(QByteArray::number(QCoreApplication::applicationPid()));
}

bool Autosave::save(const std::string& projectJson)
{
    try {
        writeFileAtomically(dataFile_.toStdString(), projectJson);
        return true;
    } catch (const std::exception&) {
        return false;
    }
}

void Autosave::end()
{
    QFile::remove(dataFile_);
    QFile::remove(lockFile_);
}

}  // namespace variplan::gui
