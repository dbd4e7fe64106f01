#include "widgets/AboutDialog.h"

#include "core/Version.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QVBoxLayout>
#include <qwt_global.h>

namespace zmp::widgets {

AboutDialog::AboutDialog(QWidget* parent)
    : QDialog(parent) {
    setObjectName("aboutDialog");
    setWindowTitle(tr("About %1").arg(QString::fromUtf8(kApplicationName)));
    auto* layout = new QVBoxLayout(this);
    auto* label = new QLabel(aboutText(), this);
    label->setObjectName("aboutText");
    label->setTextFormat(Qt::RichText);
    label->setOpenExternalLinks(false);
    layout->addWidget(label);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
}

QString AboutDialog::aboutText() {
    return tr("<h3>%1 %2</h3>"
              "<p>Operator console for the sagittal-plane ZMP balance of a small biped robot, "
              "after Ferreira, Crisóstomo and Coimbra, <i>ZMP trajectory reference for the "
              "sagittal plane control of a biped robot based on a human CoP and gait</i>.</p>"
              "<p>Qt %3 (built with %4), Qwt %5.</p>")
        .arg(QString::fromUtf8(kApplicationName), QString::fromUtf8(kVersion),
             QString::fromLatin1(qVersion()), QStringLiteral(QT_VERSION_STR),
             QStringLiteral(QWT_VERSION_STR));
}

} // namespace zmp::widgets
