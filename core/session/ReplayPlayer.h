#pragma once

#include "session/ReplayCursor.h"
#include "session/SessionEvent.h"
#include "session/SessionReader.h"
#include "session/SessionTimeline.h"

#include <QElapsedTimer>
#include <QObject>
#include <QTimer>

#include <memory>
#include <utility>
#include <vector>

namespace zmp::session {

/// Plays a recorded session in time (issue 14): play/pause, a speed of 0.1x to 100x of the
/// recorded time (the robot's clock, ReplayClock), seek, one control period forward or back.
/// Time-based: each tick moves the cursor by the wall time since the last one times the speed,
/// whatever the tick rate, and hands over every sample and event passed, so a replayed walk feeds
/// the live view's widgets as the loop did. GUI thread (a QTimer); owns its reader and cursor.
class ReplayPlayer : public QObject {
    Q_OBJECT
public:
    static constexpr double kMinSpeed = 0.1;
    static constexpr double kMaxSpeed = 100.0;

    /// Opens nothing itself: `reader` is the session (SessionReader checks it at opening).
    explicit ReplayPlayer(std::unique_ptr<SessionReader> reader, QObject* parent = nullptr);
    ~ReplayPlayer() override;

    const SessionReader& reader() const { return *reader_; }
    const ReplayCursor& cursor() const { return cursor_; }
    const SessionTimeline& timeline() const { return timeline_; }
    double position_s() const { return cursor_.position_s(); }
    bool playing() const { return timer_.isActive(); }
    double speed() const { return speed_; }

    /// The samples of the last `window_s` seconds up to the position (for a view rebuilt after
    /// a jump), at most `limit`.
    std::vector<LoopSample> history(double window_s, std::size_t limit) const;
    /// The events up to the position, in order (at most kMaxTimelineMarks were read).
    std::vector<SessionEvent> eventsUpTo(double t_s) const;

public slots:
    void play();
    void pause();
    /// False, and the speed unchanged, outside [kMinSpeed, kMaxSpeed] or not finite.
    bool setSpeed(double speed);
    void seek(double t_s);
    void stepForward();
    void stepBack();

signals:
    /// Samples passed moving forward (playing or stepping), in time order.
    void samplesPlayed(const std::vector<zmp::session::LoopSample>& samples);
    /// Events passed moving forward, in order.
    void eventsPlayed(const std::vector<zmp::session::SessionEvent>& events);
    /// The position jumped (seek, step back): what shows must be rebuilt from history().
    void repositioned(double t_s);
    void positionChanged(double t_s);
    void playingChanged(bool playing);
    void speedChanged(double speed);
    /// Playing reached the end of the session (it pauses there).
    void finished();

private:
    void tick();
    void moveTo(double t_s);
    void emitEventsBetween(double from_s, double to_s);

    std::unique_ptr<SessionReader> reader_;
    ReplayCursor cursor_;
    SessionTimeline timeline_;
    /// In order, at most kMaxTimelineMarks, each with its time on the cursor's clock.
    std::vector<std::pair<double, SessionEvent>> events_;
    QTimer timer_;
    QElapsedTimer clock_;
    double speed_ = 1.0;
};

} // namespace zmp::session
