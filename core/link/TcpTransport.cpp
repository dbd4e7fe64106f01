#include "link/TcpTransport.h"

#include "link/DeviceIo.h"

#include <QSignalBlocker>

namespace zmp::link {

TcpTransport::TcpTransport(QString host, quint16 port, QObject* parent)
    : Transport(parent)
    , host_(std::move(host))
    , port_(port) {
    connect(&socket_, &QTcpSocket::connected, this, [this] {
        socket_.setSocketOption(QAbstractSocket::LowDelayOption, 1);
        attemptSucceeded();
    });
    connect(&socket_, &QTcpSocket::readyRead, this, &TcpTransport::onReadyRead);
    connect(&socket_, &QTcpSocket::errorOccurred, this, &TcpTransport::onError);
    connect(&socket_, &QTcpSocket::disconnected, this,
            [this] { connectionLost(tr("%1: the server closed the connection").arg(describe())); });
}

TcpTransport::~TcpTransport() {
    const QSignalBlocker blocker(socket_); // no loss to report from a destructor
    socket_.abort();
}

QString TcpTransport::describe() const {
    return tr("tcp %1:%2").arg(host_).arg(port_);
}

Transport::Attempt TcpTransport::attemptOpen(QString& error) {
    if (port_ == 0) {
        error = tr("TCP port 0 is not a server's port");
        return Attempt::Failed;
    }
    socket_.abort();
    socket_.connectToHost(host_, port_);
    return Attempt::Pending;
}

void TcpTransport::release() {
    // abort() rather than close(): nothing is left to flush towards a lost peer, and abort
    // emits no disconnected() of its own once the socket is already unconnected.
    if (socket_.state() != QAbstractSocket::UnconnectedState) {
        const QSignalBlocker blocker(socket_);
        socket_.abort();
    }
}

bool TcpTransport::write(std::span<const std::uint8_t> bytes) {
    if (!isOpen()) {
        return false;
    }
    return writeNow(socket_, bytes);
}

void TcpTransport::onReadyRead() {
    readArrived(socket_, [this](const QByteArray& bytes, qint64 ns) { deliver(bytes, ns); });
}

void TcpTransport::onError(QAbstractSocket::SocketError error) {
    const QString reason = tr("%1: %2").arg(describe(), socket_.errorString());
    if (isOpen()) {
        if (error != QAbstractSocket::RemoteHostClosedError) { // disconnected() reports that
            connectionLost(reason);
        }
    } else if (state() == State::Opening) {
        const OpenFault fault = tcpOpenFault(error);
        noteFault(fault);
        attemptFailed(tr("%1: %2").arg(describe(), explainOpenFault(fault, socket_.errorString())));
    }
}

} // namespace zmp::link
