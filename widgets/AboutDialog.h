#pragma once

#include <QDialog>

namespace zmp::widgets {

/// The console's About box: name, version, and the versions of the libraries it runs on.
class AboutDialog : public QDialog {
    Q_OBJECT
public:
    explicit AboutDialog(QWidget* parent = nullptr);

    /// The text shown, as rich text (also what the tests read).
    static QString aboutText();
};

} // namespace zmp::widgets
