// The serial link over real pseudo-terminal pairs: the console's SerialTransport opens the
// slave by path (a symlink, as zmp-robot-sim --link makes), the test holds the master and plays
// the robot through core/link's RobotEndpoint. Round trips, random garbage and bit flips, a
// dropped byte, the far end closing and coming back, and the CPU not spinning meanwhile (the
// Qt 6.4 ReadError loop, dependencies.md).
#include "tst_LinkOutage.h"
#include "tst_LinkRobotSide.h"
#include "tst_LinkWorker.h"
#include "tst_Patience.h"

#include "link/Link.h"
#include "link/SerialTransport.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QSocketNotifier>
#include <QTemporaryDir>
#include <QtTest>

#include <fcntl.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <random>

using namespace zmp::link;
using zmp::link::test::RobotSide;

namespace {

/// The far end: a pseudo-terminal's master with `linkPath` pointing at its slave, or (open())
/// a terminal some other process made, such as one of socat's.
class PtyFarEnd {
public:
    using Receive = std::function<void(std::span<const std::uint8_t>)>;

    static std::unique_ptr<PtyFarEnd> open(const QString& path, Receive receive) {
        const int fd = ::open(path.toLocal8Bit().constData(), O_RDWR | O_NOCTTY | O_NONBLOCK);
        if (fd < 0) {
            return nullptr;
        }
        termios raw{};
        tcgetattr(fd, &raw);
        cfmakeraw(&raw);
        tcsetattr(fd, TCSANOW, &raw);
        return std::unique_ptr<PtyFarEnd>(new PtyFarEnd(fd, std::move(receive)));
    }

    PtyFarEnd(const QString& linkPath, Receive receive)
        : receive_(std::move(receive)) {
        termios raw{};
        cfmakeraw(&raw);
        char name[128] = {};
        if (openpty(&master_, &slave_, name, &raw, nullptr) != 0) {
            qFatal("openpty: %s", strerror(errno));
        }
        fcntl(master_, F_SETFL, fcntl(master_, F_GETFL) | O_NONBLOCK);
        // Replace the symlink in one step, as a restarted simulator would.
        const QString tmp = linkPath + ".new";
        QFile::remove(tmp);
        if (!QFile::link(QString::fromLocal8Bit(name), tmp) ||
            std::rename(tmp.toLocal8Bit().constData(), linkPath.toLocal8Bit().constData()) != 0) {
            qFatal("cannot link %s", qPrintable(linkPath));
        }
        watch();
    }
    ~PtyFarEnd() { close(); }

    void write(std::span<const std::uint8_t> bytes) {
        std::size_t done = 0;
        while (done < bytes.size() && master_ >= 0) {
            const ssize_t n = ::write(master_, bytes.data() + done, bytes.size() - done);
            if (n > 0) {
                done += static_cast<std::size_t>(n);
            } else if (n < 0 && errno != EAGAIN && errno != EINTR) {
                return;
            }
        }
    }

    /// The robot goes away: both ends of the pair are closed, the slave hangs up.
    void close() {
        notifier_.reset();
        if (master_ >= 0) {
            ::close(master_);
            master_ = -1;
        }
        if (slave_ >= 0) {
            ::close(slave_);
            slave_ = -1;
        }
    }

private:
    PtyFarEnd(int fd, Receive receive)
        : receive_(std::move(receive))
        , master_(fd) {
        watch();
    }

    void watch() {
        notifier_ = std::make_unique<QSocketNotifier>(master_, QSocketNotifier::Read);
        QObject::connect(notifier_.get(), &QSocketNotifier::activated, [this] { readAll(); });
    }

    void readAll() {
        std::uint8_t buffer[4096];
        for (;;) {
            const ssize_t n = ::read(master_, buffer, sizeof buffer);
            if (n > 0) {
                receive_({buffer, static_cast<std::size_t>(n)});
            } else {
                if (n == 0 || (errno != EAGAIN && errno != EINTR)) {
                    notifier_->setEnabled(false); // hung up: stop watching, do not spin
                }
                return;
            }
        }
    }

    Receive receive_;
    int master_ = -1;
    int slave_ = -1;
    std::unique_ptr<QSocketNotifier> notifier_;
};

/// A robot on a pseudo-terminal and a console Link on its slave.
struct Rig {
    QTemporaryDir dir;
    QString path = dir.filePath("robot");
    RobotSide robot{[this](std::span<const std::uint8_t> b) {
        sink(b);
    }};
    std::function<void(std::span<const std::uint8_t>)> sink = [this](auto b) {
        far->write(b);
    };
    std::unique_ptr<PtyFarEnd> far;
    SerialTransport* serial = nullptr;
    std::unique_ptr<Link> link;

    Rig() {
        startFarEnd();
        auto transport = std::make_unique<SerialTransport>(SerialSettings{path, 115200, true});
        serial = transport.get();
        serial->setRetryDelays(std::chrono::milliseconds(20), std::chrono::milliseconds(200));
        link = std::make_unique<Link>(std::move(transport));
    }

    void startFarEnd() {
        far = std::make_unique<PtyFarEnd>(
            path, [this](std::span<const std::uint8_t> b) { robot.receive(b); });
    }

    bool establish() {
        QSignalSpy established(link.get(), &Link::established);
        link->open();
        return established.wait(5000);
    }
};

} // namespace

class TestPtyLink : public QObject {
    Q_OBJECT
private slots:
    void roundTripsOverAPseudoTerminal() {
        Rig rig;
        QVERIFY(rig.establish());
        // The kernel refuses the low-latency flag on a pseudo-terminal: noted, not fatal.
        QVERIFY2(!rig.serial->lowLatencyNote().isEmpty(), "low latency set on a pty?");
        std::vector<std::uint16_t> answered;
        connect(rig.link.get(), &Link::sensorFrameReceived, this,
                [&](const ReceivedSensorFrame& f) {
                    QVERIFY(test::isIntact(f.frame));
                    rig.link->send(JointCommand{f.seq, *f.frame.servoPositions});
                    answered.push_back(f.seq);
                });
        rig.robot.startStreaming(std::chrono::milliseconds(2));
        QVERIFY(test::runUntil([&] { return rig.robot.commands.size() >= 300; }, 10000));
        rig.robot.stopStreaming();
        for (std::size_t i = 0; i < 300; ++i) {
            QCOMPARE(rig.robot.commands[i].answersSeq, answered[i]);
        }
        const LinkStatistics st = rig.link->statistics();
        QCOMPARE(st.received.crcFailures + st.received.framingErrors, std::uint32_t{0});
        QCOMPARE(st.received.seqGaps, std::uint32_t{0});
        QCOMPARE(rig.robot.received().seqGaps, std::uint32_t{0});
    }

    // As the loop runs it: the link and its serial port on a worker thread.
    void serialLinkOnAWorkerThread() {
        QTest::failOnWarning(QRegularExpression(QStringLiteral(".*")));
        Rig rig;
        test::LinkOnWorker worker(*rig.link);
        QSignalSpy established(rig.link.get(), &Link::established);
        int frames = 0;
        connect(rig.link.get(), &Link::sensorFrameReceived, this,
                [&](const ReceivedSensorFrame& f) {
                    QVERIFY(test::isIntact(f.frame));
                    ++frames;
                });
        worker.open();
        QVERIFY(established.wait(zmp::test::kPatienceMs));
        rig.robot.startStreaming(std::chrono::milliseconds(2));
        QVERIFY(test::runUntil([&] { return frames >= 100; }, 10000));
        rig.robot.stopStreaming();
    }

    void anyBaudRateOpens() {
        Rig rig;
        rig.link.reset();
        SerialTransport odd(SerialSettings{rig.path, 250000, false});
        QSignalSpy opened(&odd, &Transport::opened);
        odd.open();
        QVERIFY(odd.isOpen() || opened.wait(2000));
        QCOMPARE(odd.lowLatencyNote(), QStringLiteral("low-latency flag not asked for"));
    }

    // Bit flips and garbage bursts at random on the robot's bytes: no corrupt frame is ever
    // accepted, and each corruption costs at most two frames (itself and the next).
    void garbageAndBitFlipsAtRandom() {
        Rig rig;
        QVERIFY(rig.establish());
        std::mt19937 rng(7);
        int corruptions = 0;
        rig.sink = [&](std::span<const std::uint8_t> bytes) {
            std::vector<std::uint8_t> b(bytes.begin(), bytes.end());
            std::uniform_real_distribution<double> u(0, 1);
            if (u(rng) < 0.05) {
                const auto at = std::uniform_int_distribution<std::size_t>(0, b.size() - 1)(rng);
                b[at] ^=
                    static_cast<std::uint8_t>(1u << std::uniform_int_distribution<>(0, 7)(rng));
                ++corruptions;
            } else if (u(rng) < 0.05) {
                const int n = std::uniform_int_distribution<>(1, 20)(rng);
                std::vector<std::uint8_t> junk;
                for (int i = 0; i < n; ++i) {
                    junk.push_back(
                        static_cast<std::uint8_t>(std::uniform_int_distribution<>(0, 255)(rng)));
                }
                rig.far->write(junk);
                ++corruptions;
            }
            rig.far->write(b);
        };
        int accepted = 0;
        int broken = 0;
        connect(rig.link.get(), &Link::sensorFrameReceived, this,
                [&](const ReceivedSensorFrame& f) {
                    ++accepted;
                    broken += test::isIntact(f.frame) ? 0 : 1;
                });
        rig.robot.startStreaming(std::chrono::milliseconds(1));
        QVERIFY(test::runUntil([&] { return rig.robot.framesSent >= 1000; }, 20000));
        rig.robot.stopStreaming();
        const int sent = rig.robot.framesSent;
        // A last, clean frame marks the end: once it is in, everything before it is.
        rig.sink = [&](std::span<const std::uint8_t> b) {
            rig.far->write(b);
        };
        const std::uint32_t marker = rig.robot.robotTimeUs;
        std::uint32_t lastTime = 0;
        connect(rig.link.get(), &Link::sensorFrameReceived, this,
                [&](const ReceivedSensorFrame& f) { lastTime = f.frame.robotTimeUs; });
        rig.robot.sendOne();
        QTRY_COMPARE(lastTime, marker);
        --accepted; // the marker
        const LinkStatistics st = rig.link->statistics();
        const int lost = sent - accepted;
        qInfo("sent %d, accepted %d, corruptions %d, CRC failures %u, framing errors %u, "
              "resyncs %u, gaps %u",
              sent, accepted, corruptions, st.received.crcFailures, st.received.framingErrors,
              st.received.resyncs, st.received.seqGaps);
        QCOMPARE(broken, 0);
        QVERIFY(corruptions > 20);
        QVERIFY(st.received.crcFailures + st.received.framingErrors > 0);
        QVERIFY2(lost <= 2 * corruptions, qPrintable(QString::number(lost)));
        QVERIFY(static_cast<int>(st.received.seqGaps) >= lost);
    }

    void aDroppedByteCostsItsFrame() {
        Rig rig;
        QVERIFY(rig.establish());
        int frame = 0;
        rig.sink = [&](std::span<const std::uint8_t> bytes) {
            std::vector<std::uint8_t> b(bytes.begin(), bytes.end());
            if (b.size() > 40 && ++frame == 20) {
                b.erase(b.begin() + 17); // a byte inside sensor frame 20
            }
            rig.far->write(b);
        };
        std::vector<std::uint32_t> times;
        connect(rig.link.get(), &Link::sensorFrameReceived, this,
                [&](const ReceivedSensorFrame& f) { times.push_back(f.frame.robotTimeUs); });
        for (int i = 0; i < 40; ++i) {
            rig.robot.sendOne();
        }
        QTRY_COMPARE(times.size(), std::size_t{39});
        // Frame 20 (robot time 19 periods) is the one missing; its neighbours arrived.
        QVERIFY(std::find(times.begin(), times.end(), 19u * 10000u) == times.end());
        QVERIFY(std::find(times.begin(), times.end(), 20u * 10000u) != times.end());
        const LinkStatistics st = rig.link->statistics();
        QCOMPARE(st.received.seqGaps, std::uint32_t{1});
        QCOMPARE(st.received.resyncs, std::uint32_t{1});
    }

    void farEndClosingAndComingBackWithoutSpinning() {
        Rig rig;
        QVERIFY(rig.establish());
        rig.robot.startStreaming(std::chrono::milliseconds(10));
        QTRY_VERIFY(rig.link->statistics().sensorFrames >= 5);
        QSignalSpy lost(rig.link.get(), &Link::linkLost);
        test::OutageMeter outage(*rig.serial);
        connect(rig.serial, &Transport::lost, this,
                [](const QString& why) { qInfo("transport lost: %s", qPrintable(why)); });

        rig.robot.stopStreaming();
        rig.far->close();
        QVERIFY(lost.wait(zmp::test::kPatienceMs));
        // Outage: wait for retries (20, 40, 80, 160, 200 ms ...), the event loop running.
        outage.start();
        QTRY_VERIFY_WITH_TIMEOUT(outage.attempts >= 6, zmp::test::kPatienceMs);
        outage.stop();
        qInfo("%s", qPrintable(outage.summary()));
        QVERIFY(outage.wallS > 0.4);
        QVERIFY2(outage.quiet(), qPrintable(outage.summary()));
        QVERIFY(outage.lastReason.contains(rig.path)); // the failed attempts name the port

        QSignalSpy established(rig.link.get(), &Link::established);
        rig.startFarEnd(); // a new pseudo-terminal behind the same path
        rig.robot.startStreaming(std::chrono::milliseconds(10));
        QVERIFY(established.wait(zmp::test::kPatienceMs));
        const auto before = rig.link->statistics().sensorFrames;
        QTRY_VERIFY(rig.link->statistics().sensorFrames >= before + 5);
        QCOMPARE(rig.link->statistics().reconnections, std::uint32_t{1});
        rig.robot.stopStreaming();
    }

    // socat holds both pseudo-terminals; killing it is the far end vanishing. Qt 6.4 then reads
    // end-of-file and reports whatever errno was left: after the failed low-latency ioctl of an
    // idle port, ENOTTY as ReadError, in a tight loop (about 10^5 a second, seen here with
    // socat). The transport must take it as a loss and not spin.
    void socatKilledUnderAnIdlePortIsALossNotASpin() {
        QTemporaryDir dir;
        const QString consolePath = dir.filePath("console");
        QProcess socat;
        socat.start(QStringLiteral("socat"),
                    {QStringLiteral("PTY,link=%1,rawer").arg(consolePath),
                     QStringLiteral("PTY,link=%1,rawer").arg(dir.filePath("robot"))});
        QVERIFY(socat.waitForStarted(5000));
        QVERIFY(test::runUntil([&] { return QFile::exists(dir.filePath("robot")); }, 5000));
        SerialTransport serial(SerialSettings{consolePath, 115200, true});
        serial.setRetryDelays(std::chrono::milliseconds(20), std::chrono::milliseconds(200));
        serial.open();
        QVERIFY(serial.isOpen());
        QSignalSpy lost(&serial, &Transport::lost);
        test::OutageMeter outage(serial);
        outage.start();
        socat.kill();
        QVERIFY(socat.waitForFinished(5000));
        QVERIFY(lost.wait(zmp::test::kPatienceMs));
        qInfo("transport lost: %s", qPrintable(lost.at(0).at(0).toString()));
        QTRY_VERIFY_WITH_TIMEOUT(outage.attempts >= 6, zmp::test::kPatienceMs);
        outage.stop();
        qInfo("%s", qPrintable(outage.summary()));
        QVERIFY2(outage.quiet(), qPrintable(outage.summary()));
        serial.close();
    }

    // The same with data flowing and a Link on top: the far end killed mid-stream, then back.
    void socatKilledAndRestartedWithoutSpinning() {
        QTemporaryDir dir;
        const QString consolePath = dir.filePath("console");
        const QString robotPath = dir.filePath("robot");
        QProcess socat;
        const QStringList arguments{QStringLiteral("PTY,link=%1,rawer").arg(consolePath),
                                    QStringLiteral("PTY,link=%1,rawer").arg(robotPath)};
        const auto startSocat = [&] {
            socat.start(QStringLiteral("socat"), arguments);
            return socat.waitForStarted(5000) &&
                   test::runUntil(
                       [&] { return QFile::exists(robotPath) && QFile::exists(consolePath); },
                       5000);
        };
        QVERIFY(startSocat());
        RobotSide robot{[](std::span<const std::uint8_t>) {
        }};
        std::unique_ptr<PtyFarEnd> far;
        const auto attach = [&] {
            far = PtyFarEnd::open(robotPath,
                                  [&](std::span<const std::uint8_t> b) { robot.receive(b); });
            robot.setWrite([&](std::span<const std::uint8_t> b) {
                if (far) {
                    far->write(b);
                }
            });
            return far != nullptr;
        };
        QVERIFY(attach());
        auto transport =
            std::make_unique<SerialTransport>(SerialSettings{consolePath, 115200, true});
        SerialTransport* serial = transport.get();
        serial->setRetryDelays(std::chrono::milliseconds(20), std::chrono::milliseconds(200));
        Link link(std::move(transport));
        QSignalSpy established(&link, &Link::established);
        link.open();
        QVERIFY(established.wait(zmp::test::kPatienceMs));
        robot.startStreaming(std::chrono::milliseconds(10));
        QVERIFY(test::runUntil([&] { return link.statistics().sensorFrames >= 5; }, 5000));

        test::OutageMeter outage(*serial);
        QString lostReason;
        connect(serial, &Transport::lost, this, [&](const QString& why) { lostReason = why; });
        QSignalSpy lost(&link, &Link::linkLost);
        robot.stopStreaming();
        socat.kill();
        QVERIFY(socat.waitForFinished(5000));
        far.reset();
        QVERIFY(lost.wait(zmp::test::kPatienceMs));
        outage.start();
        qInfo("link lost: %s; transport: %s", qPrintable(lost.at(0).at(0).toString()),
              qPrintable(lostReason));
        QTRY_VERIFY_WITH_TIMEOUT(outage.attempts >= 6, zmp::test::kPatienceMs);
        outage.stop();
        qInfo("%s", qPrintable(outage.summary()));
        QVERIFY2(outage.quiet(), qPrintable(outage.summary()));

        // A killed socat leaves its symlinks; one may resolve to a pseudo-terminal of the new
        // socat before it has replaced them (the kernel reuses pts numbers): remove them first
        // and attach once the new far end opens.
        QFile::remove(consolePath);
        QFile::remove(robotPath);
        QVERIFY(startSocat());
        QVERIFY(test::runUntil([&] { return attach(); }, 5000));
        robot.startStreaming(std::chrono::milliseconds(10));
        QVERIFY(established.wait(zmp::test::kPatienceMs));
        QVERIFY2(test::runUntil([&] { return link.statistics().reconnections == 1; },
                                zmp::test::kPatienceMs),
                 qPrintable(QString::number(link.statistics().reconnections)));
        robot.stopStreaming();
        link.close();
        socat.kill();
        socat.waitForFinished(5000);
    }

    void openFailuresNameTheProblemAndManualCloseCancelsRetries() {
        QTemporaryDir dir;
        const QString path = dir.filePath("nobody");
        SerialTransport missing(SerialSettings{path, 115200, true});
        QSignalSpy state(&missing, &Transport::stateChanged);
        missing.open();
        QCOMPARE(missing.state(), Transport::State::Reconnecting);
        QVERIFY(state.last().at(1).toString().contains(path));
        missing.close();
        QCOMPARE(missing.state(), Transport::State::Closed);
        PtyFarEnd far(path, [](std::span<const std::uint8_t>) {});
        state.clear();
        QVERIFY(!state.wait(500)); // retries were cancelled: the port appearing changes nothing
        QCOMPARE(missing.state(), Transport::State::Closed);

        SerialTransport zero(SerialSettings{path, 0, true});
        QSignalSpy zeroState(&zero, &Transport::stateChanged);
        zero.open();
        QVERIFY(zeroState.last().at(1).toString().contains("baud rate 0 is not positive"));
        zero.close();
    }
};

QTEST_GUILESS_MAIN(TestPtyLink)
#include "tst_PtyLink.moc"
