#include "sim/SimTransport.h"

#include "link/MonotonicClock.h"

#include <QByteArray>

namespace zmp::sim {

SimTransport::SimTransport(const robot::RobotDescription& robot, const SimulatorConfig& config,
                           Pacing pacing, QObject* parent)
    : link::Transport(parent)
    , description_(robot)
    , config_(config)
    , pacing_(pacing) {
    realTime_.setParent(this);
    realTime_.setTimerType(Qt::PreciseTimer);
    connect(&realTime_, &QTimer::timeout, this, &SimTransport::tick);
}

SimTransport::~SimTransport() = default;

QString SimTransport::describe() const {
    return pacing_ == Pacing::LockStep
               ? tr("built-in simulated robot (lock-step, as fast as possible)")
               : tr("built-in simulated robot (real time)");
}

link::Transport::Attempt SimTransport::attemptOpen(QString& error) {
    try {
        simulator_ = std::make_unique<Simulator>(
            description_, config_, [this](std::span<const std::uint8_t> bytes) {
                deliver(QByteArray(reinterpret_cast<const char*>(bytes.data()),
                                   static_cast<qsizetype>(bytes.size())),
                        link::monotonicNs());
            });
    } catch (const std::exception& e) {
        error = tr("the simulator could not start: %1").arg(QString::fromUtf8(e.what()));
        return Attempt::Failed;
    }
    for (const auto& d : disturbances_) {
        simulator_->schedule(d);
    }
    if (inbox_) {
        inbox_->takeAll(); // what was posted to a closed simulator was for the robot before
    }
    realTime_.setInterval(static_cast<int>(config_.endpoint.periodUs / 1000));
    if (pacing_ == Pacing::RealTime) {
        realTime_.start();
    }
    // Lock-step: no period before the console's HELLO, however long it takes to come (its
    // write() schedules the first), so that the robot's time at the handshake is always 0.
    return Attempt::Opened;
}

void SimTransport::release() {
    realTime_.stop();
    if (inSimulator_ > 0) {
        retired_ = std::move(simulator_);
    } else {
        simulator_.reset();
    }
}

template <typename F> void SimTransport::withSimulator(F&& f) {
    ++inSimulator_;
    f(*simulator_);
    if (--inSimulator_ == 0) {
        retired_.reset();
    }
}

bool SimTransport::write(std::span<const std::uint8_t> bytes) {
    if (!simulator_) {
        return false;
    }
    withSimulator([bytes](Simulator& s) { s.write(bytes); });
    if (simulator_ && pacing_ == Pacing::LockStep && !simulator_->awaitingAnswer()) {
        schedule();
    }
    return true;
}

void SimTransport::schedule() {
    // Queued, not called here: the console's loop finishes the period it is in first.
    if (pumpQueued_) {
        return;
    }
    pumpQueued_ = true;
    QMetaObject::invokeMethod(
        this,
        [this] {
            pumpQueued_ = false;
            if (simulator_ && !simulator_->awaitingAnswer()) {
                runPeriod();
                if (simulator_) {
                    realTime_.start(); // the real-time fallback counts from the last period
                }
            }
        },
        Qt::QueuedConnection);
}

void SimTransport::tick() {
    if (simulator_) {
        runPeriod();
    }
}

void SimTransport::runPeriod() {
    if (inbox_) {
        for (const Disturbance& d : inbox_->takeAll()) {
            simulator_->disturb(d); // now: its own time is the operator's click
        }
    }
    withSimulator([](Simulator& s) { s.runPeriod(); });
}

} // namespace zmp::sim
