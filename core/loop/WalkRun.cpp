#include "loop/WalkRun.h"

#include "loop/LoopThread.h"

namespace zmp::loop {

WalkRun::WalkRun(LoopThread& thread, WalkRunSettings settings, std::function<void()> drain,
                 QObject* parent)
    : QObject(parent)
    , thread_(thread)
    , settings_(settings)
    , drain_(std::move(drain))
    , result_(settings.steps) {
    if (!drain_) {
        drain_ = [this] {
            thread_.loop()->ring().drain([this](const session::LoopSample& s) { addSample(s); });
        };
        connect(&drainTimer_, &QTimer::timeout, this, [this] { drain_(); });
        drainTimer_.start(100); // 10 of the ring's 8192 samples at 100 Hz: it never overflows
    }
    connectTimer_.setSingleShot(true);
    timeoutTimer_.setSingleShot(true);
    connect(&connectTimer_, &QTimer::timeout, this, [this] {
        if (!walking_) {
            const auto s = std::chrono::duration<double>(settings_.connectTimeout).count();
            std::string why = "no robot answered within " + QString::number(s).toStdString() + " s";
            // Why, in the connection panel's words (the transport's: link::explainOpenFault):
            // a device that does not exist is not a robot that is silent.
            if (connection_.phase != link::ConnectionState::Phase::Connected &&
                connection_.fault != link::OpenFault::None && !connection_.reason.isEmpty()) {
                why += ": " + connection_.reason.toStdString();
            }
            finish({WalkOutcome::NoRobot, why});
        }
    });
    connect(&timeoutTimer_, &QTimer::timeout, this, [this] {
        const auto s = std::chrono::duration<double>(settings_.timeout).count();
        letGo(WalkOutcome::TimedOut,
              QStringLiteral("the walk took longer than %1 s").arg(QString::number(s)));
    });
    BalanceLoop* loop = thread_.loop();
    connect(loop, &BalanceLoop::connectionChanged, this,
            [this](const link::ConnectionState& state) { connection_ = state; });
    // Refused (another version, a key on one side only): waiting for the connect timeout would
    // only hide why; the walk ends at once, in the refusal's words.
    connect(loop, &BalanceLoop::robotRefused, this, [this](const QString& reason) {
        if (started_ && !walking_) {
            finish({WalkOutcome::Refused, "the robot was refused: " + reason.toStdString()});
        }
    });
    // The loop's signals arrive queued, in the order it emitted them: every stepFinished of the
    // walk comes before its walkEnded.
    connect(loop, &BalanceLoop::stepCutShort, this,
            [this](int) { result_.markNextStepCutShort(); });
    connect(loop, &BalanceLoop::stepFinished, this,
            [this](int step, double xn, double nm, qulonglong samples) {
                if (walking_ && !finished_)
                    result_.addStep(step, xn, nm, samples);
            });
    connect(loop, &BalanceLoop::walkEnded, this,
            [this](WalkOutcome outcome, const QString& reason) {
                if (walking_)
                    finish({outcome, reason.toStdString()});
            });
}

WalkRun::~WalkRun() = default;

void WalkRun::start() {
    if (started_) {
        return;
    }
    started_ = true;
    if (settings_.timeout.count() > 0) {
        timeoutTimer_.start(settings_.timeout);
    }
    LoopState state = LoopState::Disconnected;
    thread_.invokeAndWait([&state](BalanceLoop& l) { state = l.state(); });
    if (state != LoopState::Disconnected) {
        onConnected(true); // already up (the console's buttons)
        return;
    }
    stateConnection_ = connect(thread_.loop(), &BalanceLoop::stateChanged, this,
                               [this](LoopState, LoopState to, const QString&) {
                                   if (to == LoopState::Connected)
                                       onConnected(false);
                               });
    if (settings_.connectTimeout.count() > 0) {
        connectTimer_.start(settings_.connectTimeout);
    }
    // The stand and the walk are the loop's to begin, from the connection's first sensor frame:
    // a robot period fixed by the link, the same in every run of a lock-step walk (asked from
    // here, after this thread heard of the connection, it was a period that depended on the
    // machine's load: two runs of the same sweep differed in the fourth decimal).
    const int steps = settings_.steps;
    const bool letGo = settings_.letGoWhenDone;
    thread_.invoke([steps, letGo](BalanceLoop& l) {
        l.walkWhenConnected(steps, letGo);
        l.connectLink();
    });
}

void WalkRun::onConnected(bool ask) {
    if (walking_ || finished_) {
        return;
    }
    disconnect(stateConnection_);
    connectTimer_.stop();
    walking_ = true;
    if (!ask) {
        return; // asked of the loop already (walkWhenConnected)
    }
    const int steps = settings_.steps;
    // Together, in one call: the walk waits on the loop's thread for the standing posture, and
    // a fall or a loss meanwhile ends it there (BalanceLoop::walkEnded).
    thread_.invoke([steps](BalanceLoop& l) {
        if (l.state() != LoopState::Standing)
            l.stand();
        l.walk(steps);
    });
}

void WalkRun::interrupt(const QString& why) {
    letGo(WalkOutcome::Interrupted, QStringLiteral("interrupted: %1").arg(why));
}

void WalkRun::letGo(WalkOutcome outcome, const QString& why) {
    if (finished_) {
        return;
    }
    if (!walking_) {
        finish({outcome, why.toStdString()}); // not even connected: nothing to hold
        return;
    }
    bool active = false;
    thread_.invokeAndWait(
        [&active, outcome, why](BalanceLoop& l) { active = l.abandonWalk(outcome, why); });
    if (!active) {
        // The loop had no walk any more (its walkEnded is on its way and finishes us first, or
        // the walk never began): ours ends here.
        QMetaObject::invokeMethod(
            this,
            [this, outcome, why] {
                finish({outcome, why.toStdString()});
            },
            Qt::QueuedConnection);
    }
    // Otherwise the loop's walkEnded(outcome) comes once the robot reports its hold.
}

void WalkRun::finish(WalkEnd end) {
    if (finished_) {
        return;
    }
    finished_ = true;
    connectTimer_.stop();
    timeoutTimer_.stop();
    drainTimer_.stop();
    if (drain_) {
        drain_(); // the samples up to the end, for the latency
    }
    result_.setEnded(std::move(end));
    link::LinkStatistics statistics;
    quint64 drops = 0;
    thread_.invokeAndWait([&statistics, &drops](BalanceLoop& l) {
        l.forgetWalkWhenConnected(); // not connected yet (no robot, interrupted): never later
        if (l.link())
            statistics = l.link()->statistics();
        drops = l.ring().dropped();
    });
    result_.setLinkStatistics(statistics);
    result_.setRingDrops(drops);
    emit finished(result_.ended().outcome);
}

} // namespace zmp::loop
