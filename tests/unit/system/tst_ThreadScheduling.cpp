// core/system's ThreadScheduling on real threads: what it reports when SCHED_FIFO is refused
// (asked by a thread without CAP_SYS_NICE and with RLIMIT_RTPRIO 0, as for any user), when
// nothing is asked, and, where the machine grants it, that the thread really runs SCHED_FIFO at
// the priority reported (capped to the highest one).
#include "system/ThreadScheduling.h"

#include <QtTest>

#include <linux/capability.h>
#include <pthread.h>
#include <sched.h>
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cstring>
#include <functional>
#include <thread>

using zmp::system::requestRealtimeScheduling;
using zmp::system::ThreadScheduling;

namespace {

// Runs `f` on a thread of its own, so that what it asks of the scheduler ends with it.
ThreadScheduling onAThread(const std::function<ThreadScheduling()>& f, int* policy = nullptr,
                           int* priority = nullptr) {
    ThreadScheduling result;
    std::thread thread([&] {
        result = f();
        sched_param parameters{};
        int p = 0;
        pthread_getschedparam(pthread_self(), &p, &parameters);
        if (policy) {
            *policy = p;
        }
        if (priority) {
            *priority = parameters.sched_priority;
        }
    });
    thread.join();
    return result;
}

// This thread without CAP_SYS_NICE (capabilities are per thread on Linux): SCHED_FIFO then
// depends on RLIMIT_RTPRIO only.
bool dropSysNice() {
    __user_cap_header_struct header{_LINUX_CAPABILITY_VERSION_3, 0};
    __user_cap_data_struct data[2]{};
    if (syscall(SYS_capget, &header, data) != 0) {
        return false;
    }
    data[0].effective &= ~(1u << CAP_SYS_NICE);
    return syscall(SYS_capset, &header, data) == 0;
}

// The soft RLIMIT_RTPRIO at 0 for this process: no real-time priority without CAP_SYS_NICE.
bool noRealtimeLimit() {
    rlimit limit{};
    if (getrlimit(RLIMIT_RTPRIO, &limit) != 0) {
        return false;
    }
    limit.rlim_cur = 0;
    return setrlimit(RLIMIT_RTPRIO, &limit) == 0;
}

} // namespace

class TestThreadScheduling : public QObject {
    Q_OBJECT
private slots:
    void refusedSchedFifoLeavesTheThreadAsItWasAndSaysWhy() {
        QVERIFY(noRealtimeLimit());
        int policy = -1;
        const ThreadScheduling s = onAThread(
            [] {
                if (!dropSysNice()) {
                    return ThreadScheduling{true, -1, "could not drop CAP_SYS_NICE"};
                }
                return requestRealtimeScheduling(20, "the balance loop");
            },
            &policy);
        QVERIFY2(!s.realtime, s.description.c_str());
        QCOMPARE(s.priority, 0);
        QCOMPARE(policy, SCHED_OTHER);
        const QString d = QString::fromStdString(s.description);
        QVERIFY2(d.startsWith(QStringLiteral("the balance loop runs at normal priority: ")),
                 qPrintable(d));
        QVERIFY2(d.contains(QStringLiteral("real-time priority 20 (SCHED_FIFO) was refused")),
                 qPrintable(d));
        QVERIFY2(d.contains(QString::fromLocal8Bit(std::strerror(EPERM))), qPrintable(d));
        QVERIFY2(d.contains(QStringLiteral("CAP_SYS_NICE or 'ulimit -r' of at least 20")),
                 qPrintable(d));
    }

    void priorityZeroAsksNothing() {
        int policy = -1;
        const ThreadScheduling s =
            onAThread([] { return requestRealtimeScheduling(0, "zmp-robot-sim"); }, &policy);
        QVERIFY(!s.realtime);
        QCOMPARE(s.priority, 0);
        QCOMPARE(policy, SCHED_OTHER);
        QCOMPARE(QString::fromStdString(s.description),
                 QStringLiteral("zmp-robot-sim runs at normal priority (no real-time priority "
                                "asked)"));
        QVERIFY(!requestRealtimeScheduling(-5, "x").realtime); // negative: nothing either
    }

    void grantedSchedFifoIsWhatTheThreadRuns() {
        const int highest = sched_get_priority_max(SCHED_FIFO);
        int policy = -1;
        int priority = -1;
        // Above the highest priority: capped to it, and reported as the one in force.
        const ThreadScheduling s = onAThread(
            [highest] { return requestRealtimeScheduling(highest + 50, "the test thread"); },
            &policy, &priority);
        if (!s.realtime) {
            QSKIP(qPrintable(QStringLiteral("this machine refuses SCHED_FIFO here: ") +
                             QString::fromStdString(s.description)));
        }
        QCOMPARE(policy, SCHED_FIFO);
        QCOMPARE(priority, highest);
        QCOMPARE(s.priority, highest);
        QCOMPARE(QString::fromStdString(s.description),
                 QStringLiteral("the test thread runs at real-time priority %1 (SCHED_FIFO)")
                     .arg(highest));
    }
};

QTEST_GUILESS_MAIN(TestThreadScheduling)
#include "tst_ThreadScheduling.moc"
