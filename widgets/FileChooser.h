#pragma once

#include <QFileDialog>
#include <QStringList>

#include <functional>
#include <utility>

namespace zmp::widgets {

/// What a FileChooser asks for.
struct FileChoice {
    FileChoice(QString title_, QString folder_ = {}, QString filter_ = {})
        : title(std::move(title_))
        , folder(std::move(folder_))
        , filter(std::move(filter_)) {}

    QString title;
    QString folder;
    QString filter;
    QFileDialog::FileMode mode = QFileDialog::ExistingFile;
    QFileDialog::AcceptMode accept = QFileDialog::AcceptOpen;
    QString defaultSuffix;
    QString selected; ///< a file name proposed (a save's default name)
    QString objectName;
};

/// A file dialog that does not block the window behind it: the emergency stop's button stays
/// clickable while it is up (QFileDialog's static functions are application-modal and open()
/// is window-modal; Esc and Space stop the robot in either case, the button did not). It
/// deletes itself when closed; `chosen` gets the selection and is not called on Cancel.
QFileDialog* chooseFiles(QWidget* parent, const FileChoice& choice,
                         std::function<void(const QStringList&)> chosen);
/// chooseFiles for one file (an existing one, or one to save, as `choice` says).
QFileDialog* chooseFile(QWidget* parent, const FileChoice& choice,
                        std::function<void(const QString&)> chosen);

} // namespace zmp::widgets
