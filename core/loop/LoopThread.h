#pragma once

#include "loop/BalanceLoop.h"
#include "system/ThreadScheduling.h"

#include <QThread>

#include <functional>
#include <memory>

namespace zmp::loop {

/// The balance loop on a thread of its own, with its transport made there (a transport's timers
/// and sockets belong to the thread that uses them). Commands go to the loop as queued calls;
/// the loop's signals reach the caller's thread queued as well.
class LoopThread {
public:
    using TransportFactory = std::function<std::unique_ptr<link::Transport>()>;

    /// `realtimePriority` > 0 asks for SCHED_FIFO at that priority for the loop's thread
    /// (requestRealtimeScheduling); the outcome is scheduling() and an event of the loop. The
    /// control period is the robot's (BalanceLoop: from its HELLO).
    LoopThread(const robot::RobotDescription& description,
               std::shared_ptr<ParameterExchange> parameters, int realtimePriority = 0);
    /// Stops the loop (closing its link) and joins the thread.
    ~LoopThread();
    LoopThread(const LoopThread&) = delete;
    LoopThread& operator=(const LoopThread&) = delete;

    /// Makes the transport on the loop's thread and waits until it is in place.
    void setTransport(const TransportFactory& factory, link::LinkSettings settings = {});
    /// The loop, for connecting signals and queued calls; never call its methods directly from
    /// another thread (use invoke()).
    BalanceLoop* loop() const { return loop_; }
    /// Runs f on the loop's thread, queued (returns at once).
    void invoke(std::function<void(BalanceLoop&)> f);
    /// Runs f on the loop's thread and waits for it.
    void invokeAndWait(std::function<void(BalanceLoop&)> f);
    /// What the loop thread's scheduling became.
    const system::ThreadScheduling& scheduling() const { return scheduling_; }

private:
    system::ThreadScheduling scheduling_;
    QThread thread_;
    BalanceLoop* loop_ = nullptr;
};

} // namespace zmp::loop
