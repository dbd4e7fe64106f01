#pragma once

#include "link/ConnectionMonitor.h"
#include "link/Link.h"
#include "loop/ActiveParameters.h"
#include "loop/BalancePipeline.h"
#include "loop/GaitFile.h"
#include "loop/LatencyWindow.h"
#include "loop/LoopFigures.h"
#include "loop/LoopStateMachine.h"
#include "loop/ParameterExchange.h"
#include "loop/SampleRing.h"
#include "loop/WalkOutcome.h"
#include "session/LoopSample.h"
#include "session/ParameterSetRecord.h"
#include "session/PerformanceIndexes.h"
#include "session/SessionEvent.h"

#include <QObject>
#include <QTimer>

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace zmp::control {
class SvrController;
}

namespace zmp::loop {

/// Where the loop's output goes besides the GUI ring: the recorder. Called on the loop thread;
/// an implementation must not block (queue and return).
class LoopSink {
public:
    virtual ~LoopSink() = default;
    virtual void record(const session::LoopSample& sample) = 0;
    virtual void record(const session::SessionEvent& event) = 0;
    virtual void record(const session::ParameterSetRecord& parameters) = 0;
};

/// The balance loop (issue 8): lives on its own thread with its link; every sensor frame runs
/// the pipeline and answers with a joint command at once (driven by frame arrival, not by a
/// timer). Commands from other threads arrive as queued slot calls; parameters arrive through
/// the ParameterExchange as whole versioned sets. Its output is one LoopSample per period into
/// a single-producer ring for the GUI (drops counted) and into the sink (the recorder).
class BalanceLoop : public QObject {
    Q_OBJECT
public:
    /// The control period is the robot's: the pipeline is configured for the period its HELLO
    /// names when the link is established (periodS() until then is only a placeholder).
    BalanceLoop(const robot::RobotDescription& description,
                std::shared_ptr<ParameterExchange> parameters, QObject* parent = nullptr);
    ~BalanceLoop() override;

    /// Before connectLink(), on the loop's thread: the way to the robot.
    void setTransport(std::unique_ptr<link::Transport> transport, link::LinkSettings settings = {});
    /// Before connectLink(): where samples and events go (may be null).
    void setSink(LoopSink* sink) {
        sink_ = sink;
        recordParameters(); // the values in force when the recording starts
    }
    void setSvr(std::shared_ptr<control::SvrController> svr);
    /// A fact of the console's own conditions (e.g. the thread's scheduling), recorded as a
    /// System event at each connection, so that every recording says it.
    void noteSystem(std::string text) { systemNotes_.push_back(std::move(text)); }
    /// Walks the gait of `file` from now on (gait::RecordedGait), or the designed gait when its
    /// cycle is null. Refused while walking, or when the gait cannot walk the current step plan:
    /// then refused() and an event say why, and the gait in use stays. Taken, an event records
    /// which gait (the file and its SHA-256) and gaitChanged() says it.
    bool setGait(const GaitFile& file);
    /// What gait the loop walks ("designed", "recorded gait from FILE").
    std::string gaitDescription() const { return pipeline_.gait().describe(); }
    /// The GUI's ring (single producer: this loop; single consumer: the GUI thread).
    SampleRing<session::LoopSample>& ring() { return ring_; }

    LoopState state() const { return machine_.state(); }
    const std::string& holdReason() const { return machine_.holdReason(); }
    link::Link* link() const { return link_.get(); }
    const BalancePipeline& pipeline() const { return pipeline_; }
    std::uint64_t periods() const { return period_; }
    /// The control period in force, seconds (the robot's, once it said it in its HELLO).
    double periodS() const { return pipeline_.periodS(); }
    /// Whether a walk is asked for and has not ended (pending the standing posture included).
    bool walkActive() const { return walkActive_; }
    /// Whether disconnectLink() waits for the robot to report its hold before closing.
    bool closingAfterHold() const { return closeAfterHold_; }

    /// The emergency stop from any thread, never waiting: an atomic request the loop takes
    /// before any other queued work (a high-priority event) or, at the latest, at the start of
    /// the next sensor frame, whichever comes first. Safe to call from the GUI thread while the
    /// loop's thread is busy: it returns at once.
    void requestEmergencyStop();
    /// Takes a pending requestEmergencyStop(), once (on the loop's thread). LoopThread calls
    /// it before each call it runs: Qt puts an event posted while its thread works through a
    /// batch of events behind that whole batch, high priority or not, so the event alone does
    /// not overtake calls queued before the batch began.
    void takeEmergencyRequest();

    /// How long disconnectLink() waits for the robot to report its hold before it closes the
    /// link anyway (saying so): this many of the robot's sensor frames (2 s of its time at
    /// 100 Hz), counted in the robot's periods rather than the console's clock so that a slow
    /// console (a loaded machine, a sanitizer build, a lock-step simulator) waits as many
    /// frames as a fast one ...
    static constexpr int kHoldBeforeClose_periods = 200;
    /// ... or, when the frames stop coming, this long after the last one (the link's own loss
    /// detection usually ends it sooner).
    static constexpr int kHoldSilence_ms = 2000;
    /// The control period the pipeline is made with, until the robot's HELLO names its own (no
    /// period runs before it); a re-run (WhatIfRun) starts its pipeline the same way.
    static constexpr double kPeriodBeforeHello_s = 0.01;
    /// The reason of the walking -> stopping transition when a walk of N steps begins its last
    /// step by itself (the operator's stop says "stop requested"): a re-run tells them apart.
    static constexpr const char* kLastStepBegan = "the last step began";

public slots:
    void connectLink();
    /// The operator's disconnect. While the loop commands the robot (standing, walking,
    /// stopping) the robot is put on hold first and the link closes once a sensor frame reports
    /// HOLD_ACTIVE (or after kHoldBeforeClose_periods frames without it, or kHoldSilence_ms without
    /// any frame: the lack of it recorded): the robot is left
    /// holding, never walking, and never left to its command watchdog. Otherwise it closes now.
    void disconnectLink();
    /// Closes the link now (the program ends: LoopThread's destructor). A hold is still sent
    /// first when the loop was commanding, but nothing waits for the robot's report.
    void closeLink();
    void stand();
    /// Walks `steps` steps (0: until stop()). Asked while the robot is still moving into its
    /// standing posture, the walk starts as soon as it is there.
    void walk(int steps);
    /// Stands and walks `steps` steps at the second sensor frame of the connection, from the
    /// first one's time and posture (loop::WalkRun when it connects): the walk then begins at a
    /// period of the robot's fixed by the link
    /// alone, not by when another thread gets round to asking, so that a lock-step walk is the
    /// same walk to the bit every time. With `letGoAfter` the loop lets go as the walk ends, in
    /// that very period (disconnectLink(): the robot holds, then the link closes), for a program
    /// that ends with its walk (zmpctl walk, the experiments).
    void walkWhenConnected(int steps, bool letGoAfter);
    /// Whoever asked walkWhenConnected() is done (it gave up waiting, it was interrupted): no
    /// later connection walks by itself.
    void forgetWalkWhenConnected();
    void stop();
    void emergencyStop();
    void resume();
    /// The console lets go of the walk (interrupted, timed out): it ends with `outcome` once the
    /// robot reports its hold (or the link is lost), so that the robot is left holding. False
    /// when no walk was active (then nothing is emitted, but the hold is asked for all the same
    /// when the loop was commanding).
    bool abandonWalk(zmp::loop::WalkOutcome outcome, const QString& reason);

signals:
    /// The step in progress when the walk ended (a fall, an emergency stop, a loss): the
    /// stepFinished() that follows at once measures part of a step (WalkResult does not count
    /// it as walked).
    void stepCutShort(int step);
    void stateChanged(zmp::session::LoopState from, zmp::session::LoopState to,
                      const QString& reason);
    void eventOccurred(const zmp::session::SessionEvent& event);
    /// A step of the walk ended, with its performance indexes (eqs. 12-13 before the mean
    /// over steps): XN_RMS (no unit) and NM_RMS (degrees) of its `samples` samples.
    void stepFinished(int step, double xnRms, double nmRmsDeg, qulonglong samples);
    /// The walk asked by walk() ended, once, on every path (the standing-up before it
    /// included): after the stepFinished() of its last step, so that its metrics are in.
    void walkEnded(zmp::loop::WalkOutcome outcome, const QString& reason);
    /// A command was refused (e.g. walk while not standing), with the reason.
    void refused(const QString& what, const QString& reason);
    /// The robot's HELLO was refused (version, counts, identity, key): no walk on this link.
    void robotRefused(const QString& reason);
    /// The gait in use changed (its description).
    void gaitChanged(const QString& description);
    /// A parameter set was applied (all of it in force).
    void parametersApplied(quint32 version);
    /// About twice a second while connected: the link's statistics and the samples the GUI ring
    /// had to drop (never silent).
    void statisticsUpdated(const zmp::link::LinkStatistics& link, quint64 guiDrops);
    /// With each statisticsUpdated(): the loop's latency over the last 10 s and the robot's own
    /// status bits as its last sensor frame reported them.
    void figuresUpdated(const zmp::loop::LoopFigures& figures);
    /// Where the connection stands and why (link::ConnectionMonitor), on every change, and
    /// once as disconnected when a transport is set.
    void connectionChanged(const zmp::link::ConnectionState& state);

protected:
    bool event(QEvent* e) override;

private:
    void finishClose(const std::string& how);
    void onSensorFrame(const link::ReceivedSensorFrame& frame);
    void onEstablished(const link::Hello& robot);
    void onLinkLost(const QString& reason);
    void onLinkState(link::Link::State state, const QString& reason);
    void take(const std::optional<Transition>& t, const char* what);
    void emitEvent(session::SessionEvent::Kind kind, std::string text);
    /// The values in force into the sink (when they change and when recording starts).
    void recordParameters();
    void applyParameters(bool atBoundary);
    void endWalk(WalkOutcome outcome, const std::string& reason);
    /// The outcome of a walk refused now (holding: its cause; disconnected: the link).
    WalkOutcome refusalOutcome() const;
    bool commanding() const;
    /// Why the robot holds by itself, when this frame says it does while the loop commands.
    std::optional<std::string> robotHold(const link::SensorFrame& frame) const;

    robot::RobotDescription description_;
    std::shared_ptr<ParameterExchange> parameters_;
    ActiveParameters active_;
    BalancePipeline pipeline_;
    LoopStateMachine machine_;
    SampleRing<session::LoopSample> ring_;
    std::unique_ptr<link::Link> link_;
    std::unique_ptr<link::ConnectionMonitor> connection_; ///< of link_; goes before it
    LatencyWindow latency_; ///< of the commands written, the last 10 s
    LoopSink* sink_ = nullptr;
    std::uint64_t period_ = 0;
    std::uint64_t steppedPeriod_ = 0; ///< the last period the pipeline stepped
    int stepsWanted_ = 0;
    std::optional<int> walkPending_;
    /// walkWhenConnected()'s walk, cancelled by a stop or an emergency stop before it began:
    /// true when there was one (it is then an active walk, for endWalk to end).
    bool cancelWalkWhenConnected();
    std::optional<int> walkOnConnect_; ///< walkWhenConnected(): at the connection's first frame
    bool letGoAfterWalk_ = false;      ///< walkWhenConnected(): disconnect as the walk ends
    bool frameSinceConnect_ = false;   ///< a sensor frame came since the link was established
    bool walkActive_ = false;          ///< walk() taken or pending, walkEnded() not yet emitted
    bool stopRequested_ = false;       ///< the operator's stop() during this walk
    bool awaitingRelease_ = false;     ///< HOLD RELEASE sent, the robot still reports its hold
    std::optional<WalkEnd> abandoned_; ///< abandonWalk(): ends once the robot holds
    std::atomic<bool> emergencyRequested_{false}; ///< requestEmergencyStop(), any thread
    bool closeAfterHold_ = false; ///< disconnectLink(): closes when the robot reports its hold
    QTimer holdBeforeCloseTimer_; ///< kHoldSilence_ms since the last frame
    int holdWaitFrames_ = 0;      ///< frames seen since the hold was sent, without HOLD_ACTIVE
    WalkEnd holdCause_;           ///< why the loop holds, as a walk's end
    session::PerformanceAccumulator metrics_;
    QTimer statisticsTimer_;
    double lastRobotTime_ = 0;
    std::uint16_t lastStatus_ = 0; ///< the last sensor frame's StatusBit
    std::vector<std::string> systemNotes_;
    robot::JointAngles lastMeasured_{};
};

} // namespace zmp::loop
