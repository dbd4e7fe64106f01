#include "loop/LoopThread.h"

#include <QMetaObject>

namespace zmp::loop {

LoopThread::LoopThread(const robot::RobotDescription& description,
                       std::shared_ptr<ParameterExchange> parameters, double period_s) {
    thread_.setObjectName(QStringLiteral("balance-loop"));
    loop_ = new BalanceLoop(description, std::move(parameters), period_s);
    loop_->moveToThread(&thread_);
    QObject::connect(&thread_, &QThread::finished, loop_, &QObject::deleteLater);
    thread_.start(QThread::TimeCriticalPriority); // a hint; without privileges it stays normal
}

LoopThread::~LoopThread() {
    invokeAndWait([](BalanceLoop& loop) { loop.disconnectLink(); });
    thread_.quit();
    thread_.wait();
}

void LoopThread::setTransport(const TransportFactory& factory, link::LinkSettings settings) {
    invokeAndWait([&](BalanceLoop& loop) { loop.setTransport(factory(), settings); });
}

void LoopThread::invoke(std::function<void(BalanceLoop&)> f) {
    QMetaObject::invokeMethod(
        loop_, [this, f = std::move(f)] { f(*loop_); }, Qt::QueuedConnection);
}

void LoopThread::invokeAndWait(std::function<void(BalanceLoop&)> f) {
    if (QThread::currentThread() == &thread_) {
        f(*loop_);
        return;
    }
    QMetaObject::invokeMethod(
        loop_, [this, &f] { f(*loop_); }, Qt::BlockingQueuedConnection);
}

} // namespace zmp::loop
