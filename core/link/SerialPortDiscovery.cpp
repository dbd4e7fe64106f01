#include "link/SerialPortDiscovery.h"

#include <QSerialPortInfo>

#include <algorithm>

namespace zmp::link {

SerialPortDiscovery::SerialPortDiscovery(std::chrono::milliseconds interval, QObject* parent)
    : QObject(parent) {
    timer_.setInterval(interval);
    connect(&timer_, &QTimer::timeout, this, &SerialPortDiscovery::refresh);
}

void SerialPortDiscovery::start() {
    refresh();
    timer_.start();
}

void SerialPortDiscovery::stop() {
    timer_.stop();
}

QList<SerialPortEntry> SerialPortDiscovery::scan() {
    QList<SerialPortEntry> entries;
    for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) {
        entries.append({info.portName(), info.systemLocation(), info.description(),
                        info.manufacturer(), info.serialNumber()});
    }
    std::sort(entries.begin(), entries.end(),
              [](const SerialPortEntry& a, const SerialPortEntry& b) { return a.name < b.name; });
    return entries;
}

void SerialPortDiscovery::refresh() {
    QList<SerialPortEntry> now = scan();
    if (now != ports_) {
        ports_ = std::move(now);
        emit portsChanged(ports_);
    }
}

} // namespace zmp::link
