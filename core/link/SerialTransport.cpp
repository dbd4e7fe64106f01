#include "link/SerialTransport.h"

#include "link/DeviceIo.h"
#include "link/LowLatency.h"

#include <QFile>
#include <QSerialPortInfo>
#include <QSignalBlocker>

#include <cerrno>

#include <unistd.h>

namespace zmp::link {

SerialTransport::SerialTransport(SerialSettings settings, QObject* parent)
    : Transport(parent)
    , settings_(std::move(settings)) {
    connect(&port_, &QSerialPort::readyRead, this, &SerialTransport::onReadyRead);
    connect(&port_, &QSerialPort::errorOccurred, this, &SerialTransport::onError);
}

SerialTransport::~SerialTransport() {
    const QSignalBlocker blocker(port_); // no loss to report from a destructor
    port_.close();
}

QString SerialTransport::describe() const {
    return tr("serial %1 at %2 baud").arg(settings_.port).arg(settings_.baudRate);
}

QString SerialTransport::resolvePort() const {
    if (!serialNumber_.isEmpty()) {
        for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) {
            if (info.serialNumber() == serialNumber_) {
                return info.systemLocation();
            }
        }
    }
    return settings_.port;
}

Transport::Attempt SerialTransport::attemptOpen(QString& error) {
    if (settings_.baudRate <= 0) {
        error = tr("baud rate %1 is not positive").arg(settings_.baudRate);
        return Attempt::Failed;
    }
    port_.setPortName(resolvePort());
    if (!port_.open(QIODevice::ReadWrite)) {
        // Qt says PermissionError for EACCES and EBUSY alike: access(2) tells them apart.
        const QByteArray path = QFile::encodeName(port_.portName().startsWith(QLatin1Char('/'))
                                                      ? port_.portName()
                                                      : QStringLiteral("/dev/") + port_.portName());
        const int accessErrno = ::access(path.constData(), R_OK | W_OK) == 0 ? 0 : errno;
        const OpenFault fault = serialOpenFault(port_.error(), accessErrno);
        noteFault(fault);
        error = tr("cannot open %1: %2")
                    .arg(port_.portName(), explainOpenFault(fault, port_.errorString()));
        return Attempt::Failed;
    }
    if (!port_.setBaudRate(settings_.baudRate) || !port_.setDataBits(QSerialPort::Data8) ||
        !port_.setParity(QSerialPort::NoParity) || !port_.setStopBits(QSerialPort::OneStop) ||
        !port_.setFlowControl(QSerialPort::NoFlowControl)) {
        error = tr("cannot set %1 to %2 baud 8N1: %3")
                    .arg(port_.portName())
                    .arg(settings_.baudRate)
                    .arg(port_.errorString());
        return Attempt::Failed;
    }
    lowLatencyNote_ = settings_.lowLatency ? setLowLatency(static_cast<int>(port_.handle()))
                                           : tr("low-latency flag not asked for");
    // Remember the device, not the name, when it has an identity: it may come back elsewhere.
    const QSerialPortInfo info(port_);
    if (!info.serialNumber().isEmpty()) {
        serialNumber_ = info.serialNumber();
    }
    port_.clearError();
    return Attempt::Opened;
}

void SerialTransport::release() {
    if (port_.isOpen()) {
        port_.close();
    }
    port_.clearError();
}

bool SerialTransport::write(std::span<const std::uint8_t> bytes) {
    if (!isOpen()) {
        return false;
    }
    // A command goes to the device at once: with nothing of ours still queued in QSerialPort,
    // one write(2) on its descriptor skips its ring buffer and write notifier on the loop's
    // latency path (docs/performance.md). Whatever the kernel does not take now, and any
    // error, goes the usual way, so ordering and error reporting stay QSerialPort's.
    if (port_.bytesToWrite() == 0) {
        const ssize_t n = ::write(static_cast<int>(port_.handle()), bytes.data(), bytes.size());
        if (n == static_cast<ssize_t>(bytes.size())) {
            return true;
        }
        if (n > 0) {
            bytes = bytes.subspan(static_cast<std::size_t>(n));
        }
    }
    return writeNow(port_, bytes);
}

void SerialTransport::onReadyRead() {
    readArrived(port_, [this](const QByteArray& bytes, qint64 ns) { deliver(bytes, ns); });
}

void SerialTransport::onError(QSerialPort::SerialPortError error) {
    if (error == QSerialPort::NoError || !isOpen()) {
        return;
    }
    if (error == QSerialPort::ReadError || error == QSerialPort::ResourceError ||
        error == QSerialPort::WriteError) {
        // Closing here stops Qt 6.4's ReadError loop on a vanished pseudo-terminal.
        connectionLost(tr("%1 lost: %2").arg(port_.portName(), port_.errorString()));
    }
}

} // namespace zmp::link
