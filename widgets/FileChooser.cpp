#include "widgets/FileChooser.h"

namespace zmp::widgets {

QFileDialog* chooseFiles(QWidget* parent, const FileChoice& choice,
                         std::function<void(const QStringList&)> chosen) {
    auto* dialog = new QFileDialog(parent, choice.title, choice.folder, choice.filter);
    dialog->setObjectName(choice.objectName);
    dialog->setFileMode(choice.mode);
    dialog->setAcceptMode(choice.accept);
    if (choice.mode == QFileDialog::Directory) {
        dialog->setOption(QFileDialog::ShowDirsOnly);
    }
    if (!choice.defaultSuffix.isEmpty()) {
        dialog->setDefaultSuffix(choice.defaultSuffix);
    }
    if (!choice.selected.isEmpty()) {
        dialog->selectFile(choice.selected);
    }
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowModality(Qt::NonModal);
    QObject::connect(dialog, &QFileDialog::filesSelected, dialog,
                     [chosen = std::move(chosen)](const QStringList& files) {
                         if (!files.isEmpty()) {
                             chosen(files);
                         }
                     });
    dialog->show();
    return dialog;
}

QFileDialog* chooseFile(QWidget* parent, const FileChoice& choice,
                        std::function<void(const QString&)> chosen) {
    return chooseFiles(parent, choice, [chosen = std::move(chosen)](const QStringList& files) {
        chosen(files.front());
    });
}

} // namespace zmp::widgets
