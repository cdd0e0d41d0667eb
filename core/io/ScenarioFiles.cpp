#include "io/ScenarioFiles.h"

#include <QJsonDocument>

namespace variplan {

void saveScenarioJson(const QJsonObject& json, const std::string& fileName)
{
    try {
        writeFileAtomically(fileName, QJsonDocument(json).toJson(QJsonDocument::Indented).toStdString());
    } catch (const FileFormatError& e) {
        throw ScenarioError(e.what());
    }
}

}  // namespace variplan
