#pragma once
// Watching a transport through an outage: its reconnection attempts, and the process's CPU time
// against the wall time meanwhile (a spinning transport burns a whole core).

#include "link/MonotonicClock.h"
#include "link/Transport.h"

#include <QObject>
#include <QString>

#include <time.h>

namespace zmp::link::test {

inline double processCpuS() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

class OutageMeter {
public:
    explicit OutageMeter(Transport& transport) {
        QObject::connect(&transport, &Transport::stateChanged, &context_,
                         [this](Transport::State s, const QString& why) {
                             if (s == Transport::State::Reconnecting) {
                                 ++attempts;
                                 lastReason = why;
                             }
                         });
    }

    void start() {
        cpu0_ = processCpuS();
        wall0_ = monotonicNs();
    }

    void stop() {
        cpuS = processCpuS() - cpu0_;
        wallS = static_cast<double>(monotonicNs() - wall0_) * 1e-9;
    }

    /// Less than a tenth of a core over the outage.
    [[nodiscard]] bool quiet() const { return cpuS < 0.1 * wallS; }

    [[nodiscard]] QString summary() const {
        return QStringLiteral("outage: %1 s of wall time, %2 s of CPU, %3 attempts, last: %4")
            .arg(wallS, 0, 'f', 3)
            .arg(cpuS, 0, 'f', 4)
            .arg(attempts)
            .arg(lastReason);
    }

    int attempts = 0;
    QString lastReason;
    double cpuS = 0;
    double wallS = 0;

private:
    QObject context_;
    double cpu0_ = 0;
    qint64 wall0_ = 0;
};

} // namespace zmp::link::test
