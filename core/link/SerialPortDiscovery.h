#pragma once
// The serial ports present, refreshed about once a second, for the port picker and scripts.
// Pseudo-terminals never show here (QSerialPortInfo does not list them): they open by path.

#include <QList>
#include <QObject>
#include <QString>
#include <QTimer>

#include <chrono>

namespace zmp::link {

struct SerialPortEntry {
    QString name;           ///< "ttyUSB0"
    QString systemLocation; ///< "/dev/ttyUSB0"
    QString description;
    QString manufacturer;
    QString serialNumber; ///< how a USB adapter is recognised when it comes back
    bool operator==(const SerialPortEntry&) const = default;
};

class SerialPortDiscovery : public QObject {
    Q_OBJECT
public:
    explicit SerialPortDiscovery(std::chrono::milliseconds interval = std::chrono::seconds(1),
                                 QObject* parent = nullptr);

    void start();
    void stop();
    /// Looks now; emits portsChanged() when the list differs from the last one.
    void refresh();
    [[nodiscard]] const QList<SerialPortEntry>& ports() const { return ports_; }

    static QList<SerialPortEntry> scan();

signals:
    void portsChanged(const QList<zmp::link::SerialPortEntry>& ports);

private:
    QTimer timer_{this}; // a child: moves with the object
    QList<SerialPortEntry> ports_;
};

} // namespace zmp::link
