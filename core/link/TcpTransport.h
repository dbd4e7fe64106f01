#pragma once
// TCP client, for Wi-Fi serial bridges (ser2net-style raw TCP): the same bytes as on the serial
// line, the same reconnection as the serial transport. Nagle's algorithm is off (a command must
// not wait for the next one).

#include "link/Transport.h"

#include <QTcpSocket>

namespace zmp::link {

class TcpTransport : public Transport {
    Q_OBJECT
public:
    TcpTransport(QString host, quint16 port, QObject* parent = nullptr);
    ~TcpTransport() override;

    bool write(std::span<const std::uint8_t> bytes) override;
    [[nodiscard]] QString describe() const override;

protected:
    Attempt attemptOpen(QString& error) override;
    void release() override;

private:
    void onReadyRead();
    void onError(QAbstractSocket::SocketError error);

    QString host_;
    quint16 port_;
    QTcpSocket socket_{this}; // a child: moves with the transport to the loop's thread
};

} // namespace zmp::link
