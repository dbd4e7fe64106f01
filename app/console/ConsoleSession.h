#pragma once

#include "ConsoleOptions.h"

#include "control/SvrFiles.h"

#include "loop/GaitFile.h"
#include "loop/LoopThread.h"
#include "loop/RecorderSink.h"
#include "loop/WalkRecording.h"
#include "loop/WalkRun.h"
#include "session/Recorder.h"
#include "widgets/SampleHistory.h"

#include <QObject>
#include <QTimer>

#include <memory>
#include <string>
#include <utility>

namespace zmp::app {

/// One run of the console: the balance loop on its thread with its link, the parameters the
/// editors publish to it, the recorder, and the sample history the plots read (filled from the
/// loop's ring at 50 Hz on the GUI thread). The window only shows it.
class ConsoleSession : public QObject {
    Q_OBJECT
public:
    ConsoleSession(const robot::RobotDescription& robot, const ConsoleOptions& options,
                   QObject* parent = nullptr);
    ~ConsoleSession() override;

    const robot::RobotDescription& robot() const { return robot_; }
    /// Where the session connects: the command line's choice, then the last connectTo().
    const ConnectionTarget& target() const { return options_.target; }
    widgets::SampleHistory& history() { return history_; }
    loop::ParameterSet initialParameters() const { return *exchange_->latest(); }
    loop::BalanceLoop* loop() const { return thread_->loop(); }
    /// The loop's thread, for a loop::WalkRun.
    loop::LoopThread& loopThread() const { return *thread_; }
    /// The SVR model in the loop (the default one at start), or nullptr.
    std::shared_ptr<const control::LoadedSvr> svrFiles() const { return svrFiles_; }
    /// The data folder, where the console records (one file a run) and the browser looks first.
    static QString dataFolder();
    /// The file this session records into; empty when not recording.
    QString recordingPath() const { return recordingPath_; }
    /// Why the session is not recorded although it was asked to be (empty otherwise).
    QString recordingError() const { return recordingError_; }
    /// How the loop thread is scheduled (real-time priority granted or why not).
    std::string scheduling() const { return scheduling_; }
    /// Starts a walk (issue 12: a loop::WalkRun, the same as zmpctl walk's), one at a time: it
    /// connects the link when it is not up, stands the robot and walks; walkStarted() now, and
    /// walkFinished() with its result when it ends, on every path (stop, emergency stop,
    /// disconnect, a fall, letGo()). While a walk is in progress another is refused
    /// (walkRefused(), nullptr). The run is the session's; it stays readable until the next.
    std::shared_ptr<loop::WalkRun> startWalk(const loop::WalkRunSettings& settings);
    /// The walk in progress, or nullptr.
    loop::WalkRun* walkInProgress() const {
        return run_ && !run_->isFinished() ? run_.get() : nullptr;
    }
    /// The link's statistics and the samples the GUI ring dropped, now (asks the loop's thread).
    std::pair<link::LinkStatistics, quint64> linkStatistics() const;
    /// What gait the loop walks now (asks the loop's thread; BalanceLoop::gaitDescription).
    QString gaitDescription() const;
    /// Reads a gait file and checks that `robot` can walk it with steps `stepLength` m long.
    /// Throws gait::GaitFileIoError when the file cannot be read, std::invalid_argument
    /// (gait::GaitFileError among them) saying why it is refused.
    static loop::GaitFile readGaitFile(const QString& path, const robot::RobotDescription& robot,
                                       double stepLength);
    /// Stops the loop, then writes what is queued and closes the recording. False when writing
    /// failed (the message in *error). Idempotent; the destructor does it otherwise.
    bool finish(QString* error = nullptr);
    /// Takes the loop's ring up to now into the history and the walk's result (also at 50 Hz).
    void drain();
    /// The console lets go (e.g. SIGTERM): the loop holds the robot, a walk in progress ends
    /// as `outcome` (BalanceLoop::abandonWalk; its WalkRun's finished() follows once the robot
    /// holds). Waits for the loop's thread.
    void letGo(loop::WalkOutcome outcome, const QString& why);

    /// Why disturb() is not available now (empty when it is: the built-in simulated robot,
    /// connected).
    QString disturbanceUnavailable() const;

public slots:
    /// Connects to `target` from now on, without a restart: the link to the old target closes
    /// (the robot is sent to hold first when it was commanded: BalanceLoop::disconnectLink),
    /// the loop's link is made anew for the new one and connects. The recording goes on in the
    /// same file; each connection is an event in it ("connecting to ...").
    void connectTo(const zmp::app::ConnectionTarget& target);
    /// A disturbance for the built-in simulated robot, applied at its next period; refused
    /// (disturbanceRefused()) on any other target.
    void disturb(const zmp::sim::Disturbance& disturbance);
    void connectLink();
    void disconnectLink();
    void stand();
    /// The Walk button: startWalk() of `steps` steps (0: until stopped).
    void walk(int steps);
    void stop();
    void emergencyStop();
    void resume();
    void publish(zmp::loop::ParameterSetPtr set);
    /// The SVR model the "svr" controller choice uses from now on (nullptr: none).
    void useSvr(std::shared_ptr<const zmp::control::LoadedSvr> files);
    /// Walks the gait cycle of the file at `path` from now on, or the designed gait when `path`
    /// is empty. A file that readGaitFile() refuses (at the step length last published):
    /// gaitFileRefused(). Otherwise as useGait().
    void chooseGait(const QString& path);
    /// Asks the loop to walk `file`'s cycle (the designed gait when it has none). The loop
    /// refuses it mid-walk: then its refused("gait", why) and the gait in use stays; taken, its
    /// gaitChanged() and an event in the recording name the gait.
    void useGait(const zmp::loop::GaitFile& file);

signals:
    /// The gait file at `path` was not read or cannot walk the step; the gait in use stays.
    void gaitFileRefused(const QString& path, const QString& why);
    /// A walk of `steps` steps (0: until stopped) began (startWalk()).
    void walkStarted(int steps);
    /// The walk ended: its WalkRun's finished(), with the result complete.
    void walkFinished(const zmp::loop::WalkResult& result);
    /// startWalk() refused a walk, saying why (one is in progress).
    void walkRefused(const QString& why);
    /// connectTo() took a new target.
    void targetChanged(const zmp::app::ConnectionTarget& target);
    /// disturb() was refused, saying why.
    void disturbanceRefused(const QString& why);
    /// disturbanceUnavailable() changed (the target, or the connection to it).
    void disturbanceAvailabilityChanged(const QString& whyNot);

private:
    /// connectTo()'s second half, once the old link is closed: the new transport, connected.
    void switchTo(const ConnectionTarget& target);
    void startRecording();
    /// Makes the loop's link for options_.target (on the loop's thread, waiting for it).
    void installTransport();

    robot::RobotDescription robot_;
    ConsoleOptions options_;
    std::shared_ptr<loop::ParameterExchange> exchange_;
    /// The built-in simulated robot's run-time disturbances (every simulator target shares it).
    std::shared_ptr<sim::DisturbanceInbox> disturbances_ =
        std::make_shared<sim::DisturbanceInbox>();
    session::Recorder recorder_;
    std::unique_ptr<loop::RecorderSink> sink_;
    QString recordingPath_;
    QString recordingError_;
    std::unique_ptr<loop::LoopThread> thread_;
    widgets::SampleHistory history_;
    QTimer drainTimer_;
    std::string scheduling_;
    std::shared_ptr<loop::WalkRun> run_; ///< the walk in progress or the last one
    /// The gait the loop took last (WalkRecording::gaitName), for the recording's summary:
    /// written on the loop's thread, read once it is joined (finish()).
    std::string gaitWalked_ = loop::WalkRecording::gaitName({});
    std::shared_ptr<const control::LoadedSvr> svrFiles_;
    bool connected_ = false;                   ///< the loop's link is up (connectionChanged)
    QMetaObject::Connection switchAfterClose_; ///< connectTo() waiting for the link to close
};

} // namespace zmp::app
