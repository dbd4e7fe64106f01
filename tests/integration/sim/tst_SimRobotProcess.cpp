// zmp-robot-sim as a separate process (app/robot-sim): the protocol round trip over a real
// pseudo-terminal and over TCP, with the console's side decoded by core/link's Decoder; real-time
// pacing and the line's byte timing; disturbances from the command line; bad options; the MJCF
// it writes, loaded by MuJoCo's own loader. Oracles: docs/protocol.md, the robot description
// (m·g), the line's capacity at its baud rate (10 bits a byte), MuJoCo.
#include "link/Decoder.h"
#include "link/Encoder.h"

#include "robot/DescriptionLoader.h"

#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QSerialPort>
#include <QTcpSocket>
#include <QTemporaryDir>
#include <QtTest>

#include <mujoco/mujoco.h>

#include <cmath>
#include <memory>
#include <vector>

using namespace zmp;

namespace {

/// zmp-robot-sim running; its first lines of output name where it serves.
class SimProcess {
public:
    explicit SimProcess(const QStringList& arguments) {
        process.start(QStringLiteral(ZMP_ROBOT_SIM_PATH), arguments);
    }
    ~SimProcess() {
        if (process.state() != QProcess::NotRunning) {
            process.kill();
            process.waitForFinished(5000);
        }
    }

    /// The value of the output line "KEY value" (waits for it).
    QString line(const QString& key) {
        QElapsedTimer timer;
        timer.start();
        while (timer.elapsed() < 20000) {
            for (const QString& l : QString::fromUtf8(out).split(QLatin1Char('\n'))) {
                if (l.startsWith(key + QLatin1Char(' '))) {
                    return l.mid(key.size() + 1).trimmed();
                }
            }
            if (process.state() == QProcess::NotRunning) {
                return {};
            }
            process.waitForReadyRead(200);
            out += process.readAllStandardOutput();
        }
        return {};
    }

    /// SIGTERM, then its exit code (-1 if it did not exit cleanly).
    int stop() {
        process.terminate();
        if (!process.waitForFinished(10000)) {
            return -1;
        }
        err += process.readAllStandardError();
        return process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    }

    QProcess process;
    QByteArray out;
    QByteArray err;
};

struct Exit {
    int code;
    QString err;
};

Exit runToEnd(const QStringList& arguments) {
    QProcess p;
    p.start(QStringLiteral(ZMP_ROBOT_SIM_PATH), arguments);
    if (!p.waitForFinished(20000)) {
        p.kill();
        p.waitForFinished();
        return {-1, QStringLiteral("timed out")};
    }
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2,
            QString::fromUtf8(p.readAllStandardError())};
}

/// The console's end: any QIODevice (a serial port, a socket), decoded by core/link.
class ConsoleLink {
public:
    explicit ConsoleLink(QIODevice& device)
        : io(device) {}

    void send(const link::Message& m) {
        const link::EncodedFrame f = encoder.encode(m);
        io.write(reinterpret_cast<const char*>(f.data.data()), static_cast<qint64>(f.size));
        io.waitForBytesWritten(1000);
    }

    void hello() {
        link::Hello h;
        h.role = link::Role::Console;
        send(h);
    }

    /// Waits for the next frame (up to `timeoutMs`).
    std::optional<link::Frame> next(int timeoutMs = 5000) {
        QElapsedTimer timer;
        timer.start();
        while (pending.empty() && timer.elapsed() < timeoutMs) {
            if (io.bytesAvailable() == 0 && !io.waitForReadyRead(100)) {
                continue;
            }
            const QByteArray bytes = io.readAll();
            bytesReceived += bytes.size();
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

    /// Waits for the next sensor frame, answering none; other frames are kept in `others`.
    std::optional<std::pair<std::uint16_t, link::SensorFrame>> nextSensor(int timeoutMs = 5000) {
        while (auto f = next(timeoutMs)) {
            if (const auto* s = std::get_if<link::SensorFrame>(&f->message)) {
                return std::make_pair(f->seq, *s);
            }
            others.push_back(*f);
        }
        return std::nullopt;
    }

    bool received(link::ErrorCode code) const {
        for (const auto& f : others) {
            if (const auto* e = std::get_if<link::ErrorReport>(&f.message); e && e->code == code) {
                return true;
            }
        }
        return false;
    }

    QIODevice& io;
    link::Encoder encoder;
    link::Decoder decoder;
    std::vector<link::Frame> pending;
    std::vector<link::Frame> others;
    qint64 bytesReceived = 0;
};

double calibratedSum(const link::SensorFrame& s, const robot::RobotDescription& d) {
    double sum = 0;
    for (std::size_t i = 0; i < s.forces.size(); ++i) {
        const auto& c = d.sensors[i].calibration;
        sum += std::max(0.0, c.gainNPerCount * (s.forces[i] - c.offsetCounts));
    }
    return sum;
}

/// Lock-step: answers `count` sensor frames with `targets`; returns them.
std::vector<link::SensorFrame> walkLockStep(ConsoleLink& console, int count,
                                            const link::JointAngles& targets) {
    std::vector<link::SensorFrame> frames;
    for (int i = 0; i < count; ++i) {
        const auto s = console.nextSensor();
        if (!s) {
            break;
        }
        frames.push_back(s->second);
        console.send(link::JointCommand{s->first, targets});
    }
    return frames;
}

void checkStandingRoundTrip(ConsoleLink& console) {
    const auto d = robot::paperRobot();
    console.hello();
    // The robot's HELLO first (its unprompted one at boot may have gone before we listened).
    std::optional<link::Hello> hello;
    while (!hello) {
        const auto f = console.next();
        QVERIFY(f.has_value());
        if (const auto* h = std::get_if<link::Hello>(&f->message)) {
            hello = *h;
        }
    }
    QCOMPARE(hello->role, link::Role::Robot);
    QCOMPARE(hello->periodUs, std::uint32_t{10000});
    const auto frames = walkLockStep(console, 150, d.homePosture());
    QCOMPARE(frames.size(), std::size_t{150});
    // Lock-step: exactly one period of simulated time per answered frame.
    for (std::size_t i = 1; i < frames.size(); ++i) {
        QCOMPARE(frames[i].robotTimeUs - frames[i - 1].robotTimeUs, std::uint32_t{10000});
    }
    double mean = 0;
    for (std::size_t i = 50; i < frames.size(); ++i) {
        mean += calibratedSum(frames[i], d) / 100;
        QVERIFY(!frames[i].has(link::Fallen));
        QVERIFY(!frames[i].has(link::HoldActive));
    }
    const double weight = d.totalMassKg() * d.gravityMS2;
    QVERIFY2(std::fabs(mean / weight - 1) < 0.02, qPrintable(QString::number(mean)));
    // Driven by joint commands through the protocol: the pendulum goes where it is sent.
    link::JointAngles t = d.homePosture();
    t[6] = 0.4;
    const auto moved = walkLockStep(console, 80, t);
    QCOMPARE(moved.size(), std::size_t{80});
    QVERIFY(std::fabs((*moved.back().servoPositions)[6] - 0.4) < 0.03);
    QCOMPARE(console.decoder.stats().crcFailures, std::uint32_t{0});
    QCOMPARE(console.decoder.stats().seqGaps, std::uint32_t{0});
}

} // namespace

class TestSimRobotProcess : public QObject {
    Q_OBJECT
private slots:
    void roundTripOnAPseudoTerminal() {
        QTemporaryDir dir;
        const QString link = dir.filePath(QStringLiteral("robot"));
        auto sim = std::make_unique<SimProcess>(
            QStringList{"--mode", "fast", "--link", link, "--seed", "3"});
        const QString pty = sim->line(QStringLiteral("pty"));
        QVERIFY2(pty.startsWith(QStringLiteral("/dev/pts/")), qPrintable(pty));
        QCOMPARE(sim->line(QStringLiteral("link")), link);
        QCOMPARE(QFileInfo(link).symLinkTarget(), pty);
        {
            QSerialPort port;
            port.setPortName(link);
            port.setBaudRate(115200);
            QVERIFY2(port.open(QIODevice::ReadWrite), qPrintable(port.errorString()));
            ConsoleLink console(port);
            checkStandingRoundTrip(console);
            port.close();
        }
        QCOMPARE(sim->stop(), 0);
        QVERIFY(!QFileInfo::exists(link)); // the symlink goes with the robot
        QVERIFY2(sim->err.contains("console hello"), sim->err.constData());
    }

    void roundTripOverTcp() {
        SimProcess sim({"--mode", "fast", "--tcp", "0"});
        const QString address = sim.line(QStringLiteral("tcp"));
        QVERIFY2(address.startsWith(QStringLiteral("127.0.0.1:")), qPrintable(address));
        QTcpSocket socket;
        socket.connectToHost(QStringLiteral("127.0.0.1"),
                             address.section(QLatin1Char(':'), 1).toUShort());
        QVERIFY(socket.waitForConnected(5000));
        ConsoleLink console(socket);
        checkStandingRoundTrip(console);
        socket.close();
        QCOMPARE(sim.stop(), 0);
    }

    void realTimeKeepsToTheClockAndTheLine() {
        // 100 Hz of 45-byte frames is 4500 B/s; 9600 baud carries 960 B/s.
        SimProcess sim({"--baud", "9600"});
        const QString pty = sim.line(QStringLiteral("pty"));
        QVERIFY(!pty.isEmpty());
        QElapsedTimer wall;
        wall.start();
        QSerialPort port;
        port.setPortName(pty);
        QVERIFY(port.open(QIODevice::ReadWrite));
        ConsoleLink console(port);
        console.hello();
        QElapsedTimer listening;
        std::uint32_t lastRobotTime = 0;
        int frames = 0;
        while (frames < 12) {
            const auto s = console.nextSensor();
            QVERIFY(s.has_value());
            if (frames == 0) {
                listening.start();
                console.bytesReceived = 0;
            }
            lastRobotTime = s->second.robotTimeUs;
            ++frames;
        }
        const double seconds = listening.nsecsElapsed() * 1e-9;
        // The robot's clock does not run ahead of the wall's.
        QVERIFY2(lastRobotTime * 1e-6 <= wall.nsecsElapsed() * 1e-9 + 0.05,
                 qPrintable(QString::number(lastRobotTime)));
        // No more bytes than the line can carry in that time, beyond what already waited in
        // the robot's 256-byte transmit buffer and the frame in flight.
        const double capacity = 960 * seconds + 256 + 45;
        QVERIFY2(
            console.bytesReceived <= capacity,
            qPrintable(QStringLiteral("%1 bytes in %2 s").arg(console.bytesReceived).arg(seconds)));
        port.close();
        QCOMPARE(sim.stop(), 0);
    }

    void aPushFromTheCommandLineMakesItFall() {
        SimProcess sim({"--mode", "fast", "--push", "2.0@0.3"});
        const QString pty = sim.line(QStringLiteral("pty"));
        QSerialPort port;
        port.setPortName(pty);
        QVERIFY(port.open(QIODevice::ReadWrite));
        ConsoleLink console(port);
        console.hello();
        const auto home = robot::paperRobot().homePosture();
        bool fallen = false;
        for (int i = 0; i < 400 && !fallen; ++i) {
            const auto s = console.nextSensor();
            QVERIFY(s.has_value());
            fallen = s->second.has(link::Fallen);
            if (fallen) {
                QVERIFY(s->second.has(link::HoldActive));
                QVERIFY(s->second.robotTimeUs > 300000);
            }
            console.send(link::JointCommand{s->first, home});
        }
        QVERIFY(fallen);
        QVERIFY(console.nextSensor().has_value()); // the report travels with the next frames
        QVERIFY(console.received(link::ErrorCode::Other));
        port.close();
        QCOMPARE(sim.stop(), 0);
        QVERIFY2(sim.err.contains("fell"), sim.err.constData());
    }

    void badOptionsExitWithTheirCode_data() {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<int>("code");
        QTest::addColumn<QString>("message");
        QTest::newRow("unknown option") << QStringList{"--bogus"} << 2 << "bogus";
        QTest::newRow("mode") << QStringList{"--mode", "warp"} << 2 << "--mode";
        QTest::newRow("baud") << QStringList{"--baud", "12"} << 2 << "--baud";
        QTest::newRow("tcp port") << QStringList{"--tcp", "70000"} << 2 << "--tcp";
        QTest::newRow("period") << QStringList{"--period-ms", "2.5"} << 2 << "--period-ms";
        QTest::newRow("push") << QStringList{"--push", "1@-3"} << 2 << "--push '1@-3'";
        QTest::newRow("slope") << QStringList{"--slope", "steep"} << 2 << "--slope";
        QTest::newRow("link with tcp")
            << QStringList{"--tcp", "0", "--link", "/tmp/x"} << 2 << "--link";
        QTest::newRow("no robot file")
            << QStringList{"--robot", "/nonexistent/robot.json"} << 5 << "robot.json";
        QTest::newRow("link in no directory")
            << QStringList{"--link", "/nonexistent/dir/robot", "--duration", "1"} << 5 << "--link";
    }
    void badOptionsExitWithTheirCode() {
        QFETCH(QStringList, arguments);
        QFETCH(int, code);
        QFETCH(QString, message);
        const Exit e = runToEnd(arguments);
        QCOMPARE(e.code, code);
        QVERIFY2(e.err.contains(message), qPrintable(e.err));
    }

    void aMalformedDescriptionIsBadInput() {
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("robot.json"));
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(R"({"schema": "zmp-robot-description", "version": 1, "name": 3})");
        f.close();
        const Exit e = runToEnd({"--robot", file});
        QCOMPARE(e.code, 2);
        QVERIFY2(e.err.contains(QStringLiteral("name")), qPrintable(e.err));
    }

    void theWrittenMjcfOpensInMuJoCo() {
        QTemporaryDir dir;
        const QString file = dir.filePath(QStringLiteral("robot.xml"));
        const Exit e = runToEnd({"--write-mjcf", file, "--timestep-ms", "2"});
        QCOMPARE(e.code, 0);
        std::array<char, 1000> error{};
        mjModel* m = mj_loadXML(file.toLocal8Bit().constData(), nullptr, error.data(),
                                static_cast<int>(error.size()));
        QVERIFY2(m != nullptr, error.data());
        const auto d = robot::paperRobot();
        QCOMPARE(m->nq, 10);
        QCOMPARE(m->nu, 7);
        QCOMPARE(m->nsensor, 8);
        QCOMPARE(m->opt.timestep, 0.002);
        QVERIFY(std::fabs(mj_getTotalmass(m) - d.totalMassKg()) < 1e-9);
        // Its "home" key stands the robot on its pads, in the described home posture.
        const int key = mj_name2id(m, mjOBJ_KEY, "home");
        QVERIFY(key >= 0);
        mjData* data = mj_makeData(m);
        mj_resetDataKeyframe(m, data, key);
        mj_forward(m, data);
        double lowest = 1;
        for (int g = 0; g < m->ngeom; ++g) {
            if (m->geom_type[g] == mjGEOM_SPHERE) {
                lowest = std::min(lowest, data->geom_xpos[3 * g + 2] - m->geom_size[3 * g]);
            }
        }
        QVERIFY2(std::fabs(lowest) < 1e-9, qPrintable(QString::number(lowest)));
        const int knee = mj_name2id(m, mjOBJ_JOINT, "left_knee");
        QCOMPARE(data->qpos[m->jnt_qposadr[knee]], d.joint(robot::JointId::LeftKnee).homeRad);
        mj_deleteData(data);
        mj_deleteModel(m);
    }
};

QTEST_GUILESS_MAIN(TestSimRobotProcess)
#include "tst_SimRobotProcess.moc"
