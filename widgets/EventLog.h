#pragma once

#include "session/SessionEvent.h"

#include <QPlainTextEdit>

#include <cstdint>
#include <functional>

namespace zmp::widgets {

/// The session's events as they happen (state changes with reasons, parameter edits, link
/// events, the robot's reports), newest last; the oldest go past 5000 lines. Live, each line
/// is stamped with the clock's time of day; in a replay, with the event's recorded time.
class EventLog : public QPlainTextEdit {
    Q_OBJECT
public:
    explicit EventLog(QWidget* parent = nullptr);

    /// A replay's log: an event is stamped with `recorded_s(event.time_ns)` (the replay's time
    /// of it, in seconds) rather than the time it is shown at; lines the replay adds itself
    /// (notes, indexes computed now) carry no time.
    void showRecordedTimes(std::function<double(std::int64_t)> recorded_s);

public slots:
    void addEvent(const zmp::session::SessionEvent& event);
    void addText(const QString& kind, const QString& text);
    /// A finished step's indexes (eqs. 12-13), as the live loop and the replay report them.
    void addStepIndexes(int step, double xnRms, double nmRms_deg, qulonglong samples);

private:
    void addLine(const QString& stamp, const QString& kind, const QString& text);
    QString blankStamp() const;

    std::function<double(std::int64_t)> recorded_s_;
};

} // namespace zmp::widgets
