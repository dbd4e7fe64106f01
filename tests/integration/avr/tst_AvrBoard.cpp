// zmp-avr-board (sim/avr, app/avr-board): the firmware's ELF for the ATmega2560
// (firmware/boards/avr) in simavr, in the loop with the MuJoCo twin, on a real pseudo-terminal.
// The handshake and the stream as a console sees them, decoded by core/link; zmpctl walk
// through the AVR, plain and keyed; the refusals. Oracles: docs/protocol.md (the HELLO's
// fields, one SENSOR frame per 10 ms of the robot's clock), the robot description (its weight
// m·g on the force sensors through their calibration), zmpctl's documented summary and exit
// codes (docs/cli.md).
#include "tst_KeyFile.h"
#include "tst_Patience.h"
#include "tst_ProgramRun.h"
#include "tst_RobotSimProcess.h"

#include "link/Decoder.h"
#include "link/Encoder.h"

#include "robot/DescriptionLoader.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>
#include <QSerialPort>
#include <QTemporaryDir>
#include <QtTest>

#include <array>
#include <cmath>
#include <optional>
#include <vector>

using namespace zmp;

namespace {

const link::LinkKey kKey{0x10, 0x21, 0x32, 0x43, 0x54, 0x65, 0x76, 0x87,
                         0x98, 0xA9, 0xBA, 0xCB, 0xDC, 0xED, 0xFE, 0x0F};
const link::LinkKey kOtherKey{1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2};

/// The robot's key and another, as key files in a folder of their own.
struct KeyFiles {
    QTemporaryDir dir;
    QString robot = test::writeKeyFile(dir, QStringLiteral("robot.key"), kKey);
    QString other = test::writeKeyFile(dir, QStringLiteral("other.key"), kOtherKey);
};

QStringList boardArguments(const QString& keyFile = {}) {
    QStringList a{"--firmware", QStringLiteral(ZMP_AVR_FIRMWARE_PATH)};
    if (!keyFile.isEmpty()) {
        a << "--key" << keyFile;
    }
    return a;
}

/// zmpctl walk through the board's pseudo-terminal. The console's link watchdog is wide: the
/// AVR's time is simulated and may run slower than the wall clock, which the console's
/// watchdog counts (the robot's own 500 ms watchdog counts the AVR's time and stays).
test::ProgramRun walk(const QString& pty, const QStringList& extra) {
    test::ProgramOptions options;
    options.timeout_ms = test::kPatienceMs;
    QStringList a{"walk", "--port",          pty, "--steps",       "2",    "--timeout",
                  "100",  "--loop-priority", "0", "--watchdog-ms", "5000", "--connect-timeout",
                  "20",   "--json"};
    a << extra;
    return test::runProgram(QStringLiteral(ZMPCTL_PATH), a, options);
}

QJsonObject summaryOf(const test::ProgramRun& run) {
    return QJsonDocument::fromJson(run.out).object();
}

/// The console's end of the pseudo-terminal, decoded by core/link; with a key, authenticated
/// by core/link's Authenticator (docs/protocol.md, "Authentication").
class Console {
public:
    explicit Console(const QString& pty, const std::optional<link::LinkKey>& key = std::nullopt)
        : auth(link::Role::Console, key) {
        encoder.attach(auth);
        decoder.attach(auth);
        port.setPortName(pty);
        opened = port.open(QIODevice::ReadWrite);
    }

    /// As a console does (docs/protocol.md, "Handshake"): HELLO (keyed: each one a new
    /// session nonce), again every 500 ms until the robot's HELLO comes.
    std::optional<link::Hello> handshake() {
        link::Hello hello;
        hello.role = link::Role::Console;
        QElapsedTimer patience;
        patience.start();
        while (patience.elapsed() < test::kPatienceMs) {
            if (auth.keyed()) {
                auth.begin(link::freshNonce());
            }
            send(hello);
            QElapsedTimer retry;
            retry.start();
            while (retry.elapsed() < 500) {
                const auto f = next(100);
                const auto* h = f ? std::get_if<link::Hello>(&f->message) : nullptr;
                if (h != nullptr && h->role == link::Role::Robot) {
                    if (auth.keyed()) {
                        auth.adopt(auth.consoleNonce(), h->nonce, f->seq);
                    }
                    return *h;
                }
            }
        }
        return std::nullopt;
    }

    /// Lock-step: `count` SENSOR frames, each answered with `posture`.
    std::vector<link::SensorFrame> lockStep(std::size_t count,
                                            const std::array<double, robot::kJointCount>& posture) {
        std::vector<link::SensorFrame> frames;
        while (frames.size() < count) {
            const auto f = next();
            if (!f) {
                break;
            }
            if (const auto* s = std::get_if<link::SensorFrame>(&f->message)) {
                frames.push_back(*s);
                send(link::JointCommand{f->seq, posture});
            }
        }
        return frames;
    }

    void send(const link::Message& m) {
        const link::EncodedFrame f = encoder.encode(m);
        port.write(reinterpret_cast<const char*>(f.data.data()), static_cast<qint64>(f.size));
        port.waitForBytesWritten(1000);
    }

    std::optional<link::Frame> next(int timeoutMs = test::kPatienceMs) {
        QElapsedTimer timer;
        timer.start();
        while (pending.empty() && timer.elapsed() < timeoutMs) {
            if (port.bytesAvailable() == 0 && !port.waitForReadyRead(50)) {
                continue;
            }
            const QByteArray bytes = port.readAll();
            decoder.feed(std::span(reinterpret_cast<const std::uint8_t*>(bytes.constData()),
                                   static_cast<std::size_t>(bytes.size())),
                         [this](const link::Frame& f) { pending.push_back(f); });
        }
        if (pending.empty()) {
            return std::nullopt;
        }
        link::Frame f = pending.front();
        pending.erase(pending.begin());
        return f;
    }

    link::Authenticator auth; ///< before the encoder and decoder, which point into it
    QSerialPort port;
    bool opened = false;
    link::Encoder encoder;
    link::Decoder decoder;
    std::vector<link::Frame> pending;
};

/// The counter of `what` ("bad tags", "commands applied", ...) in the line zmp-avr-board
/// prints from the firmware's counters (docs/avr.md, "Counters"); -1 without that line.
int boardCount(const QByteArray& err, const QString& what) {
    const QString text = QString::fromUtf8(err);
    const qsizetype line = text.indexOf(QStringLiteral("the firmware counted: "));
    if (line < 0) {
        return -1;
    }
    const QRegularExpression re(QStringLiteral("(\\d+) ") + QRegularExpression::escape(what));
    const auto m = re.match(text.mid(line, text.indexOf(QLatin1Char('\n'), line) - line));
    return m.hasMatch() ? m.captured(1).toInt() : -1;
}

double calibratedSum(const link::SensorFrame& s, const robot::RobotDescription& d) {
    double sum = 0;
    for (std::size_t i = 0; i < s.forces.size(); ++i) {
        const auto& c = d.sensors[i].calibration;
        sum += std::max(0.0, c.gainNPerCount * (s.forces[i] - c.offsetCounts));
    }
    return sum;
}

} // namespace

class TestAvrBoard : public QObject {
    Q_OBJECT
private slots:
    void theBoardAnswersHelloAndStreamsItsPeriodOverThePty() {
        test::RobotSimProcess board(QStringLiteral(ZMP_AVR_BOARD_PATH), boardArguments());
        const QString pty = board.line(QStringLiteral("pty"));
        QVERIFY2(!pty.isEmpty(), board.err.constData());
        Console console(pty);
        QVERIFY(console.opened);
        const auto answer = console.handshake();
        QVERIFY2(answer.has_value(), board.err.constData());
        QCOMPARE(answer->role, link::Role::Robot);
        QCOMPARE(answer->robotId, std::uint32_t{0x5A4D5041}); // "ZMPA"
        QCOMPARE(answer->periodUs, std::uint32_t{10000});

        // Lock-step: each SENSOR frame answered with the home posture, which the AVR turns
        // into servo pulses and the twin stands on.
        const auto d = robot::paperRobot();
        const double weightN = d.totalMassKg() * 9.81;
        const auto frames = console.lockStep(120, d.homePosture());
        QVERIFY2(frames.size() == 120, board.err.constData());
        for (std::size_t i = 1; i < frames.size(); ++i) {
            // One frame per period of the AVR's own 100 Hz timer.
            QCOMPARE(frames[i].robotTimeUs - frames[i - 1].robotTimeUs, std::uint32_t{10000});
            QVERIFY(!frames[i].has(link::Fallen));
            QVERIFY(!frames[i].servoPositions.has_value()); // hobby servos report none
        }
        // The twin's weight through its sensor model, the ADC's voltages, the AVR's 10-bit
        // conversions and the sensors' calibration.
        const double sum = calibratedSum(frames.back(), d);
        QVERIFY2(std::fabs(sum - weightN) < 0.1 * weightN,
                 qPrintable(QStringLiteral("%1 N on the sensors, m·g %2 N").arg(sum).arg(weightN)));
        QCOMPARE(board.stop(), 0);
        QVERIFY2(board.err.contains("0 pulses refused"), board.err.constData());
        QVERIFY2(!board.err.contains(" 0 servo frames"), board.err.constData());
    }

    void aKeyedBoardSamplesEvery10msToTheMicrosecond() {
        // Keyed, the period's MACs (its SENSOR frame sealed, the command checked) fill much of
        // the 10 ms; the sample and its time stamp are taken on the timer's interrupt all the
        // same (docs/avr.md, "Cycle counts"), so its frames are exactly 10 ms apart.
        const KeyFiles keys;
        test::RobotSimProcess board(QStringLiteral(ZMP_AVR_BOARD_PATH), boardArguments(keys.robot));
        const QString pty = board.line(QStringLiteral("pty"));
        QVERIFY2(!pty.isEmpty(), board.err.constData());
        Console console(pty, kKey);
        QVERIFY(console.opened);
        const auto answer = console.handshake();
        QVERIFY2(answer.has_value(), board.err.constData());
        const auto frames = console.lockStep(120, robot::paperRobot().homePosture());
        QVERIFY2(frames.size() == 120, board.err.constData());
        for (std::size_t i = 1; i < frames.size(); ++i) {
            QCOMPARE(frames[i].robotTimeUs - frames[i - 1].robotTimeUs, std::uint32_t{10000});
        }
        QCOMPARE(board.stop(), 0);
        // Every command the console sent was authentic to the board.
        QVERIFY2(board.err.contains(" 0 bad tags"), board.err.constData());
    }

    void zmpctlWalksTheTwinThroughTheAvrFirmware_data() {
        QTest::addColumn<QString>("gait");
        QTest::newRow("designed") << QStringLiteral("designed");
        QTest::newRow("human") << QStringLiteral("human");
    }

    void zmpctlWalksTheTwinThroughTheAvrFirmware() {
        QFETCH(QString, gait);
        test::RobotSimProcess board(QStringLiteral(ZMP_AVR_BOARD_PATH), boardArguments());
        const QString pty = board.line(QStringLiteral("pty"));
        QVERIFY2(!pty.isEmpty(), board.err.constData());
        const auto run = walk(pty, {"--gait", gait});
        const QJsonObject s = summaryOf(run);
        QVERIFY2(run.exitCode == 0, qPrintable(run.err + run.outText() + board.err));
        QCOMPARE(s.value("ended").toString(), QStringLiteral("walked"));
        QCOMPARE(s.value("gait_kind").toString(), gait);
        QCOMPARE(s.value("steps_done").toInt(), 2);
        QCOMPARE(s.value("steps_wanted").toInt(), 2);
        QCOMPARE(s.value("link").toObject().value("authenticated").toBool(true), false);
        QCOMPARE(board.stop(), 0);
    }

    void aKeyedBoardWalksWithItsKeyAndRefusesOtherConsoles() {
        const KeyFiles keys;
        const QString& keyFile = keys.robot;
        test::RobotSimProcess board(QStringLiteral(ZMP_AVR_BOARD_PATH), boardArguments(keyFile));
        const QString pty = board.line(QStringLiteral("pty"));
        QVERIFY2(!pty.isEmpty(), board.err.constData());
        QVERIFY(board.waitForError(QStringLiteral("link authenticated")));

        const auto keyed = walk(pty, {"--key", keyFile});
        const QJsonObject s = summaryOf(keyed);
        QVERIFY2(keyed.exitCode == 0, qPrintable(keyed.err + keyed.outText() + board.err));
        QCOMPARE(s.value("ended").toString(), QStringLiteral("walked"));
        QCOMPARE(s.value("steps_done").toInt(), 2);
        const QJsonObject l = s.value("link").toObject();
        QCOMPARE(l.value("authenticated").toBool(), true);
        // A late answer to a HELLO the console had repeated is another session's, not a
        // forgery (docs/protocol.md, "Session nonces").
        QVERIFY2(l.value("bad_mac").toInt(-1) == 0,
                 qPrintable(QString::fromUtf8(QJsonDocument(l).toJson()) + board.err));

        // A console with another key, the keyed console gone (the board still in its
        // session, holding): the board drops the console's frames as bad tags and answers its
        // HELLO with its own, whose tag fails at the console: refused in words, exit 9.
        const auto other = walk(pty, {"--key", keys.other});
        const QString otherText = other.err + other.outText();
        QVERIFY2(other.exitCode == 9, qPrintable(otherText + board.err));
        QCOMPARE(summaryOf(other).value("ended").toString(), QStringLiteral("refused"));
        QVERIFY2(otherText.contains(QStringLiteral("the robot's HELLO fails its tag: the key is "
                                                   "not the robot's")),
                 qPrintable(otherText));
        QVERIFY(summaryOf(other).value("link").toObject().value("bad_mac").toInt() >= 1);

        // A console without the key: refused in words, exit 9.
        const auto unkeyed = walk(pty, {});
        QVERIFY2(unkeyed.exitCode == 9, qPrintable(unkeyed.err + unkeyed.outText()));
        QCOMPARE(summaryOf(unkeyed).value("ended").toString(), QStringLiteral("refused"));

        // The board's own counters, read from the AVR's RAM at its end: the other key's HELLOs
        // failed their tags there (the unkeyed console's HELLO goes to the rules, refused in
        // words, not counted as a bad tag).
        QCOMPARE(board.stop(), 0);
        const auto counted = boardCount(board.err, QStringLiteral("bad tags"));
        QVERIFY2(counted >= 1, board.err.constData());
    }

    void aConsoleWithAnotherKeyIsRefusedByAFreshBoard() {
        // No console has been in session: the first HELLO under another key is answered.
        const KeyFiles keys;
        test::RobotSimProcess board(QStringLiteral(ZMP_AVR_BOARD_PATH), boardArguments(keys.robot));
        const QString pty = board.line(QStringLiteral("pty"));
        QVERIFY2(!pty.isEmpty(), board.err.constData());
        const auto other = walk(pty, {"--key", keys.other});
        QVERIFY2(other.exitCode == 9, qPrintable(other.err + other.outText() + board.err));
        QCOMPARE(summaryOf(other).value("ended").toString(), QStringLiteral("refused"));
        QCOMPARE(board.stop(), 0);
        // Each of the console's HELLOs failed its tag on the board; the board took no command.
        QVERIFY2(boardCount(board.err, QStringLiteral("bad tags")) >= 1, board.err.constData());
        QVERIFY2(boardCount(board.err, QStringLiteral("commands applied")) == 0,
                 board.err.constData());
    }
};

QTEST_GUILESS_MAIN(TestAvrBoard)
#include "tst_AvrBoard.moc"
