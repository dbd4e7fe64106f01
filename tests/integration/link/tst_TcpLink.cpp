// The TCP client transport against a real QTcpServer on the loopback, playing a ser2net-style
// bridge with the robot behind it (core/link's RobotEndpoint): round trips, the bridge dropping
// the connection and taking it again, the bridge gone entirely (retries on a timer, no spinning),
// a manual close cancelling reconnection.
#include "tst_LinkOutage.h"
#include "tst_LinkRobotSide.h"
#include "tst_Patience.h"

#include "link/Link.h"
#include "link/TcpTransport.h"

#include <QSignalSpy>
#include <QTcpServer>
#include <QTcpSocket>
#include <QtTest>

using namespace zmp::link;
using zmp::link::test::RobotSide;

namespace {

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

/// A bridge and a console Link connected to it.
struct Session {
    Bridge bridge;
    quint16 port = 0;
    TcpTransport* tcp = nullptr;
    std::unique_ptr<Link> link;

    bool connect() {
        if (!bridge.listen()) {
            return false;
        }
        port = bridge.server.serverPort();
        link = linkTo(port, &tcp);
        QSignalSpy established(link.get(), &Link::established);
        link->open();
        return established.wait(5000);
    }

    /// The bridge goes away entirely: no listener, the connection cut.
    void bridgeGone() {
        bridge.server.close();
        bridge.client->abort();
    }
};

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
        QVERIFY(established.wait(zmp::test::kPatienceMs));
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
        QCOMPARE(bridge.robot.received().seqGaps, std::uint32_t{0});
    }

    void bridgeDropsTheConnectionThenTakesItAgain() {
        Bridge bridge;
        QVERIFY(bridge.listen());
        auto link = linkTo(bridge.server.serverPort());
        QSignalSpy established(link.get(), &Link::established);
        QSignalSpy lost(link.get(), &Link::linkLost);
        link->open();
        QVERIFY(established.wait(zmp::test::kPatienceMs));
        bridge.client->disconnectFromHost();
        QVERIFY(lost.wait(zmp::test::kPatienceMs));
        QVERIFY(established.wait(
            zmp::test::kPatienceMs)); // the server still listens: the client comes back
        QCOMPARE(link->statistics().reconnections, std::uint32_t{1});
    }

    void bridgeGoneRetriesOnATimerWithoutSpinning() {
        Session session;
        QVERIFY(session.connect());
        test::OutageMeter outage(*session.tcp);
        session.bridgeGone();
        outage.start();
        QTRY_VERIFY_WITH_TIMEOUT(outage.attempts >= 6, zmp::test::kPatienceMs);
        outage.stop();
        qInfo("%s", qPrintable(outage.summary()));
        QVERIFY2(outage.quiet(), qPrintable(outage.summary()));
        QVERIFY(outage.lastReason.contains(QString::number(session.port)));
        QCOMPARE(session.link->state(), Link::State::Connecting);

        QSignalSpy established(session.link.get(), &Link::established);
        QVERIFY(session.bridge.listen(session.port));
        QVERIFY(established.wait(zmp::test::kPatienceMs));
    }

    void manualCloseCancelsReconnection() {
        Session session;
        QVERIFY(session.connect());
        session.bridgeGone();
        QTRY_COMPARE(session.tcp->state(), Transport::State::Reconnecting);
        session.link->close();
        QVERIFY(session.bridge.listen(session.port));
        QSignalSpy connections(&session.bridge.server, &QTcpServer::newConnection);
        QVERIFY(!connections.wait(500));
        QCOMPARE(session.tcp->state(), Transport::State::Closed);
    }
};

QTEST_GUILESS_MAIN(TestTcpLink)
#include "tst_TcpLink.moc"
