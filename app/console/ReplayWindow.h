#pragma once

#include "session/PerformanceIndexes.h"
#include "widgets/SampleHistory.h"

#include <QMainWindow>
#include <QStringList>

#include <memory>
#include <optional>

namespace zmp::session {
class ReplayPlayer;
}

namespace zmp::widgets {
class EventLog;
class LivePlots;
class ReplayBar;
} // namespace zmp::widgets

namespace zmp::robot {
struct RobotDescription;
}

namespace zmp::app {

/// A recorded session replayed (issue 14): its own window, titled and bannered REPLAY, with no
/// robot controls at all (the live window keeps them; `zmp-console --replay` opens no link).
/// The replay feeds the live view's widgets: the plots through a SampleHistory, the event log,
/// the metrics of each step as it ends. Wiring only: the player is core's session::ReplayPlayer.
class ReplayWindow : public QMainWindow {
    Q_OBJECT
public:
    /// Opens `path`; throws session::SessionError when it is no readable session.
    ReplayWindow(const QString& path, const robot::RobotDescription& robot,
                 QWidget* parent = nullptr);
    ~ReplayWindow() override;

    session::ReplayPlayer& player() { return *player_; }
    const widgets::SampleHistory& history() const { return history_; }
    widgets::ReplayBar* bar() const { return bar_; }
    widgets::EventLog* eventLog() const { return events_; }
    widgets::LivePlots* plots() const { return plots_; }
    const QString& path() const { return path_; }

private:
    void played(const std::vector<session::LoopSample>& samples);
    void rebuild(double t_s);

    QString path_;
    std::unique_ptr<session::ReplayPlayer> player_;
    widgets::SampleHistory history_;
    widgets::LivePlots* plots_ = nullptr;
    widgets::ReplayBar* bar_ = nullptr;
    widgets::EventLog* events_ = nullptr;
    std::optional<session::PerformanceAccumulator> metrics_;
    /// After a jump the step in progress is partly unseen: its indexes are not shown.
    std::optional<int> partialStep_;
    /// What the reader and the clock say of the file (warnings, limitations, the clock): shown
    /// above the events again after each jump.
    QStringList notes_;
};

} // namespace zmp::app
