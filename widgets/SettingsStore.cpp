#include "widgets/SettingsStore.h"

#include <QMainWindow>
#include <QSettings>

namespace zmp::widgets {

QVariantMap SettingsStore::section(const QString& section) {
    QSettings settings;
    settings.beginGroup(section);
    QVariantMap values;
    for (const QString& key : settings.childKeys()) {
        values.insert(key, settings.value(key));
    }
    return values;
}

void SettingsStore::setSection(const QString& section, const QVariantMap& values) {
    QSettings settings;
    settings.remove(section);
    settings.beginGroup(section);
    for (auto it = values.cbegin(); it != values.cend(); ++it) {
        settings.setValue(it.key(), it.value());
    }
    settings.endGroup();
    settings.sync();
}

void SettingsStore::saveWindow(const QMainWindow& window) {
    setSection(QStringLiteral("window"),
               {{QStringLiteral("geometry"), window.saveGeometry()},
                {QStringLiteral("state"), window.saveState(kLayoutVersion)}});
}

bool SettingsStore::restoreWindow(QMainWindow& window) {
    const QVariantMap saved = section(QStringLiteral("window"));
    const QByteArray geometry = saved.value(QStringLiteral("geometry")).toByteArray();
    const QByteArray state = saved.value(QStringLiteral("state")).toByteArray();
    if (geometry.isEmpty() || state.isEmpty()) {
        return false;
    }
    // restoreGeometry() moves a window saved on a screen that is gone back onto this one.
    return window.restoreGeometry(geometry) && window.restoreState(state, kLayoutVersion);
}

} // namespace zmp::widgets
