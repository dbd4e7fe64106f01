#pragma once
// zmp-robot-sim running as a separate process for a test: what it prints on standard output
// ("pty PATH", "tcp HOST:PORT") and its event lines on standard error, waited for by polling the
// process (never a fixed sleep). The tests' one way to run it.

#include <QElapsedTimer>
#include <QProcess>
#include <QString>
#include <QStringList>

namespace zmp::test {

class RobotSimProcess {
public:
    RobotSimProcess(const QString& program, const QStringList& arguments) {
        process.start(program, arguments);
    }
    ~RobotSimProcess() {
        if (process.state() != QProcess::NotRunning) {
            process.kill();
            process.waitForFinished(5000);
        }
    }
    RobotSimProcess(const RobotSimProcess&) = delete;
    RobotSimProcess& operator=(const RobotSimProcess&) = delete;

    /// The value of the standard output line "KEY value" (waits for it; empty when it never came).
    QString line(const QString& key, int timeout_ms = 20000) {
        QString found;
        waitFor(
            [&] {
                for (const QString& l : QString::fromUtf8(out).split(QLatin1Char('\n'))) {
                    if (l.startsWith(key + QLatin1Char(' '))) {
                        found = l.mid(key.size() + 1).trimmed();
                        return true;
                    }
                }
                return false;
            },
            timeout_ms);
        return found;
    }

    /// Waits until its standard error contains `text`; false when it did not within the time.
    bool waitForError(const QString& text, int timeout_ms = 20000) {
        return waitFor([&] { return QString::fromUtf8(err).contains(text); }, timeout_ms);
    }

    /// SIGTERM, then its exit code (-1 if it did not exit cleanly).
    int stop() {
        process.terminate();
        if (!process.waitForFinished(10000)) {
            return -1;
        }
        read();
        return process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    }

    QProcess process;
    QByteArray out;
    QByteArray err;

private:
    void read() {
        out += process.readAllStandardOutput();
        err += process.readAllStandardError();
    }
    template <typename Condition> bool waitFor(Condition done, int timeout_ms) {
        QElapsedTimer timer;
        timer.start();
        while (timer.elapsed() < timeout_ms) {
            read();
            if (done()) {
                return true;
            }
            if (process.state() == QProcess::NotRunning) {
                read();
                return done();
            }
            process.waitForReadyRead(100);
        }
        return false;
    }
};

} // namespace zmp::test
