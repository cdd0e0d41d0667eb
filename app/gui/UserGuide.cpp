#include "UserGuide.h"

#include <QDialogButtonBox>
#include <QHBoxLayout>
#include <QPushButton>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace variplan::gui {

UserGuide::UserGuide(QWidget* parent) : QDialog(parent)
{
    setWindowTitle(tr("VariPlan user guide"));
    setObjectName("userGuideWindow");
    browser_ = new QTextBrowser;
    browser_->setObjectName("userGuide");
    browser_->setOpenExternalLinks(true);  // http(s) links: the desktop's browser; the guide's own: here
    browser_->setSearchPaths({":/guide"});
    browser_->setSource(QUrl("qrc:/guide/README.md"), QTextDocument::MarkdownResource);
    auto* back = new QPushButton(tr("Back"));
    back->setObjectName("userGuideBack");
    auto* home = new QPushButton(tr("Contents"));
    connect(back, &QPushButton::clicked, browser_, &QTextBrowser::backward);
    connect(browser_, &QTextBrowser::backwardAvailable, back, &QPushButton::setEnabled);
    back->setEnabled(false);
    connect(home, &QPushButton::clicked, browser_, &QTextBrowser::home);
    auto* close = new QDialogButtonBox(QDialogButtonBox::Close);
    connect(close, &QDialogButtonBox::rejected, this, &QDialog::close);
    auto* row = new QHBoxLayout;
    row->addWidget(back);
    row->addWidget(home);
    row->addStretch();
    row->addWidget(close);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(browser_, 1);
    layout->addLayout(row);
    resize(900, 760);
}

}  // namespace variplan::gui
