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
#include <QSerialPort>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <optional>
#include <vector>

using namespace zmp;

namespace {

const link::LinkKey kKey{0x10, 0x21, 0x32, 0x43, 0x54, 0x65, 0x76, 0x87,
                         0x98, 0xA9, 0xBA, 0xCB, 0xDC, 0xED, 0xFE, 0x0F};
const link::LinkKey kOtherKey{1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2};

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

/// The console's end of the pseudo-terminal, decoded by core/link.
class Console {
public:
    explicit Console(const QString& pty) {
        port.setPortName(pty);
        opened = port.open(QIODevice::ReadWrite);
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

    QSerialPort port;
    bool opened = false;
    link::Encoder encoder;
    link::Decoder decoder;
    std::vector<link::Frame> pending;
};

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
        // As a console does (docs/protocol.md, "Handshake"): HELLO, again every 500 ms until
        // the robot's HELLO comes.
        link::Hello hello;
        hello.role = link::Role::Console;
        std::optional<link::Hello> answer;
        QElapsedTimer patience;
        patience.start();
        while (!answer && patience.elapsed() < test::kPatienceMs) {
            console.send(hello);
            QElapsedTimer retry;
            retry.start();
            while (!answer && retry.elapsed() < 500) {
                const auto f = console.next(100);
                if (f) {
                    if (const auto* h = std::get_if<link::Hello>(&f->message)) {
                        answer = *h;
                    }
                }
            }
        }
        QVERIFY2(answer.has_value(), board.err.constData());
        QCOMPARE(answer->role, link::Role::Robot);
        QCOMPARE(answer->robotId, std::uint32_t{0x5A4D5041}); // "ZMPA"
        QCOMPARE(answer->periodUs, std::uint32_t{10000});

        // Lock-step: each SENSOR frame answered with the home posture, which the AVR turns
        // into servo pulses and the twin stands on.
        const auto d = robot::paperRobot();
        const double weightN = d.totalMassKg() * 9.81;
        std::vector<link::SensorFrame> frames;
        while (frames.size() < 120) {
            const auto f = console.next();
            QVERIFY2(f.has_value(), board.err.constData());
            if (const auto* s = std::get_if<link::SensorFrame>(&f->message)) {
                frames.push_back(*s);
                console.send(link::JointCommand{f->seq, d.homePosture()});
            }
        }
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
        QTemporaryDir dir;
        const QString keyFile = test::writeKeyFile(dir, QStringLiteral("robot.key"), kKey);
        const QString otherFile = test::writeKeyFile(dir, QStringLiteral("other.key"), kOtherKey);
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

        // A console without the key: refused in words, exit 9.
        const auto unkeyed = walk(pty, {});
        QVERIFY2(unkeyed.exitCode == 9, qPrintable(unkeyed.err + unkeyed.outText()));
        QCOMPARE(summaryOf(unkeyed).value("ended").toString(), QStringLiteral("refused"));

        // A console with another key: the board drops its frames (bad tags) and never answers,
        // and the console's check of the board's HELLO fails as well: it does not walk.
        const auto other = walk(pty, {"--key", otherFile});
        QVERIFY2(other.exitCode != 0, qPrintable(other.err + other.outText()));
        QVERIFY(summaryOf(other).value("ended").toString() != QStringLiteral("walked"));
        QCOMPARE(board.stop(), 0);
    }
};

QTEST_GUILESS_MAIN(TestAvrBoard)
#include "tst_AvrBoard.moc"
