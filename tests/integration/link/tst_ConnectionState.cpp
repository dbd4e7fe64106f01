// Where the connection stands and why, as link::ConnectionMonitor says it from the real
// transports (docs/reliability.md, "Connection states"): a missing serial path, a device this
// user may not open, a closed TCP port and a host that does not resolve each say so, with the
// retries and the next attempt's time; an established link that loses its far end reconnects.
#include "link/ConnectionMonitor.h"
#include "link/InProcessTransport.h"
#include "link/MonotonicClock.h"
#include "link/SerialTransport.h"
#include "link/TcpTransport.h"
#include "tst_LinkRobotSide.h"

#include <QSignalSpy>
#include <QTcpServer>
#include <QTemporaryDir>
#include <QtTest>

#include <pty.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace zmp::link;
using Phase = ConnectionState::Phase;

namespace {

std::unique_ptr<Link> linkOn(std::unique_ptr<Transport> transport) {
    transport->setRetryDelays(std::chrono::milliseconds(20), std::chrono::milliseconds(200));
    return std::make_unique<Link>(std::move(transport));
}

std::unique_ptr<Link> serialLink(const QString& path) {
    return linkOn(std::make_unique<SerialTransport>(SerialSettings{path, 115200, false}));
}

qint64 openedAtNs = 0;

/// Opens the link and waits until its monitor reports a failed attempt (or 20 s).
ConnectionState firstFailure(Link& link, ConnectionMonitor& monitor) {
    openedAtNs = monotonicNs();
    link.open();
    [[maybe_unused]] const bool failed =
        test::runUntil([&] { return monitor.state().failedAttempts > 0; }, 20000);
    return monitor.state();
}

void verifyRetrying(const ConnectionState& s) {
    QCOMPARE(s.phase, Phase::Connecting);
    QVERIFY(s.failedAttempts >= 1);
    QVERIFY(s.nextAttemptNs.has_value());
    QVERIFY(*s.nextAttemptNs > openedAtNs); // after the attempt that failed, not a stale time
}

} // namespace

class TestConnectionState : public QObject {
    Q_OBJECT
private slots:
    void aMissingPathSaysNoSuchDevice() {
        QTemporaryDir dir;
        auto link = serialLink(dir.filePath(QStringLiteral("ttyNOTHERE")));
        ConnectionMonitor monitor(*link);
        QCOMPARE(monitor.state().phase, Phase::Disconnected);
        const ConnectionState s = firstFailure(*link, monitor);
        verifyRetrying(s);
        QCOMPARE(s.fault, OpenFault::NotFound);
        QVERIFY2(s.reason.contains(QStringLiteral("no such device")), qPrintable(s.reason));
        QVERIFY(s.reason.contains(QStringLiteral("ttyNOTHERE")));
        // It keeps trying, one attempt per delay, and says how many failed.
        QVERIFY(test::runUntil([&] { return monitor.state().failedAttempts >= 3; }, 20000));
        link->close();
        QCOMPARE(monitor.state().phase, Phase::Disconnected);
        QVERIFY(!monitor.state().nextAttemptNs);
    }

    // A pseudo-terminal of mode 000. Root opens it all the same: then this cannot be seen here
    // and tst_open_fault checks the mapping of EACCES to its text instead.
    void aDeviceOfMode000SaysTheDialoutGroup() {
        if (::geteuid() == 0) {
            QSKIP("running as root: a mode-000 device opens all the same (tst_open_fault "
                  "checks EACCES's text)");
        }
        int master = -1;
        int slave = -1;
        char name[128] = {};
        QVERIFY(::openpty(&master, &slave, name, nullptr, nullptr) == 0);
        QVERIFY(::chmod(name, 0) == 0);
        auto link = serialLink(QString::fromLocal8Bit(name));
        ConnectionMonitor monitor(*link);
        const ConnectionState s = firstFailure(*link, monitor);
        verifyRetrying(s);
        QCOMPARE(s.fault, OpenFault::PermissionDenied);
        QVERIFY2(s.reason.contains(QStringLiteral("sudo adduser $USER dialout")),
                 qPrintable(s.reason));
        link->close();
        ::close(slave);
        ::close(master);
    }

    void aClosedTcpPortSaysRefused() {
        quint16 port = 0;
        {
            QTcpServer server; // a port that was free a moment ago, closed again
            QVERIFY(server.listen(QHostAddress::LocalHost, 0));
            port = server.serverPort();
        }
        auto link = linkOn(std::make_unique<TcpTransport>(QStringLiteral("127.0.0.1"), port));
        ConnectionMonitor monitor(*link);
        const ConnectionState s = firstFailure(*link, monitor);
        verifyRetrying(s);
        QCOMPARE(s.fault, OpenFault::Refused);
        QVERIFY2(s.reason.contains(QStringLiteral("connection refused")), qPrintable(s.reason));
        QVERIFY(s.reason.contains(QString::number(port)));
        link->close();
    }

    void anUnresolvableHostSaysSo() {
        // .invalid never resolves (RFC 2606).
        auto link =
            linkOn(std::make_unique<TcpTransport>(QStringLiteral("no-such-robot.invalid"), 5555));
        ConnectionMonitor monitor(*link);
        const ConnectionState s = firstFailure(*link, monitor);
        verifyRetrying(s);
        QCOMPARE(s.fault, OpenFault::HostNotFound);
        QVERIFY2(s.reason.contains(QStringLiteral("does not resolve")), qPrintable(s.reason));
        link->close();
    }

    void connectedThenTheFarEndGoesThenComesBack() {
        auto pair = InProcessTransport::createPair();
        InProcessTransport* robotEnd = pair.second.get();
        robotEnd->setRetryDelays(std::chrono::milliseconds(10), std::chrono::milliseconds(50));
        auto link = linkOn(std::move(pair.first));
        test::RobotSide robot([robotEnd](std::span<const std::uint8_t> b) { robotEnd->write(b); });
        QObject::connect(robotEnd, &Transport::bytesReceived,
                         [&robot](const QByteArray& bytes, qint64) {
                             robot.receive({reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                            static_cast<std::size_t>(bytes.size())});
                         });
        ConnectionMonitor monitor(*link);
        QSignalSpy changes(&monitor, &ConnectionMonitor::changed);
        robotEnd->open();
        link->open();
        robot.startStreaming(std::chrono::milliseconds(10));
        QVERIFY(test::runUntil([&] { return monitor.state().phase == Phase::Connected; }, 5000));
        QVERIFY(!changes.isEmpty());
        QCOMPARE(changes.first().at(0).value<ConnectionState>().phase, Phase::Connecting);

        robotEnd->close(); // the far end goes away: a reconnection, not a first connection
        QVERIFY(test::runUntil([&] { return monitor.state().phase == Phase::Reconnecting; }, 5000));
        QVERIFY(!monitor.state().reason.isEmpty());
        robotEnd->open();
        QVERIFY(test::runUntil([&] { return monitor.state().phase == Phase::Connected; }, 5000));
        link->close();
        QCOMPARE(monitor.state().phase, Phase::Disconnected);
    }

    void aRefusedRobotSaysWhy() {
        auto pair = InProcessTransport::createPair();
        InProcessTransport* robotEnd = pair.second.get();
        LinkSettings settings;
        settings.expectedRobotId = 42; // the robot below is robot 1
        pair.first->setRetryDelays(std::chrono::milliseconds(20), std::chrono::milliseconds(200));
        Link link(std::move(pair.first), settings);
        test::RobotSide robot([robotEnd](std::span<const std::uint8_t> b) { robotEnd->write(b); });
        QObject::connect(robotEnd, &Transport::bytesReceived,
                         [&robot](const QByteArray& bytes, qint64) {
                             robot.receive({reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                            static_cast<std::size_t>(bytes.size())});
                         });
        ConnectionMonitor monitor(link);
        robotEnd->open();
        link.open();
        QVERIFY(test::runUntil([&] { return monitor.state().phase == Phase::Refused; }, 5000));
        QVERIFY2(monitor.state().reason.contains(QStringLiteral("expected robot 42")),
                 qPrintable(monitor.state().reason));
        link.close();
        QCOMPARE(monitor.state().phase, Phase::Disconnected);
    }
};

QTEST_GUILESS_MAIN(TestConnectionState)
#include "tst_ConnectionState.moc"
