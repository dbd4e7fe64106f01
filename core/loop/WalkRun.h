#pragma once

#include "link/ConnectionState.h"
#include "loop/WalkOutcome.h"
#include "loop/WalkResult.h"

#include <QObject>
#include <QTimer>

#include <chrono>
#include <functional>

namespace zmp::loop {

class LoopThread;

/// What one walk asks for: its steps and how long it may take.
struct WalkRunSettings {
    int steps = 4; ///< 0: until stopped
    /// NoRobot when the link is not up within this long of start() (zero: wait forever).
    std::chrono::milliseconds connectTimeout{10000};
    /// TimedOut when the walk has not ended this long after start() (zero: no limit).
    std::chrono::milliseconds timeout{0};
    /// The program ends with the walk (zmpctl walk, the experiments): the loop lets go in the
    /// period the walk ends (the robot holds, then the link closes: BalanceLoop::
    /// walkWhenConnected), so that nothing after the walk depends on when this thread hears of
    /// it. Only for a walk that connects (start() with the link down).
    bool letGoWhenDone = false;
};

/// One walk (issue 12), the same for every caller (zmpctl walk, zmp-console --walk, the
/// console's buttons, experiments): given a LoopThread, it connects the link when it is not up
/// (NoRobot after the connect timeout), stands the robot, walks the steps, and emits finished()
/// exactly once, on every path, with the result complete: every step's indexes, how it ended and
/// why, the link's statistics. It lives on the caller's thread; the loop runs on its own.
class WalkRun : public QObject {
    Q_OBJECT
public:
    /// `drain` takes the loop's display ring up to now and hands each sample to addSample()
    /// (the ring has one consumer: the window's history, say). Without one, the run is the
    /// ring's consumer: it drains it itself as it fills and at the end.
    WalkRun(LoopThread& thread, WalkRunSettings settings, std::function<void()> drain = {},
            QObject* parent = nullptr);
    ~WalkRun() override;

    /// Begins: connects if the link is not up, then stands and walks. Once.
    void start();
    /// A loop sample off the ring: its latency counts when it was walking.
    void addSample(const session::LoopSample& sample) { result_.addSample(sample); }
    /// The program is asked to end (SIGINT, SIGTERM): the robot is put on hold and the walk
    /// ends Interrupted once the robot reports its hold (or the link is lost).
    void interrupt(const QString& why);

    bool isFinished() const { return finished_; }
    const WalkResult& result() const { return result_; }

signals:
    /// The walk ended (once); result() is complete.
    void finished(zmp::loop::WalkOutcome outcome);

private:
    /// The link is up; `ask`: stand and walk now (else the loop does at its first frame).
    void onConnected(bool ask);
    void letGo(WalkOutcome outcome, const QString& why);
    void finish(WalkEnd end);

    LoopThread& thread_;
    WalkRunSettings settings_;
    std::function<void()> drain_;
    WalkResult result_;
    QTimer connectTimer_;
    QTimer timeoutTimer_;
    QTimer drainTimer_;
    bool started_ = false;
    bool walking_ = false; ///< stand and walk were asked of the loop
    bool finished_ = false;
    QMetaObject::Connection stateConnection_;
    link::ConnectionState connection_; ///< the last the loop reported: why no robot answered
};

} // namespace zmp::loop
