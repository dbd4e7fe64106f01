// The TCP client transport against a real QTcpServer on the loopback, playing a ser2net-style
// bridge with the robot behind it (core/link's RobotEndpoint): round trips, the bridge dropping
// the connection and taking it again, the bridge gone entirely (retries on a timer, no spinning),
// a manual close cancelling reconnection.
#include "tst_LinkRobotSide.h"

#include "link/Link.h"
#include "link/TcpTransport.h"

#include <QSignalSpy>
#include <QTcpServer>
#include <QTcpSocket>
#include <QtTest>

#include <time.h>

using namespace zmp::link;
using zmp::link::test::RobotSide;

namespace {

double processCpuS() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

/// A bridge: one client at a time, its bytes to the robot and the robot's bytes to it.
struct Bridge {
    QTcpServer server;
    QPointer<QTcpSocket> client;
    RobotSide robot{[this](std::span<const std::uint8_t> b) {
        if (client) {
            client->write(reinterpret_cast<const char*>(b.data()), static_cast<qint64>(b.size()));
            client->flush();
        }
    }};

    Bridge() {
        QObject::connect(&server, &QTcpServer::newConnection, [this] {
            while (QTcpSocket* s = server.nextPendingConnection()) {
                client = s;
                QObject::connect(s, &QTcpSocket::readyRead, [this, s] {
                    const QByteArray b = s->readAll();
                    robot.receive({reinterpret_cast<const std::uint8_t*>(b.data()),
                                   static_cast<std::size_t>(b.size())});
                });
            }
        });
    }

    bool listen(quint16 port = 0) { return server.listen(QHostAddress::LocalHost, port); }
};

std::unique_ptr<Link> linkTo(quint16 port, TcpTransport** transport = nullptr) {
    auto tcp = std::make_unique<TcpTransport>(QStringLiteral("127.0.0.1"), port);
    tcp->setRetryDelays(std::chrono::milliseconds(20), std::chrono::milliseconds(200));
    if (transport) {
        *transport = tcp.get();
    }
    return std::make_unique<Link>(std::move(tcp));
}

} // namespace

class TestTcpLink : public QObject {
    Q_OBJECT
private slots:
    void roundTripsThroughABridge() {
        Bridge bridge;
        QVERIFY(bridge.listen());
        auto link = linkTo(bridge.server.serverPort());
        QSignalSpy established(link.get(), &Link::established);
        link->open();
        QVERIFY(established.wait(5000));
        connect(link.get(), &Link::sensorFrameReceived, this, [&](const ReceivedSensorFrame& f) {
            QVERIFY(test::isIntact(f.frame));
            link->send(JointCommand{f.seq, *f.frame.servoPositions});
        });
        bridge.robot.startStreaming(std::chrono::milliseconds(2));
        QVERIFY(test::runUntil([&] { return bridge.robot.commands.size() >= 200; }, 10000));
        bridge.robot.stopStreaming();
        const LinkStatistics st = link->statistics();
        QCOMPARE(st.received.crcFailures + st.received.framingErrors, std::uint32_t{0});
        QCOMPARE(st.received.seqGaps, std::uint32_t{0});
        QCOMPARE(bridge.robot.endpoint.stats().seqGaps, std::uint32_t{0});
    }

    void bridgeDropsTheConnectionThenTakesItAgain() {
        Bridge bridge;
        QVERIFY(bridge.listen());
        auto link = linkTo(bridge.server.serverPort());
        QSignalSpy established(link.get(), &Link::established);
        QSignalSpy lost(link.get(), &Link::linkLost);
        link->open();
        QVERIFY(established.wait(5000));
        bridge.client->disconnectFromHost();
        QVERIFY(lost.wait(3000));
        QVERIFY(established.wait(5000)); // the server still listens: the client comes back
        QCOMPARE(link->statistics().reconnections, std::uint32_t{1});
    }

    void bridgeGoneRetriesOnATimerWithoutSpinning() {
        Bridge bridge;
        QVERIFY(bridge.listen());
        const quint16 port = bridge.server.serverPort();
        TcpTransport* tcp = nullptr;
        auto link = linkTo(port, &tcp);
        QSignalSpy established(link.get(), &Link::established);
        link->open();
        QVERIFY(established.wait(5000));
        int attempts = 0;
        QString reason;
        connect(tcp, &Transport::stateChanged, this, [&](Transport::State s, const QString& why) {
            if (s == Transport::State::Reconnecting) {
                ++attempts;
                reason = why;
            }
        });
        bridge.server.close();
        bridge.client->abort();
        const double cpu0 = processCpuS();
        const qint64 wall0 = monotonicNs();
        QTRY_VERIFY_WITH_TIMEOUT(attempts >= 6, 10000);
        const double cpu = processCpuS() - cpu0;
        const double wall = static_cast<double>(monotonicNs() - wall0) * 1e-9;
        qInfo("outage: %.3f s of wall time, %.4f s of CPU, %d attempts, last: %s", wall, cpu,
              attempts, qPrintable(reason));
        QVERIFY2(cpu < 0.1 * wall, qPrintable(QString("%1 s of CPU in %2 s").arg(cpu).arg(wall)));
        QVERIFY(reason.contains(QString::number(port)));
        QCOMPARE(link->state(), Link::State::Connecting);

        QVERIFY(bridge.listen(port));
        QVERIFY(established.wait(5000));
    }

    void manualCloseCancelsReconnection() {
        Bridge bridge;
        QVERIFY(bridge.listen());
        const quint16 port = bridge.server.serverPort();
        TcpTransport* tcp = nullptr;
        auto link = linkTo(port, &tcp);
        QSignalSpy established(link.get(), &Link::established);
        link->open();
        QVERIFY(established.wait(5000));
        bridge.server.close();
        bridge.client->abort();
        QTRY_COMPARE(tcp->state(), Transport::State::Reconnecting);
        link->close();
        QVERIFY(bridge.listen(port));
        QSignalSpy connections(&bridge.server, &QTcpServer::newConnection);
        QVERIFY(!connections.wait(500));
        QCOMPARE(tcp->state(), Transport::State::Closed);
    }
};

QTEST_GUILESS_MAIN(TestTcpLink)
#include "tst_TcpLink.moc"
