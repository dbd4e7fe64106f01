#include "loop/LoopThread.h"

#include <QMetaObject>

namespace zmp::loop {

LoopThread::LoopThread(const robot::RobotDescription& description,
                       std::shared_ptr<ParameterExchange> parameters, int realtimePriority) {
    thread_.setObjectName(QStringLiteral("balance-loop"));
    loop_ = new BalanceLoop(description, std::move(parameters));
    loop_->moveToThread(&thread_);
    QObject::connect(&thread_, &QThread::finished, loop_, &QObject::deleteLater);
    // Qt's priorities do nothing under Linux's normal policy: the loop asks for SCHED_FIFO
    // itself, on its own thread, and says how that went.
    thread_.start();
    invokeAndWait([this, realtimePriority](BalanceLoop& loop) {
        scheduling_ = system::requestRealtimeScheduling(realtimePriority, "the balance loop");
        loop.noteSystem(scheduling_.description);
    });
}

LoopThread::~LoopThread() {
    invokeAndWait([](BalanceLoop& loop) { loop.closeLink(); });
    thread_.quit();
    thread_.wait();
}

void LoopThread::setTransport(const TransportFactory& factory, link::LinkSettings settings) {
    invokeAndWait([&](BalanceLoop& loop) { loop.setTransport(factory(), settings); });
}

// Each call first takes an emergency stop asked for since it was queued: the stop overtakes
// every call queued before it (BalanceLoop::takeEmergencyRequest says why the event does not).
void LoopThread::invoke(std::function<void(BalanceLoop&)> f) {
    QMetaObject::invokeMethod(
        loop_,
        [this, f = std::move(f)] {
            loop_->takeEmergencyRequest();
            f(*loop_);
        },
        Qt::QueuedConnection);
}

void LoopThread::invokeAndWait(std::function<void(BalanceLoop&)> f) {
    if (QThread::currentThread() == &thread_) {
        f(*loop_);
        return;
    }
    QMetaObject::invokeMethod(
        loop_,
        [this, &f] {
            loop_->takeEmergencyRequest();
            f(*loop_);
        },
        Qt::BlockingQueuedConnection);
}

} // namespace zmp::loop
