#pragma once

#include <QString>
#include <QVariantMap>

class QMainWindow;

namespace zmp::widgets {

/// The console's remembered settings (QSettings, under the organisation and application names
/// that main() sets once), by section: "window" (geometry and dock layout), "appearance",
/// "connection" (the last connection), "plots" (the plot choices), ... A panel keeps what it
/// remembers as one map in its own section; no one else writes it.
class SettingsStore {
public:
    /// The values last saved in `section` (empty when none).
    static QVariantMap section(const QString& section);
    /// Replaces what `section` holds with `values`, written to disk at once.
    static void setSection(const QString& section, const QVariantMap& values);

    /// The window's geometry and its docks' layout, into "window".
    static void saveWindow(const QMainWindow& window);
    /// Restores what saveWindow() kept; false when nothing was kept (or it was of another
    /// layout version), then the window is left as it is.
    static bool restoreWindow(QMainWindow& window);

    /// Bumped when the docks change so much that an old layout would mislead.
    static constexpr int kLayoutVersion = 1;
};

} // namespace zmp::widgets
