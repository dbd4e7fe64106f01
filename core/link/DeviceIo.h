#pragma once
// What the QIODevice-based transports (serial, TCP) do alike: write at once, read on arrival.

#include "link/MonotonicClock.h"

#include <QByteArray>

#include <cstdint>
#include <span>

namespace zmp::link {

/// Writes all of `bytes` and flushes now rather than on the next turn of the event loop.
/// `Device` is QSerialPort or QAbstractSocket (their flush() is not QIODevice's).
template <class Device> bool writeNow(Device& device, std::span<const std::uint8_t> bytes) {
    const auto size = static_cast<qint64>(bytes.size());
    if (device.write(reinterpret_cast<const char*>(bytes.data()), size) != size) {
        return false;
    }
    device.flush();
    return true;
}

/// Everything readable, with its arrival time taken before reading; `deliver(bytes, ns)`.
template <class Device, class Deliver> void readArrived(Device& device, Deliver&& deliver) {
    const qint64 arrival = monotonicNs();
    const QByteArray bytes = device.readAll();
    if (!bytes.isEmpty()) {
        deliver(bytes, arrival);
    }
}

} // namespace zmp::link
