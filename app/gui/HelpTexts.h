#pragma once
// The Help menu's texts: About (the version, the papers, the robots) and References (the papers in full).

#include <QString>

namespace variplan::gui {

QString aboutText();
QString referencesText();

}  // namespace variplan::gui
