#include "link/OpenFault.h"

#include <QCoreApplication>

#include <cerrno>

namespace zmp::link {

const char* machineName(OpenFault fault) {
    switch (fault) {
    case OpenFault::None:
        return "none";
    case OpenFault::NotFound:
        return "not-found";
    case OpenFault::PermissionDenied:
        return "permission-denied";
    case OpenFault::Busy:
        return "busy";
    case OpenFault::Refused:
        return "refused";
    case OpenFault::HostNotFound:
        return "host-not-found";
    case OpenFault::TimedOut:
        return "timed-out";
    case OpenFault::Other:
        return "other";
    }
    return "other";
}

OpenFault serialOpenFault(QSerialPort::SerialPortError error, int accessErrno) {
    switch (error) {
    case QSerialPort::NoError:
        return OpenFault::None;
    case QSerialPort::DeviceNotFoundError:
        return OpenFault::NotFound;
    case QSerialPort::PermissionError:
        // Qt folds EACCES, EBUSY and a lock file held by another program into this one.
        return accessErrno == EACCES || accessErrno == EPERM ? OpenFault::PermissionDenied
                                                             : OpenFault::Busy;
    case QSerialPort::TimeoutError:
        return OpenFault::TimedOut;
    default:
        return OpenFault::Other;
    }
}

OpenFault tcpOpenFault(QAbstractSocket::SocketError error) {
    switch (error) {
    case QAbstractSocket::ConnectionRefusedError:
        return OpenFault::Refused;
    case QAbstractSocket::HostNotFoundError:
        return OpenFault::HostNotFound;
    case QAbstractSocket::SocketTimeoutError:
        return OpenFault::TimedOut;
    case QAbstractSocket::SocketAccessError:
        return OpenFault::PermissionDenied;
    default:
        return OpenFault::Other;
    }
}

QString explainOpenFault(OpenFault fault, const QString& systemText) {
    const auto tr = [](const char* text) {
        return QCoreApplication::translate("zmp::link::OpenFault", text);
    };
    QString advice;
    switch (fault) {
    case OpenFault::None:
    case OpenFault::Other:
        return systemText;
    case OpenFault::NotFound:
        advice = tr("no such device: is the robot's adapter plugged in, and is the name right?");
        break;
    case OpenFault::PermissionDenied:
        advice = tr("permission denied: add yourself to the dialout group: sudo adduser $USER "
                    "dialout, then log in again");
        break;
    case OpenFault::Busy:
        advice = tr("the device is in use by another program (busy or locked): close it there");
        break;
    case OpenFault::Refused:
        advice = tr("connection refused: nothing listens on that port (is the bridge or "
                    "zmp-robot-sim running, and is the port right?)");
        break;
    case OpenFault::HostNotFound:
        advice = tr("the host name does not resolve: check its spelling, or give its IP address");
        break;
    case OpenFault::TimedOut:
        advice = tr("no answer in time: is the host on this network?");
        break;
    }
    return systemText.isEmpty() ? advice
                                : advice + QStringLiteral(" (") + systemText + QStringLiteral(")");
}

} // namespace zmp::link
