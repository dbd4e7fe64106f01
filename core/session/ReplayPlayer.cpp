#include "session/ReplayPlayer.h"

#include <algorithm>
#include <cmath>

namespace zmp::session {

namespace {
constexpr int kTick_ms = 16; // ~60 Hz: the live view's repaint rate
}

ReplayPlayer::ReplayPlayer(std::unique_ptr<SessionReader> reader, QObject* parent)
    : QObject(parent)
    , reader_(std::move(reader))
    , cursor_(*reader_)
    , timeline_(readTimeline(*reader_, cursor_.clock())) {
    std::vector<SessionEvent> events;
    reader_->forEachEvent([&events](const SessionEvent& e) {
        if (events.size() < kMaxTimelineMarks) {
            events.push_back(e);
        }
    });
    for (SessionEvent& e : events) { // the clock reads samples: not inside the events' query
        const double t = cursor_.timeOfArrival(e.time_ns);
        events_.emplace_back(t, std::move(e));
    }
    timer_.setTimerType(Qt::PreciseTimer);
    timer_.setInterval(kTick_ms);
    connect(&timer_, &QTimer::timeout, this, &ReplayPlayer::tick);
}

ReplayPlayer::~ReplayPlayer() = default;

std::vector<LoopSample> ReplayPlayer::history(double window_s, std::size_t limit) const {
    return cursor_.history(window_s, limit);
}

std::vector<SessionEvent> ReplayPlayer::eventsUpTo(double t_s) const {
    std::vector<SessionEvent> out;
    for (const auto& [t, e] : events_) {
        if (t > t_s) {
            break;
        }
        out.push_back(e);
    }
    return out;
}

void ReplayPlayer::play() {
    if (playing() || cursor_.empty()) {
        return;
    }
    if (cursor_.atEnd()) {
        seek(cursor_.start_s()); // play again from the start
    }
    clock_.start();
    timer_.start();
    emit playingChanged(true);
}

void ReplayPlayer::pause() {
    if (!playing()) {
        return;
    }
    timer_.stop();
    emit playingChanged(false);
}

bool ReplayPlayer::setSpeed(double speed) {
    if (!std::isfinite(speed) || speed < kMinSpeed || speed > kMaxSpeed) {
        return false;
    }
    if (speed != speed_) {
        speed_ = speed;
        emit speedChanged(speed_);
    }
    return true;
}

void ReplayPlayer::tick() {
    const double wall_s = static_cast<double>(clock_.nsecsElapsed()) / 1e9;
    clock_.restart();
    moveTo(cursor_.position_s() + wall_s * speed_);
    if (cursor_.atEnd()) {
        pause();
        emit finished();
    }
}

void ReplayPlayer::moveTo(double t_s) {
    const double from = cursor_.position_s();
    std::vector<LoopSample> passed;
    cursor_.advanceTo(t_s, [&passed](const LoopSample& s) { passed.push_back(s); });
    if (!passed.empty()) {
        emit samplesPlayed(passed);
    }
    emitEventsBetween(from, cursor_.position_s());
    emit positionChanged(cursor_.position_s());
}

void ReplayPlayer::emitEventsBetween(double from_s, double to_s) {
    std::vector<SessionEvent> passed;
    for (const auto& [t, e] : events_) {
        if (t > from_s && t <= to_s) {
            passed.push_back(e);
        }
    }
    if (!passed.empty()) {
        emit eventsPlayed(passed);
    }
}

void ReplayPlayer::seek(double t_s) {
    cursor_.seek(t_s);
    clock_.restart();
    emit repositioned(cursor_.position_s());
    emit positionChanged(cursor_.position_s());
}

void ReplayPlayer::stepForward() {
    pause();
    const double from = cursor_.position_s();
    if (!cursor_.stepForward()) {
        return;
    }
    if (const LoopSample* s = cursor_.current()) {
        emit samplesPlayed({*s});
    }
    emitEventsBetween(from, cursor_.position_s());
    emit positionChanged(cursor_.position_s());
}

void ReplayPlayer::stepBack() {
    pause();
    if (cursor_.stepBack()) {
        emit repositioned(cursor_.position_s());
        emit positionChanged(cursor_.position_s());
    }
}

} // namespace zmp::session
