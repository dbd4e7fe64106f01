#include "CsvExportRunner.h"

#include "widgets/FileChooser.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QProgressDialog>
#include <QStatusBar>

namespace zmp::app {

CsvExportRunner::CsvExportRunner(QWidget* window, QStatusBar* status)
    : QObject(window)
    , window_(window)
    , status_(status)
    , progress_(new QProgressDialog(window)) {
    progress_->setObjectName("exportProgress");
    progress_->setWindowTitle(tr("Export CSV"));
    progress_->setWindowModality(Qt::NonModal); // the emergency stop stays within reach
    progress_->setRange(0, 1000);
    progress_->setMinimumDuration(0);
    progress_->setAutoClose(false);
    progress_->setAutoReset(false);
    progress_->setCancelButtonText(tr("&Cancel"));
    progress_->reset();
    progress_->hide();
    connect(progress_, &QProgressDialog::canceled, &job_, &session::SessionExportJob::cancel);
    connect(&job_, &session::SessionExportJob::progressed, progress_, &QProgressDialog::setValue);
    connect(&job_, &session::SessionExportJob::finished, this,
            [this](const QString& output, qulonglong rows) {
                end(tr("Exported %1 samples to %2").arg(rows).arg(output));
            });
    connect(&job_, &session::SessionExportJob::cancelled, this, [this](const QString& output) {
        end(tr("Export cancelled: %1 was not written").arg(output));
    });
    connect(&job_, &session::SessionExportJob::failed, this,
            [this](const QString& output, const QString& why) {
                end(tr("Export failed: %1: %2").arg(output, why));
                warn(tr("The CSV was not written (nothing was left half written):\n%1").arg(why));
            });
}

void CsvExportRunner::ask(const QString& session, const session::SampleRange& range,
                          const QString& label) {
    const QFileInfo info(session);
    const QString name = info.completeBaseName() +
                         (label.isEmpty() ? QString() : QStringLiteral("-") + label) +
                         QStringLiteral(".csv");
    widgets::FileChoice choice{tr("Export samples as CSV"), info.absolutePath(),
                               tr("CSV (*.csv);;All files (*)")};
    choice.mode = QFileDialog::AnyFile;
    choice.accept = QFileDialog::AcceptSave;
    choice.defaultSuffix = QStringLiteral("csv");
    choice.selected = name;
    choice.objectName = QStringLiteral("exportCsvDialog");
    widgets::chooseFile(window_, choice, [this, session, range](const QString& output) {
        start(session, output, range);
    });
}

bool CsvExportRunner::start(const QString& session, const QString& output,
                            const session::SampleRange& range) {
    QString why;
    if (!job_.start({session, output, range}, &why)) {
        end(tr("Export refused: %1").arg(why));
        warn(tr("The CSV was not exported:\n%1").arg(why));
        return false;
    }
    progress_->setLabelText(
        tr("Exporting %1\nto %2")
            .arg(QFileInfo(session).fileName(), QDir::toNativeSeparators(output)));
    progress_->setValue(0);
    progress_->show();
    if (status_) {
        status_->showMessage(tr("Exporting to %1…").arg(output));
    }
    return true;
}

void CsvExportRunner::end(const QString& text) {
    progress_->reset();
    progress_->hide();
    if (status_) {
        status_->showMessage(text);
    }
    emit ended(text);
}

void CsvExportRunner::warn(const QString& text) {
    auto* box =
        new QMessageBox(QMessageBox::Warning, tr("Export CSV"), text, QMessageBox::Ok, window_);
    box->setObjectName("exportRefused");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
}

} // namespace zmp::app
