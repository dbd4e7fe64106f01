#include "widgets/UserGuideDialog.h"

#include <QDialogButtonBox>
#include <QFileInfo>
#include <QTextBrowser>
#include <QUrl>
#include <QVBoxLayout>

namespace zmp::widgets {

UserGuideDialog::UserGuideDialog(const QString& path, const QString& searched, QWidget* parent)
    : QDialog(parent) {
    setObjectName("userGuideDialog");
    setWindowTitle(tr("User guide"));
    setModal(false);
    auto* layout = new QVBoxLayout(this);
    browser_ = new QTextBrowser(this);
    browser_->setObjectName("userGuideText");
    browser_->setOpenExternalLinks(true);
    if (path.isEmpty()) {
        browser_->setPlainText(
            tr("The user guide (user-guide.md) was not found. Looked in: %1").arg(searched));
    } else {
        // Its images are found beside it (images/...).
        browser_->setSearchPaths({QFileInfo(path).absolutePath()});
        browser_->setSource(QUrl::fromLocalFile(path), QTextDocument::MarkdownResource);
    }
    layout->addWidget(browser_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::close);
    layout->addWidget(buttons);
    resize(820, 640);
}

QString UserGuideDialog::text() const {
    return browser_->toPlainText();
}

} // namespace zmp::widgets
