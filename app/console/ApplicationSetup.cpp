#include "ApplicationSetup.h"

#include "core/Version.h"
#include "widgets/ColorScheme.h"
#include "widgets/SettingsStore.h"

#include <QApplication>
#include <QIcon>

namespace zmp::app {

void setUpApplication() {
    QApplication::setApplicationName(QStringLiteral("zmp-console"));
    QApplication::setApplicationVersion(QString::fromUtf8(kVersion));
    QApplication::setOrganizationName(QString::fromUtf8(kOrganisation));
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/zmp-console.svg")));
    const QString scheme =
        widgets::SettingsStore::section(QStringLiteral("appearance")).value("scheme").toString();
    widgets::ColorScheme::apply(widgets::ColorScheme::fromName(scheme));
}

} // namespace zmp::app
