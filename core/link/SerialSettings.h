#pragma once
// What a serial link opens: a port by name or path, at any baud rate.

#include <QString>
#include <QtGlobal>

namespace zmp::link {

struct SerialSettings {
    /// A port name ("ttyUSB0"), a device path ("/dev/ttyUSB0") or a pseudo-terminal's path
    /// (opened as given, since the system's port list does not show pseudo-terminals).
    QString port;
    qint32 baudRate = 115200; ///< any positive rate the driver accepts
    /// Ask the kernel for low latency (USB adapters otherwise batch for about 16 ms).
    bool lowLatency = true;
};

} // namespace zmp::link
