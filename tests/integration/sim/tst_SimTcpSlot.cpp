// zmp-robot-sim's one TCP console slot (issue 12): a client that connects and sends no valid
// frame is replaced by the next one once it has been silent for --idle-client-ms (it held the
// slot forever); a newcomer is still turned away while the first is within that time; --bind
// on an address other machines reach is warned about on standard error (the protocol is not
// authenticated). Oracle: the HELLO the simulator announces to whoever holds the line, after
// the lead-in every transmitter sends on a line newly opened (docs/protocol.md), decoded by a
// fresh core/link Decoder (without the lead-in it lost the newcomer's HELLO).
#include "link/Decoder.h"
#include "tst_Patience.h"

#include <QElapsedTimer>
#include <QProcess>
#include <QTcpSocket>
#include <QtTest>

#include <memory>

using namespace zmp;

namespace {

class Sim {
public:
    explicit Sim(const QStringList& arguments) {
        process.setProcessChannelMode(QProcess::ForwardedErrorChannel); // its events, for a failure
        process.start(QStringLiteral(ZMP_ROBOT_SIM_PATH), arguments);
    }
    ~Sim() {
        process.terminate();
        if (!process.waitForFinished(10000)) {
            process.kill();
            process.waitForFinished();
        }
    }
    /// The TCP port it printed ("tcp ADDRESS:PORT"), 0 if none came.
    quint16 port() {
        QElapsedTimer t;
        t.start();
        while (t.elapsed() < 30000 && !out.contains('\n')) {
            if (!process.waitForReadyRead(1000) && process.state() == QProcess::NotRunning) {
                break;
            }
            out += process.readAllStandardOutput();
        }
        const QByteArray line = out.left(out.indexOf('\n'));
        return line.startsWith("tcp ") ? line.mid(line.lastIndexOf(':') + 1).toUShort() : 0;
    }
    QProcess process;
    QByteArray out;
};

/// Connects and waits for the simulator's HELLO: true when it came (this client has the line),
/// false when the connection was closed or nothing came within `timeoutMs`.
bool connectAndHearHello(QTcpSocket& socket, quint16 port, int timeoutMs) {
    socket.connectToHost(QStringLiteral("127.0.0.1"), port);
    if (!socket.waitForConnected(10000)) {
        return false;
    }
    link::Decoder decoder;
    bool hello = false;
    QElapsedTimer t;
    t.start();
    while (!hello && t.elapsed() < timeoutMs && socket.state() == QAbstractSocket::ConnectedState) {
        if (socket.bytesAvailable() == 0 && !socket.waitForReadyRead(100)) {
            continue;
        }
        const QByteArray bytes = socket.readAll();
        decoder.feed(std::span(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                               static_cast<std::size_t>(bytes.size())),
                     [&](const link::Frame& f) {
                         hello = hello || std::holds_alternative<link::Hello>(f.message);
                     });
    }
    return hello;
}

} // namespace

class TestSimTcpSlot : public QObject {
    Q_OBJECT
private slots:
    void aSilentClientIsReplacedByTheNext() {
        Sim sim({"--mode", "realtime", "--priority", "0", "--tcp", "0", "--idle-client-ms", "300"});
        const quint16 port = sim.port();
        QVERIFY2(port != 0, sim.out.constData());
        QTcpSocket silent;
        QVERIFY(connectAndHearHello(silent, port, 20000)); // it has the line, and says nothing
        // Newcomers until one gets the line: before the idle time they are turned away, after
        // it one takes the slot (before the fix, every one was turned away, for ever).
        std::unique_ptr<QTcpSocket> next;
        QElapsedTimer t;
        t.start();
        bool replaced = false;
        while (!replaced && t.elapsed() < 30000) {
            next = std::make_unique<QTcpSocket>();
            replaced = connectAndHearHello(*next, port, 2000);
            if (!replaced) {
                QTest::qWait(50); // polling, not a flood of connections
            }
        }
        QVERIFY(replaced);
        // The silent one was let go.
        QTRY_VERIFY_WITH_TIMEOUT(silent.state() == QAbstractSocket::UnconnectedState,
                                 zmp::test::kPatienceMs);
    }

    void aNewcomerIsTurnedAwayWithinTheIdleTime() {
        Sim sim(
            {"--mode", "realtime", "--priority", "0", "--tcp", "0", "--idle-client-ms", "600000"});
        const quint16 port = sim.port();
        QVERIFY2(port != 0, sim.out.constData());
        QTcpSocket first;
        QVERIFY(connectAndHearHello(first, port, 20000));
        QTcpSocket second;
        QVERIFY(!connectAndHearHello(second, port, 3000));
        QCOMPARE(first.state(), QAbstractSocket::ConnectedState);
    }

    void bindingBeyondLoopbackIsWarnedAbout() {
        QProcess open;
        open.start(QStringLiteral(ZMP_ROBOT_SIM_PATH),
                   {"--tcp", "0", "--bind", "0.0.0.0", "--duration", "0.05", "--priority", "0"});
        QVERIFY(open.waitForFinished(30000));
        const QByteArray err = open.readAllStandardError();
        QCOMPARE(open.exitCode(), 0);
        QVERIFY2(err.contains("warning") && err.contains("not authenticated"), err.constData());

        QProcess loopback;
        loopback.start(
            QStringLiteral(ZMP_ROBOT_SIM_PATH),
            {"--tcp", "0", "--bind", "127.0.0.1", "--duration", "0.05", "--priority", "0"});
        QVERIFY(loopback.waitForFinished(30000));
        QCOMPARE(loopback.exitCode(), 0);
        QVERIFY(!loopback.readAllStandardError().contains("not authenticated"));
    }
};

QTEST_GUILESS_MAIN(TestSimTcpSlot)
#include "tst_SimTcpSlot.moc"
