#pragma once
// Why a transport could not open its device or reach its server, as the system said it
// (docs/reliability.md, "Connection states"). The transports classify their own errors here,
// so that the operator reads the cause and its fix, not a bare "Disconnected".

#include <QAbstractSocket>
#include <QSerialPort>
#include <QString>

namespace zmp::link {

enum class OpenFault {
    None,             ///< no failure (yet)
    NotFound,         ///< no such serial device or file
    PermissionDenied, ///< the device exists, this user may not open it (EACCES)
    Busy,             ///< the device is in use (EBUSY, or another program holds its lock)
    Refused,          ///< the host answered: nothing listens on that port
    HostNotFound,     ///< the host name does not resolve
    TimedOut,         ///< no answer in time
    Other,            ///< anything else: the system's own words say what
};

/// A stable name for logs and tests ("not-found", "permission-denied", ...).
const char* machineName(OpenFault fault);

/// The class of a failed QSerialPort::open(). `accessErrno` is errno of access(2) for reading
/// and writing on the device (0 when allowed): Qt reports EACCES, EBUSY and a held lock file all
/// as PermissionError, and only the first needs the dialout group.
OpenFault serialOpenFault(QSerialPort::SerialPortError error, int accessErrno);
/// The class of a socket error while connecting.
OpenFault tcpOpenFault(QAbstractSocket::SocketError error);

/// What the operator reads: the cause in plain words and what to do about it, after the
/// system's own message `systemText` (kept, for the exact cause).
QString explainOpenFault(OpenFault fault, const QString& systemText);

} // namespace zmp::link
