#pragma once
// Help > User guide: the README (the user's guide) and the docs it links to, rendered from
// Markdown inside the window, with the screenshots it shows. They are compiled into the program
// (qrc:/guide, app/CMakeLists.txt), so the guide is the one of this version and needs no browser,
// network or install folder; links to other sites open in the desktop's browser.

#include <QDialog>

class QTextBrowser;

namespace variplan::gui {

class UserGuide : public QDialog {
    Q_OBJECT
public:
    explicit UserGuide(QWidget* parent = nullptr);
    QTextBrowser* browser() const { return browser_; }

private:
    QTextBrowser* browser_ = nullptr;
};

}  // namespace variplan::gui
