// The authenticated link end to end (issue 16; docs/protocol.md, "Authentication"): a keyed
// console Link and a keyed zmp-robot-sim process, through a relay on the loopback that plays
// the attacker on the radio channel: it injects frames under another key and untagged ones,
// alters genuine frames (their CRC made to match again), plays genuine frames again at once,
// holds one back and delivers it late, and plays a frame of an earlier session in a later one.
// Each is rejected by the side it reaches and counted by its reason (the console's
// link::LinkStatistics, the robot's summary on standard error), and the genuine walk of
// commands goes on, the robot never holding. A keyed robot refuses an unkeyed console and the
// other way round, in words; zmpctl walk --key walks 2 steps against zmp-robot-sim --key.
// Oracle for the frames: COBS and the frame layout written here from the specification.
#include "tst_KeyFile.h"
#include "tst_ProgramRun.h"
#include "tst_RobotSimProcess.h"

#include "link/Encoder.h"
#include "link/Link.h"
#include "link/TcpTransport.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QTcpServer>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QtTest>

#include <zmp_wire.h>

#include <deque>
#include <functional>
#include <memory>

using namespace zmp;
using zmp::test::RobotSimProcess;

namespace {

using Bytes = QByteArray;

const link::LinkKey kKey{0x10, 0x21, 0x32, 0x43, 0x54, 0x65, 0x76, 0x87,
                         0x98, 0xA9, 0xBA, 0xCB, 0xDC, 0xED, 0xFE, 0x0F};
const link::LinkKey kOtherKey{1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2};

// COBS, as docs/protocol.md states it (frames are shorter than 254 bytes).
Bytes cobsDecode(const Bytes& in) {
    Bytes out;
    int i = 0;
    while (i < in.size()) {
        const int code = static_cast<unsigned char>(in[i++]);
        out += in.mid(i, code - 1);
        i += code - 1;
        if (i < in.size()) {
            out += '\0';
        }
    }
    return out;
}

Bytes cobsEncode(const Bytes& in) {
    Bytes out(1, '\0');
    int codeAt = 0;
    char code = 1;
    for (const char c : in) {
        if (c == 0) {
            out[codeAt] = code;
            codeAt = static_cast<int>(out.size());
            out += '\0';
            code = 1;
        } else {
            out += c;
            ++code;
        }
    }
    out[codeAt] = code;
    return out + '\0';
}

/// A frame with one bit of its payload flipped and its CRC made to match again: only the tag
/// can tell.
Bytes altered(const Bytes& wire, int bit) {
    Bytes frame = cobsDecode(wire.chopped(1));
    Bytes payload = frame.chopped(4);
    payload[bit / 8] = static_cast<char>(payload[bit / 8] ^ (1 << (bit % 8)));
    const std::uint32_t crc =
        zmp_crc32c(reinterpret_cast<const std::uint8_t*>(payload.constData()), payload.size());
    for (int i = 0; i < 4; ++i) {
        payload += static_cast<char>((crc >> (8 * i)) & 0xFF);
    }
    return cobsEncode(payload);
}

/// The type byte of a frame as it travels (tag bit included): the byte after COBS's first code.
unsigned typeOf(const Bytes& wire) {
    return wire.size() > 1 ? static_cast<unsigned char>(wire[1]) : 0u;
}

/// Splits a byte stream into frames (each ending with its 0x00).
struct Framer {
    Bytes pending;
    template <class F> void feed(const Bytes& bytes, F&& onFrame) {
        pending += bytes;
        qsizetype end;
        while ((end = pending.indexOf('\0')) >= 0) {
            const Bytes frame = pending.left(end + 1);
            pending.remove(0, end + 1);
            if (frame.size() > 1) {
                onFrame(frame);
            }
        }
    }
};

/// The attacker between the console and the robot: one connection up to zmp-robot-sim, kept
/// across the console's reconnections; every frame either way seen, recorded and passed on,
/// unless a hook holds it.
class Relay {
public:
    explicit Relay(quint16 robotPort) {
        up_.connectToHost(QStringLiteral("127.0.0.1"), robotPort);
        QObject::connect(&up_, &QTcpSocket::readyRead, [this] {
            fromRobot_.feed(up_.readAll(), [this](const Bytes& f) {
                robotFrames.push_back(f);
                if (down_) {
                    down_->write(f);
                }
            });
        });
        QObject::connect(&server_, &QTcpServer::newConnection, [this] {
            while (QTcpSocket* s = server_.nextPendingConnection()) {
                down_ = s;
                fromConsole_ = {};
                QObject::connect(s, &QTcpSocket::readyRead, [this, s] {
                    fromConsole_.feed(s->readAll(), [this](const Bytes& f) { consoleFrame(f); });
                });
            }
        });
        server_.listen(QHostAddress::LocalHost);
    }
    bool connected() { return up_.waitForConnected(10000); }
    quint16 port() const { return server_.serverPort(); }

    void toRobot(const Bytes& frame) { up_.write(frame); }
    void toConsole(const Bytes& frame) {
        if (down_) {
            down_->write(frame);
        }
    }

    std::vector<Bytes> consoleFrames; ///< every console frame passed on, in order
    std::vector<Bytes> robotFrames;
    /// Returns true to hold the frame back (it is then not passed on).
    std::function<bool(const Bytes&)> holdConsoleFrame;

private:
    void consoleFrame(const Bytes& f) {
        if (holdConsoleFrame && holdConsoleFrame(f)) {
            return;
        }
        consoleFrames.push_back(f);
        up_.write(f);
    }
    QTcpSocket up_;
    QTcpServer server_;
    QPointer<QTcpSocket> down_;
    Framer fromRobot_, fromConsole_;
};

/// A console Link that answers every sensor frame with a command holding the servo positions.
std::unique_ptr<link::Link> consoleLink(quint16 port, const std::optional<link::LinkKey>& key) {
    link::LinkSettings settings;
    settings.key = key;
    settings.watchdogTimeout = std::chrono::milliseconds(2000); // a loaded machine stalls
    auto tcp = std::make_unique<link::TcpTransport>(QStringLiteral("127.0.0.1"), port);
    auto l = std::make_unique<link::Link>(std::move(tcp), settings);
    link::Link* raw = l.get();
    QObject::connect(raw, &link::Link::sensorFrameReceived, raw,
                     [raw](const link::ReceivedSensorFrame& f) {
                         if (f.frame.servoPositions && !f.frame.has(link::HoldActive)) {
                             raw->send(link::JointCommand{f.seq, *f.frame.servoPositions});
                         }
                     });
    return l;
}

/// The counter of `what` ("bad tags", "replayed", ...) in zmp-robot-sim's summary line.
int robotCount(const QByteArray& err, const QString& what) {
    const QRegularExpression re(QStringLiteral("(\\d+) ") + QRegularExpression::escape(what));
    const auto m = re.match(QString::fromUtf8(err));
    return m.hasMatch() ? m.captured(1).toInt() : -1;
}

QStringList simArguments(const QString& keyFile) {
    QStringList a{"--tcp", "0", "--priority", "0"};
    if (!keyFile.isEmpty()) {
        a << "--key" << keyFile;
    }
    return a;
}

quint16 tcpPortOf(RobotSimProcess& sim) {
    const QString address = sim.line(QStringLiteral("tcp"));
    return address.mid(address.lastIndexOf(QLatin1Char(':')) + 1).toUShort();
}

} // namespace

class TestAuthLink : public QObject {
    Q_OBJECT
private slots:
    void injectedAlteredReplayedStaleAndOtherSessionFramesAreRejectedByReason() {
        QTemporaryDir dir;
        const QString keyFile = test::writeKeyFile(dir, QStringLiteral("robot.key"), kKey);
        RobotSimProcess sim(QStringLiteral(ZMP_ROBOT_SIM_PATH), simArguments(keyFile));
        const quint16 robotPort = tcpPortOf(sim);
        QVERIFY2(robotPort != 0, sim.err.constData());
        QVERIFY(sim.waitForError(QStringLiteral("link authenticated")));
        Relay relay(robotPort);
        QVERIFY(relay.connected());
        auto console = consoleLink(relay.port(), kKey);
        QSignalSpy established(console.get(), &link::Link::established);
        console->open();
        QVERIFY(established.wait(20000));
        QCOMPARE(console->statistics().authenticated, true);
        const auto commands = [&relay] {
            return std::count_if(relay.consoleFrames.begin(), relay.consoleFrames.end(),
                                 [](const Bytes& f) { return typeOf(f) == 0xA0; });
        };
        QTRY_VERIFY_WITH_TIMEOUT(commands() >= 20, 20000);

        // Towards the robot. Injected: a command under another key, and one without a tag.
        link::Authenticator stranger(link::Role::Console, kOtherKey);
        stranger.adopt(link::Nonce{}, link::Nonce{}, 0);
        link::Encoder forger(5000);
        forger.attach(stranger);
        forger.encode(link::Hold{link::HoldMode::Release}); // past the lead-in
        const link::JointCommand bogus{0, {0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5}};
        const auto forged = forger.encode(bogus);
        relay.toRobot(Bytes(reinterpret_cast<const char*>(forged.data.data()),
                            static_cast<qsizetype>(forged.size)));
        link::Encoder plain(6000);
        plain.encode(bogus); // past the lead-in
        const auto untagged = plain.encode(bogus);
        relay.toRobot(Bytes(reinterpret_cast<const char*>(untagged.data.data()),
                            static_cast<qsizetype>(untagged.size)));
        // Altered: a genuine command with one bit of a target flipped (CRC matching again).
        const Bytes genuine = relay.consoleFrames.back();
        relay.toRobot(altered(genuine, 6 * 8 + 3));
        // Replayed: a genuine command again, twice.
        Bytes command;
        for (auto it = relay.consoleFrames.rbegin(); command.isEmpty(); ++it) {
            if (typeOf(*it) == 0xA0) {
                command = *it;
            }
        }
        relay.toRobot(command);
        relay.toRobot(command);
        // Stale: the next command held back, then delivered after later frames.
        Bytes held;
        relay.holdConsoleFrame = [&held](const Bytes& f) {
            if (held.isEmpty() && typeOf(f) == 0xA0) {
                held = f;
                return true;
            }
            return false;
        };
        const auto before = relay.consoleFrames.size();
        QTRY_VERIFY_WITH_TIMEOUT(!held.isEmpty() && relay.consoleFrames.size() >= before + 5,
                                 20000);
        relay.holdConsoleFrame = {};
        relay.toRobot(held);

        // Towards the console: a sensor frame played again, and one altered.
        QTRY_VERIFY_WITH_TIMEOUT(relay.robotFrames.size() >= 10, 20000);
        Bytes sensor;
        for (auto it = relay.robotFrames.rbegin(); sensor.isEmpty(); ++it) {
            if (typeOf(*it) == 0x90) {
                sensor = *it;
            }
        }
        const link::AuthStats consoleBefore = console->statistics().unauthentic;
        relay.toConsole(sensor);
        relay.toConsole(altered(sensor, 12 * 8)); // a force reading
        QTRY_COMPARE_WITH_TIMEOUT(console->statistics().unauthentic.replayed,
                                  consoleBefore.replayed + 1, 10000);
        QTRY_COMPARE_WITH_TIMEOUT(console->statistics().unauthentic.badMac,
                                  consoleBefore.badMac + 1, 10000);

        // Another session: the console says HELLO again (a new nonce, a new session); a
        // command of the first session played in the second.
        const Bytes firstSession = command;
        console->close();
        QSignalSpy again(console.get(), &link::Link::established);
        console->open();
        QVERIFY(again.wait(20000));
        const auto commandsNow = commands();
        QTRY_VERIFY_WITH_TIMEOUT(commands() >= commandsNow + 10, 20000);
        relay.toRobot(firstSession);
        // The genuine commands go on after all of it.
        const auto commandsAfter = commands();
        QTRY_VERIFY_WITH_TIMEOUT(commands() >= commandsAfter + 20, 20000);

        QCOMPARE(sim.stop(), 0);
        const QByteArray& err = sim.err;
        QCOMPARE(robotCount(err, QStringLiteral("bad tags")), 2); // injected, altered
        QCOMPARE(robotCount(err, QStringLiteral("untagged")), 1); // injected without a tag
        QCOMPARE(robotCount(err, QStringLiteral("replayed")), 2); // the same command twice
        QCOMPARE(robotCount(err, QStringLiteral("stale")), 1);    // held back
        QCOMPARE(robotCount(err, QStringLiteral("of another session")), 1);
        QVERIFY2(!err.contains("command timeout"), err.constData()); // it never held by itself
        QCOMPARE(console->statistics().received.crcFailures, std::uint32_t{0});
    }

    void aKeyedRobotRefusesAnUnkeyedConsoleAndTheOtherWayRound() {
        QTemporaryDir dir;
        const QString keyFile = test::writeKeyFile(dir, QStringLiteral("robot.key"), kKey);
        {
            RobotSimProcess sim(QStringLiteral(ZMP_ROBOT_SIM_PATH), simArguments(keyFile));
            const quint16 port = tcpPortOf(sim);
            QVERIFY(port != 0);
            auto console = consoleLink(port, std::nullopt);
            QSignalSpy refused(console.get(), &link::Link::robotRefused);
            QSignalSpy established(console.get(), &link::Link::established);
            console->open();
            QVERIFY(refused.wait(20000));
            QVERIFY2(refused.at(0).at(0).toString().contains(QStringLiteral("has no key")),
                     qPrintable(refused.at(0).at(0).toString()));
            QVERIFY(sim.waitForError(QStringLiteral("the console has no key")));
            QCOMPARE(established.count(), 0);
            QCOMPARE(console->statistics().authenticated, false);
        }
        {
            RobotSimProcess sim(QStringLiteral(ZMP_ROBOT_SIM_PATH), simArguments({}));
            const quint16 port = tcpPortOf(sim);
            QVERIFY(port != 0);
            QVERIFY(sim.waitForError(QStringLiteral("link unauthenticated")));
            auto console = consoleLink(port, kKey);
            QSignalSpy refused(console.get(), &link::Link::robotRefused);
            QSignalSpy established(console.get(), &link::Link::established);
            console->open();
            QVERIFY(refused.wait(20000));
            QVERIFY2(refused.at(0).at(0).toString().contains(QStringLiteral("not authenticated")),
                     qPrintable(refused.at(0).at(0).toString()));
            QVERIFY(sim.waitForError(QStringLiteral("the console has a key")));
            QCOMPARE(established.count(), 0);
        }
        {
            // Another key: neither can read the other's tags; the console sees the robot's
            // HELLO fail its check and names the likely cause rather than wait (protocol.md,
            // "Another key").
            RobotSimProcess sim(QStringLiteral(ZMP_ROBOT_SIM_PATH), simArguments(keyFile));
            const quint16 port = tcpPortOf(sim);
            QVERIFY(port != 0);
            auto console = consoleLink(port, kOtherKey);
            QSignalSpy refused(console.get(), &link::Link::robotRefused);
            QSignalSpy established(console.get(), &link::Link::established);
            console->open();
            QVERIFY(refused.wait(20000));
            QVERIFY2(refused.at(0).at(0).toString().contains(
                         QStringLiteral("the robot's HELLO fails its tag: the key is not the "
                                        "robot's")),
                     qPrintable(refused.at(0).at(0).toString()));
            QCOMPARE(established.count(), 0);
            QVERIFY(console->statistics().unauthentic.badMac >= 1);
        }
    }

    void aKeyedWalkEndToEnd() {
        QTemporaryDir dir;
        const QString keyFile = test::writeKeyFile(dir, QStringLiteral("robot.key"), kKey);
        RobotSimProcess sim(QStringLiteral(ZMP_ROBOT_SIM_PATH), simArguments(keyFile));
        const QString address = sim.line(QStringLiteral("tcp"));
        QVERIFY(!address.isEmpty());
        test::ProgramOptions options;
        options.timeout_ms = 170000;
        const auto walk = test::runProgram(QStringLiteral(ZMPCTL_PATH),
                                           // The link's watchdog wide: a loaded machine must not
                                           // end the walk (3 periods, 30 ms, is tested elsewhere);
                                           // the robot's own watchdog stays 500 ms.
                                           {"walk", "--tcp", address, "--key", keyFile, "--steps",
                                            "2", "--timeout", "150", "--loop-priority", "0",
                                            "--watchdog-ms", "2000", "--json"},
                                           options);
        QVERIFY2(walk.exitCode == 0, qPrintable(walk.err + walk.outText()));
        const QJsonObject summary = QJsonDocument::fromJson(walk.out).object();
        QCOMPARE(summary.value(QStringLiteral("ended")).toString(), QStringLiteral("walked"));
        const QJsonObject l = summary.value(QStringLiteral("link")).toObject();
        QCOMPARE(l.value(QStringLiteral("authenticated")).toBool(), true);
        QCOMPARE(l.value(QStringLiteral("bad_mac")).toInt(-1), 0);
        QCOMPARE(l.value(QStringLiteral("replayed")).toInt(-1), 0);
        QVERIFY(l.value(QStringLiteral("sensor_frames")).toInt() > 100);

        // The same robot, a console without the key: refused at once, in words, exit 9.
        const auto unkeyed = test::runProgram(
            QStringLiteral(ZMPCTL_PATH),
            {"walk", "--tcp", address, "--steps", "2", "--loop-priority", "0", "--json"}, options);
        QCOMPARE(unkeyed.exitCode, 9);
        const QJsonObject refused = QJsonDocument::fromJson(unkeyed.out).object();
        QCOMPARE(refused.value(QStringLiteral("ended")).toString(), QStringLiteral("refused"));
        QCOMPARE(
            refused.value(QStringLiteral("link")).toObject().value(QStringLiteral("authenticated")),
            QJsonValue(false));
        QVERIFY2(unkeyed.err.contains(QStringLiteral("has no key")) ||
                     refused.value(QStringLiteral("reason"))
                         .toString()
                         .contains(QStringLiteral("has no key")),
                 qPrintable(unkeyed.err + QString::fromUtf8(unkeyed.out)));

        // A console with another key: refused too, exit 9, the cause named.
        const QString otherFile = test::writeKeyFile(dir, QStringLiteral("other.key"), kOtherKey);
        const auto other = test::runProgram(QStringLiteral(ZMPCTL_PATH),
                                            {"walk", "--tcp", address, "--key", otherFile,
                                             "--steps", "2", "--loop-priority", "0", "--json"},
                                            options);
        QCOMPARE(other.exitCode, 9);
        QCOMPARE(QJsonDocument::fromJson(other.out).object().value("ended").toString(),
                 QStringLiteral("refused"));
        QVERIFY2((other.err + other.outText()).contains(QStringLiteral("fails its tag")),
                 qPrintable(other.err + other.outText()));
        QCOMPARE(sim.stop(), 0);
        QVERIFY(robotCount(sim.err, QStringLiteral("bad tags")) >= 1);
    }
};

QTEST_GUILESS_MAIN(TestAuthLink)
#include "tst_AuthLink.moc"
