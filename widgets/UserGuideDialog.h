#pragma once

#include <QDialog>

class QTextBrowser;

namespace zmp::widgets {

/// The user guide (docs/user-guide.md, with its images beside it), shown in the console
/// itself: no browser or Markdown viewer needed at the bench. Not modal: the window, and its
/// emergency stop, stay usable while it is open.
class UserGuideDialog : public QDialog {
    Q_OBJECT
public:
    /// Shows the guide at `path`; an empty path says where it was looked for (`searched`).
    UserGuideDialog(const QString& path, const QString& searched, QWidget* parent = nullptr);

    /// The guide as shown (plain text), for the tests.
    QString text() const;

private:
    QTextBrowser* browser_ = nullptr;
};

} // namespace zmp::widgets
