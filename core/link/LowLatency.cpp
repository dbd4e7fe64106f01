#include "link/LowLatency.h"

#include <QCoreApplication>

#include <cerrno>
#include <cstring>

#if defined(__linux__)
#include <linux/serial.h>
#include <sys/ioctl.h>
#endif

namespace zmp::link {

QString setLowLatency(int fd) {
#if defined(__linux__)
    serial_struct serial{};
    if (ioctl(fd, TIOCGSERIAL, &serial) != 0) {
        return QCoreApplication::translate("zmp::link", "low-latency flag not available: %1")
            .arg(QString::fromLocal8Bit(std::strerror(errno)));
    }
    serial.flags |= ASYNC_LOW_LATENCY;
    if (ioctl(fd, TIOCSSERIAL, &serial) != 0) {
        return QCoreApplication::translate("zmp::link", "low-latency flag refused: %1")
            .arg(QString::fromLocal8Bit(std::strerror(errno)));
    }
    return {};
#else
    (void)fd;
    return QCoreApplication::translate("zmp::link", "low-latency flag: not on this system");
#endif
}

} // namespace zmp::link
