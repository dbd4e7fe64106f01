#pragma once
// The kernel's low-latency flag on a serial device (Linux ASYNC_LOW_LATENCY).

#include <QString>

namespace zmp::link {

/// Sets the flag on an open file descriptor; returns an empty string on success, else why not.
QString setLowLatency(int fd);

} // namespace zmp::link
