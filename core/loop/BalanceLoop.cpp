#include "loop/BalanceLoop.h"

#include "control/SvrController.h"
#include "gait/HumanGait.h"
#include "gait/RecordedGait.h"
#include "gait/WalkingGait.h"
#include "link/LinkStatisticsJson.h"
#include "link/MonotonicClock.h"
#include "loop/BalanceParameters.h"
#include "session/StoredValue.h"

#include <QCoreApplication>
#include <QEvent>
#include <QJsonDocument>
#include <QMetaType>

#include <algorithm>
#include <utility>

namespace zmp::loop {

namespace {

constexpr std::size_t kGuiRingCapacity = 8192; // 80 s at 100 Hz: a stalled GUI loses nothing soon
// requestEmergencyStop()'s wake-up: posted at Qt::HighEventPriority, so that it overtakes the
// loop's queued calls posted after the batch of events its thread is working through (the calls
// of that batch take the request themselves: LoopThread).
const QEvent::Type kEmergencyEvent = static_cast<QEvent::Type>(QEvent::registerEventType());

std::string describe(const ParameterSet& set, const std::vector<std::size_t>& indices) {
    std::string text;
    for (std::size_t i : indices) {
        const auto& spec = set.model().specs()[i];
        text += (text.empty() ? "" : ", ") + spec.name + " = ";
        text += spec.isChoice() ? spec.choices.at(static_cast<std::size_t>(set.value(i)))
                                : std::to_string(set.value(i));
    }
    return text;
}

} // namespace

BalanceLoop::BalanceLoop(const robot::RobotDescription& description,
                         std::shared_ptr<ParameterExchange> parameters, QObject* parent)
    : QObject(parent)
    , description_(description)
    , parameters_(std::move(parameters))
    , active_(parameters_->latest())
    , pipeline_(description, kPeriodBeforeHello_s)
    , ring_(kGuiRingCapacity)
    , metrics_(description.normalisation.xZmpM)
    , lastMeasured_(description.homePosture()) {
    qRegisterMetaType<zmp::session::LoopState>();
    qRegisterMetaType<zmp::session::SessionEvent>();
    qRegisterMetaType<zmp::link::LinkStatistics>();
    qRegisterMetaType<zmp::loop::WalkOutcome>();
    qRegisterMetaType<zmp::loop::LoopFigures>();
    qRegisterMetaType<zmp::link::ConnectionState>();
    pipeline_.configure(active_);
    statisticsTimer_.setParent(this); // moves to the loop's thread with it
    connect(&statisticsTimer_, &QTimer::timeout, this, [this] {
        if (link_) {
            emit statisticsUpdated(link_->statistics(), ring_.dropped());
            LoopFigures figures;
            figures.latency = latency_.summary(link::monotonicNs());
            if (link_->state() == link::Link::State::Established) {
                figures.robotStatus = lastStatus_;
            }
            emit figuresUpdated(figures);
        }
    });
    holdBeforeCloseTimer_.setParent(this);
    holdBeforeCloseTimer_.setSingleShot(true);
    connect(&holdBeforeCloseTimer_, &QTimer::timeout, this, [this] {
        if (closeAfterHold_) {
            finishClose("no frame from the robot for " + std::to_string(kHoldSilence_ms) +
                        " ms while waiting for its hold; the link closes anyway");
        }
    });
}

void BalanceLoop::requestEmergencyStop() {
    emergencyRequested_.store(true);
    QCoreApplication::postEvent(this, new QEvent(kEmergencyEvent), Qt::HighEventPriority);
}

bool BalanceLoop::event(QEvent* e) {
    if (e->type() == kEmergencyEvent) {
        takeEmergencyRequest();
        return true;
    }
    return QObject::event(e);
}

void BalanceLoop::takeEmergencyRequest() {
    if (emergencyRequested_.exchange(false)) {
        emergencyStop();
    }
}

BalanceLoop::~BalanceLoop() = default;

void BalanceLoop::setTransport(std::unique_ptr<link::Transport> transport,
                               link::LinkSettings settings) {
    connection_.reset(); // it follows the link about to go
    link_ = std::make_unique<link::Link>(std::move(transport), settings);
    connection_ = std::make_unique<link::ConnectionMonitor>(*link_);
    connect(connection_.get(), &link::ConnectionMonitor::changed, this,
            &BalanceLoop::connectionChanged);
    latency_.clear();
    emit connectionChanged(connection_->state());
    connect(link_.get(), &link::Link::sensorFrameReceived, this, &BalanceLoop::onSensorFrame);
    connect(link_.get(), &link::Link::established, this, &BalanceLoop::onEstablished);
    connect(link_.get(), &link::Link::linkLost, this, &BalanceLoop::onLinkLost);
    connect(link_.get(), &link::Link::stateChanged, this, &BalanceLoop::onLinkState);
    connect(link_.get(), &link::Link::linkRestored, this, [this] {
        machine_.linkUp(); // frames again: holding may now be resumed
        emitEvent(session::SessionEvent::Kind::Link, "sensor frames flow again");
    });
    connect(link_.get(), &link::Link::errorReported, this, [this](const link::ErrorReport& e) {
        emitEvent(session::SessionEvent::Kind::Robot, "robot error report: " + e.text);
    });
    connect(link_.get(), &link::Link::robotRefused, this, [this](const QString& reason) {
        emitEvent(session::SessionEvent::Kind::Link, "robot refused: " + reason.toStdString());
        emit robotRefused(reason);
    });
}

void BalanceLoop::setSvr(std::shared_ptr<control::SvrController> svr) {
    pipeline_.setSvr(std::move(svr));
}

bool BalanceLoop::setGait(const GaitFile& file) {
    const std::string what = file.cycle ? "the gait from " + file.label() : "the designed gait";
    std::string text = "gait: designed";
    try {
        std::unique_ptr<gait::Gait> gait;
        if (file.cycle) {
            std::unique_ptr<gait::RecordedGait> recorded;
            if (file.human) {
                recorded = std::make_unique<gait::HumanGait>(description_, file.cycle);
            } else {
                recorded = std::make_unique<gait::RecordedGait>(description_, file.cycle);
            }
            const double step = pipeline_.currentPlan().stepLength;
            text =
                std::string(file.human ? "gait: human (its own body motion)" : "gait: recorded") +
                ", from " + file.label() + ", amplitude scale " +
                std::to_string(recorded->scaleFor(step)) + " for " + std::to_string(step) +
                " m steps";
            gait = std::move(recorded);
        } else {
            gait = std::make_unique<gait::WalkingGait>(description_, gait::WalkingGaitDesign{});
        }
        pipeline_.setGait(std::move(gait));
    } catch (const std::exception& e) {
        emitEvent(session::SessionEvent::Kind::Parameter, what + " refused: " + e.what());
        emit refused(QStringLiteral("gait"), QString::fromUtf8(e.what()));
        return false;
    }
    emitEvent(session::SessionEvent::Kind::Parameter, text);
    emit gaitChanged(QString::fromStdString(gaitDescription()));
    return true;
}

void BalanceLoop::recordParameters() {
    if (sink_) {
        // The first period these values are in force: this one when its step is still to come
        // (applied in onSensorFrame), else the next (walk(), setSink() between frames), so that
        // a re-run configures its pipeline before the very sample the loop did.
        const std::uint64_t from = steppedPeriod_ == period_ ? period_ + 1 : period_;
        sink_->record(session::ParameterSetRecord{from, link::monotonicNs(), active_.version(),
                                                  active_.toJson()});
    }
}

void BalanceLoop::emitEvent(session::SessionEvent::Kind kind, std::string text) {
    session::SessionEvent event;
    event.time_ns = link::monotonicNs();
    event.period = period_;
    event.kind = kind;
    event.text = std::move(text);
    if (sink_) {
        sink_->record(event);
    }
    emit eventOccurred(event);
}

void BalanceLoop::take(const std::optional<Transition>& t, const char* what) {
    if (!t) {
        emit refused(QString::fromUtf8(what), QString::fromStdString(machine_.refusal()));
        return;
    }
    emitEvent(session::SessionEvent::Kind::State,
              std::string(toString(t->from)) + " -> " + toString(t->to) + ": " + t->reason);
    emit stateChanged(t->from, t->to, QString::fromStdString(t->reason));
}

void BalanceLoop::connectLink() {
    if (!link_) {
        emit refused(QStringLiteral("connect"), QStringLiteral("no transport"));
        return;
    }
    if (closeAfterHold_) {
        emit refused(QStringLiteral("connect"),
                     QStringLiteral("the link is closing (waiting for the robot's hold)"));
        return;
    }
    for (const auto& note : systemNotes_) {
        emitEvent(session::SessionEvent::Kind::System, note);
    }
    emitEvent(session::SessionEvent::Kind::Link,
              "connecting to " + link_->transport().describe().toStdString());
    link_->open();
    statisticsTimer_.start(500);
}

void BalanceLoop::disconnectLink() {
    if (!link_ || closeAfterHold_) {
        return;
    }
    if (!commanding() || link_->state() != link::Link::State::Established) {
        closeLink();
        return;
    }
    // The robot is left holding, never walking, when the console lets go: hold first, close
    // once the robot says it holds (onSensorFrame), so that it is not left to its watchdog.
    emitEvent(session::SessionEvent::Kind::Operator,
              "disconnect: the robot is put on hold before the link closes");
    take(machine_.consoleHold("disconnect"), "hold");
    holdCause_ = {WalkOutcome::Stopped, "disconnected by the operator"};
    awaitingRelease_ = false;
    link_->engageHold();
    closeAfterHold_ = true;
    holdWaitFrames_ = 0;
    holdBeforeCloseTimer_.start(kHoldSilence_ms);
}

void BalanceLoop::finishClose(const std::string& how) {
    emitEvent(session::SessionEvent::Kind::Link, how);
    closeLink();
}

void BalanceLoop::closeLink() {
    if (!link_) {
        return;
    }
    closeAfterHold_ = false;
    forgetWalkWhenConnected();
    holdBeforeCloseTimer_.stop();
    if (commanding() ||
        (machine_.state() == LoopState::Holding && !(lastStatus_ & link::StatusBit::HoldActive))) {
        link_->engageHold(); // the robot is left holding, never walking, when the console lets go
    }
    link_->close();
    statisticsTimer_.stop();
    latency_.clear(); // the next connection's figures start afresh
    take(machine_.linkClosed("closed by the operator"), "disconnect");
    pipeline_.reset();
    endWalk(abandoned_ ? abandoned_->outcome : WalkOutcome::Stopped,
            abandoned_ ? abandoned_->reason : "disconnected by the operator");
}

WalkOutcome BalanceLoop::refusalOutcome() const {
    switch (machine_.state()) {
    case LoopState::Holding:
        return holdCause_.outcome;
    case LoopState::Disconnected:
        return WalkOutcome::LinkLost;
    default:
        return WalkOutcome::Stopped;
    }
}

bool BalanceLoop::commanding() const {
    const LoopState s = machine_.state();
    return s == LoopState::Standing || s == LoopState::Walking || s == LoopState::Stopping;
}

void BalanceLoop::endWalk(WalkOutcome outcome, const std::string& reason) {
    if (!walkActive_) {
        return;
    }
    walkActive_ = false;
    walkPending_.reset();
    abandoned_.reset();
    // The step in progress ends with the walk: its indexes come before walkEnded, so that
    // whoever waits for the end has every step (eqs. 12-13).
    if (const auto last = metrics_.finish()) {
        emit stepCutShort(last->step); // not walked to its end: measured, not counted
        emit stepFinished(last->step, last->xnRms, last->nmRms_deg, last->samples);
    }
    emitEvent(session::SessionEvent::Kind::State,
              std::string("walk ended: ") + machineName(outcome) + " (" + reason + ")");
    if (link_) {
        // The recording keeps what the link rejected, by reason (authenticated or not).
        emitEvent(session::SessionEvent::Kind::Link,
                  "link at the walk's end: " + QJsonDocument(link::toJson(link_->statistics()))
                                                   .toJson(QJsonDocument::Compact)
                                                   .toStdString());
    }
    emit walkEnded(outcome, QString::fromStdString(reason));
    if (std::exchange(letGoAfterWalk_, false) && link_ &&
        link_->state() == link::Link::State::Established) {
        disconnectLink(); // in this period: nothing of the robot's after the walk is left to chance
    }
}

void BalanceLoop::onEstablished(const link::Hello& robot) {
    frameSinceConnect_ = false;
    emitEvent(session::SessionEvent::Kind::Link,
              "robot " + std::to_string(robot.robotId) + " answered, protocol " +
                  std::to_string(robot.versionMajor) + "." + std::to_string(robot.versionMinor) +
                  (link_ && link_->statistics().authenticated ? ", authenticated"
                                                              : ", not authenticated"));
    // The control period is the robot's (its HELLO): the filter and the controller are designed
    // for it before the first period runs.
    if (robot.periodUs > 0) {
        const double period_s = static_cast<double>(robot.periodUs) * 1e-6;
        try {
            pipeline_.setPeriod(period_s);
            pipeline_.configure(active_);
            emitEvent(session::SessionEvent::Kind::Link, "control period " +
                                                             std::to_string(robot.periodUs) +
                                                             " us, from the robot's HELLO");
        } catch (const std::exception& e) {
            emitEvent(session::SessionEvent::Kind::Link, "the robot's period of " +
                                                             std::to_string(robot.periodUs) +
                                                             " us is refused: " + e.what());
        }
    } else {
        emitEvent(session::SessionEvent::Kind::Link,
                  "the robot's HELLO names no period: the control period stays " +
                      std::to_string(std::lround(pipeline_.periodS() * 1e6)) + " us");
    }
    if (machine_.state() == LoopState::Disconnected) {
        take(machine_.linkUp(), "link up");
    }
}

void BalanceLoop::onLinkState(link::Link::State state, const QString& reason) {
    if (state == link::Link::State::Connecting && machine_.state() == LoopState::Connected) {
        // The transport went away before anything was commanded: back to disconnected.
        take(machine_.linkClosed(reason.toStdString()), "link state");
        endWalk(WalkOutcome::LinkLost, "link lost: " + reason.toStdString());
    }
}

void BalanceLoop::onLinkLost(const QString& reason) {
    if (closeAfterHold_) {
        finishClose("the link was lost (" + reason.toStdString() +
                    ") before the robot reported its hold");
        return;
    }
    const bool wasCommanding = commanding();
    if (machine_.state() == LoopState::Connected) {
        take(machine_.linkClosed(reason.toStdString()), "link lost");
    } else {
        take(machine_.linkLost(reason.toStdString()), "link lost");
        holdCause_ = {WalkOutcome::LinkLost, "link lost: " + reason.toStdString()};
    }
    if (wasCommanding && link_) {
        // "Holding" must be the robot's state, not only the console's: a loss shorter than the
        // robot's watchdog leaves it obeying commands (the console's heartbeats keep that
        // watchdog fed). The HOLD goes out again with every frame until the robot reports it
        // (link::Link), so it reaches the robot as soon as the link is back.
        link_->engageHold();
    }
    // Walking, or still standing up for it: the walk is over either way.
    if (abandoned_) {
        endWalk(abandoned_->outcome, abandoned_->reason + "; the link was lost (" +
                                         reason.toStdString() +
                                         ") before the robot reported its hold");
    } else {
        endWalk(WalkOutcome::LinkLost, "link lost: " + reason.toStdString());
    }
}

void BalanceLoop::stand() {
    const LoopState before = machine_.state();
    if (before == LoopState::Holding) {
        resume();
        return;
    }
    take(machine_.stand(), "stand");
    if (machine_.state() == LoopState::Standing && before != LoopState::Standing) {
        if ((lastStatus_ & link::StatusBit::HoldActive) && link_) {
            // Left holding by a console before this one: standing takes the robot back.
            emitEvent(session::SessionEvent::Kind::Link,
                      "the robot was holding: HOLD RELEASE to stand");
            link_->releaseHold();
            awaitingRelease_ = true;
        }
        pipeline_.beginStanding(lastRobotTime_, lastMeasured_);
    }
}

void BalanceLoop::walk(int steps) {
    if (machine_.state() == LoopState::Standing && !pipeline_.settled(lastRobotTime_)) {
        walkPending_ = steps; // begins in the first period the posture is reached
        if (!walkActive_) {
            walkActive_ = true; // a fall or a loss while standing up ends it (endWalk)
            stopRequested_ = false;
        }
        return;
    }
    walkPending_.reset();
    const auto t = machine_.walk();
    take(t, "walk");
    if (!t) {
        // Refused (not standing): the walk asked for ends here, as what stands in its way.
        walkActive_ = true;
        endWalk(refusalOutcome(), "the walk was refused: " + machine_.refusal());
        return;
    }
    if (t) {
        walkActive_ = true;
        stopRequested_ = false;
        applyParameters(true);
        stepsWanted_ = std::max(steps, 0);
        pipeline_.startWalk(lastRobotTime_, stepsWanted_);
    }
}

void BalanceLoop::walkWhenConnected(int steps, bool letGoAfter) {
    walkOnConnect_ = steps;
    letGoAfterWalk_ = letGoAfter;
}

bool BalanceLoop::cancelWalkWhenConnected() {
    if (!walkOnConnect_) {
        return false;
    }
    // A stop or an emergency stop while connecting: the connection's first frame must find no
    // walk to begin, and whoever asked for it (loop::WalkRun) hears how it ended (endWalk).
    walkOnConnect_.reset();
    walkActive_ = true;
    stopRequested_ = true;
    return true;
}

void BalanceLoop::forgetWalkWhenConnected() {
    walkOnConnect_.reset();
    letGoAfterWalk_ = false;
}

void BalanceLoop::stop() {
    if (cancelWalkWhenConnected()) {
        endWalk(WalkOutcome::Stopped, "stopped by the operator before the walk began");
        return;
    }
    if (walkPending_) {
        // Stopped while still standing up for it: the walk never begins.
        walkPending_.reset();
        endWalk(WalkOutcome::Stopped, "stopped by the operator before the walk began");
        return;
    }
    const auto t = machine_.stop("stop requested");
    take(t, "stop");
    if (t) {
        stopRequested_ = true;
        pipeline_.stopWalk();
    }
}

void BalanceLoop::emergencyStop() {
    emitEvent(session::SessionEvent::Kind::Operator, "emergency stop");
    cancelWalkWhenConnected(); // its walkEnded below: the walk asked for never begins
    take(machine_.emergencyStop(), "emergency stop");
    holdCause_ = {WalkOutcome::EmergencyStop, "emergency stop by the operator"};
    if (link_) {
        link_->engageHold(); // the robot holds its posture at once; no command follows
    }
    awaitingRelease_ = false;
    endWalk(WalkOutcome::EmergencyStop, "emergency stop by the operator");
}

bool BalanceLoop::abandonWalk(WalkOutcome outcome, const QString& reason) {
    const std::string why = reason.toStdString();
    walkOnConnect_.reset(); // a walk not begun yet is not begun at all
    emitEvent(session::SessionEvent::Kind::Operator, "the console lets go: " + why);
    const bool wasCommanding = commanding();
    if (wasCommanding) {
        take(machine_.consoleHold(why), "hold");
        holdCause_ = {outcome, why};
    }
    awaitingRelease_ = false;
    if (!walkActive_) {
        if (wasCommanding && link_) {
            link_->engageHold();
        }
        return false;
    }
    if (!wasCommanding || !link_ || link_->state() != link::Link::State::Established) {
        endWalk(outcome, why); // nothing to hold (not commanding, or no link)
        return true;
    }
    link_->engageHold();
    if (lastStatus_ & link::StatusBit::HoldActive) {
        endWalk(outcome, why);
    } else {
        abandoned_ = WalkEnd{outcome, why}; // ends when a frame shows the hold (onSensorFrame)
    }
    return true;
}

void BalanceLoop::resume() {
    const auto t = machine_.resume();
    take(t, "resume");
    if (t) {
        if (link_) {
            link_->releaseHold();
            awaitingRelease_ = true; // its hold bits are the console's until the robot lets go
        }
        pipeline_.reset();
        pipeline_.beginStanding(lastRobotTime_, lastMeasured_);
    }
}

void BalanceLoop::applyParameters(bool atBoundary) {
    const auto change = active_.offer(parameters_->latest(), atBoundary);
    std::vector<std::size_t> applied = change.applied;
    if (atBoundary && active_.pending()) {
        const auto more = active_.stepBoundary();
        applied.insert(applied.end(), more.begin(), more.end());
    }
    if (applied.empty() && change.deferred.empty()) {
        return;
    }
    if (!applied.empty()) {
        try {
            pipeline_.configure(active_);
        } catch (const std::exception& e) {
            emitEvent(session::SessionEvent::Kind::Parameter,
                      std::string("parameters refused, the previous ones stay: ") + e.what());
            return;
        }
        recordParameters();
        emitEvent(session::SessionEvent::Kind::Parameter,
                  "applied v" + std::to_string(active_.target().version()) + ": " +
                      describe(active_.target(), applied));
        if (active_.choice(param::kController) == "svr" && pipeline_.controllerKind() != "svr") {
            emitEvent(session::SessionEvent::Kind::Parameter,
                      "no SVR model is loaded: the loop runs without a controller");
        }
    }
    if (!change.deferred.empty()) {
        emitEvent(session::SessionEvent::Kind::Parameter,
                  "at the next step, v" + std::to_string(change.version) + ": " +
                      describe(active_.target(), change.deferred));
    }
    if (!active_.pending()) {
        emit parametersApplied(active_.version());
    }
}

void BalanceLoop::onSensorFrame(const link::ReceivedSensorFrame& frame) {
    takeEmergencyRequest(); // the next tick at the latest, whatever is queued
    ++period_;
    if (walkOnConnect_ && frameSinceConnect_) {
        // walkWhenConnected(): the connection's first frame was taken connected; standing
        // begins from its time and posture, before this one is read, exactly as for a stand
        // asked between two frames (what a re-run of the recording reproduces, WhatIfRun).
        const int steps = *std::exchange(walkOnConnect_, std::nullopt);
        if (machine_.state() != LoopState::Standing) {
            stand();
        }
        walk(steps);
    }
    frameSinceConnect_ = true;

    PeriodInput in;
    std::copy(frame.frame.forces.begin(), frame.frame.forces.end(), in.forceCounts.begin());
    if (frame.frame.servoPositions) {
        robot::JointAngles q;
        // As the recording keeps them (-0 as 0): a re-run is given exactly these.
        std::transform(frame.frame.servoPositions->begin(), frame.frame.servoPositions->end(),
                       q.begin(), session::asStored);
        in.servoPositions = q;
        lastMeasured_ = q;
    }
    in.robotTime_s = static_cast<double>(frame.robotTimeUs) * 1e-6;
    in.robotStatus = frame.frame.status;
    in.arrival_ns = frame.arrivalNs;
    in.sensorSequence = frame.seq;
    lastRobotTime_ = in.robotTime_s;
    lastStatus_ = frame.frame.status;
    if (awaitingRelease_ && !frame.frame.has(link::StatusBit::HoldActive)) {
        awaitingRelease_ = false; // the release reached the robot
    }
    const LoopState state = machine_.state();
    const bool walking = state == LoopState::Walking || state == LoopState::Stopping;

    // Parameters: at once when standing, at the step boundary when walking (before the new
    // step is planned, so the gait and the reference take them together).
    applyParameters(!walking || pipeline_.stepBeginsAt(in.robotTime_s));

    session::LoopSample sample;
    robot::JointAngles command{};
    pipeline_.step(in, walking, sample, command);
    steppedPeriod_ = period_;
    const bool commanding = state == LoopState::Standing || walking;
    bool written = false;
    if (commanding && link_) {
        link::JointCommand c;
        c.answersSeq = frame.seq;
        std::copy(command.begin(), command.end(), c.targets.begin());
        written = link_->send(c).has_value();
    }
    sample.period = period_;
    sample.parameterVersion = active_.version();
    sample.state = state;
    const qint64 writtenNs = link::monotonicNs();
    sample.latency_s = static_cast<double>(writtenNs - frame.arrivalNs) * 1e-9;
    if (written) {
        latency_.add(writtenNs, sample.latency_s); // arrival to command written
    }

    std::optional<WalkEnd> ended;
    if (frame.frame.has(link::StatusBit::Fallen) && state != LoopState::Holding &&
        state != LoopState::Disconnected) {
        emitEvent(session::SessionEvent::Kind::Robot, "the robot reports a fall");
        take(machine_.fell(), "fall");
        holdCause_ = {WalkOutcome::Fell, "the robot fell"};
        if (link_) {
            link_->engageHold();
        }
        ended = WalkEnd{WalkOutcome::Fell, "the robot fell"};
    } else if (const auto held = robotHold(frame.frame)) {
        // The robot's own hold (its command watchdog): it ignores every command from now on,
        // so the walk is over and the loop holds with it (docs/reliability.md).
        emitEvent(session::SessionEvent::Kind::Robot, *held);
        take(machine_.robotHeld(*held), "robot hold");
        holdCause_ = {WalkOutcome::RobotHeld, *held};
        if (link_) {
            link_->engageHold(); // the console's hold too: resume() releases it
        }
        ended = WalkEnd{WalkOutcome::RobotHeld, *held};
    } else if (abandoned_ && frame.frame.has(link::StatusBit::HoldActive)) {
        ended = abandoned_; // the robot holds: the console may let go
    } else if (walking) {
        if (state == LoopState::Walking && pipeline_.closingStep()) {
            take(machine_.stop(stepsWanted_ > 0 ? kLastStepBegan : "stop requested"), "stop");
        }
        if (pipeline_.walkFinished()) {
            take(machine_.stepFinished(), "walk finished");
            sample.state = machine_.state(); // standing: this sample closes the last step
            if (stopRequested_ && stepsWanted_ > 0) {
                ended = WalkEnd{WalkOutcome::Stopped, "stopped by the operator before the " +
                                                          std::to_string(stepsWanted_) +
                                                          " steps asked for"};
            } else {
                ended = WalkEnd{WalkOutcome::Walked, stepsWanted_ > 0
                                                         ? "every step asked for was walked"
                                                         : "walked until stopped"};
            }
        }
    }

    if (const auto finished = metrics_.add(sample)) {
        emit stepFinished(finished->step, finished->xnRms, finished->nmRms_deg, finished->samples);
    }
    if (walkPending_ && machine_.state() == LoopState::Standing &&
        pipeline_.settled(lastRobotTime_)) {
        walk(*walkPending_);
    } else if (walkPending_ && machine_.state() != LoopState::Standing) {
        walkPending_.reset(); // held or disconnected meanwhile: the walk is off
    }

    ring_.push(sample);
    if (sink_) {
        sink_->record(sample);
    }
    if (ended) {
        endWalk(ended->outcome, ended->reason);
    }
    if (closeAfterHold_) {
        // After this frame's sample is out: the recording and the plots show the hold.
        if (frame.frame.has(link::StatusBit::HoldActive)) {
            finishClose("the robot reports its hold: the link closes");
        } else if (++holdWaitFrames_ >= kHoldBeforeClose_periods) {
            finishClose("the robot did not report its hold in " +
                        std::to_string(kHoldBeforeClose_periods) +
                        " of its periods; the link closes anyway");
        } else {
            holdBeforeCloseTimer_.start(kHoldSilence_ms);
        }
    }
}

std::optional<std::string> BalanceLoop::robotHold(const link::SensorFrame& frame) const {
    // Only while the console commands and has not itself asked for the hold or its release
    // (both take a period or two to reach the robot).
    if (!commanding() || awaitingRelease_ || !frame.has(link::StatusBit::HoldActive)) {
        return std::nullopt;
    }
    return std::string(frame.has(link::StatusBit::CommandTimeout)
                           ? "the robot holds by itself: its watchdog saw no command in time "
                             "(HOLD_ACTIVE + COMMAND_TIMEOUT); it ignores commands until resumed"
                           : "the robot holds by itself (HOLD_ACTIVE): it ignores commands until "
                             "resumed");
}

} // namespace zmp::loop
