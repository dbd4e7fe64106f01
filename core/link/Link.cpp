#include "link/Link.h"

#include "link/MonotonicClock.h"

#include <algorithm>

namespace zmp::link {

namespace {

template <class... Ts> struct Overloaded : Ts... { using Ts::operator()...; };
template <class... Ts> Overloaded(Ts...) -> Overloaded<Ts...>;

int ceilMs(std::chrono::microseconds t) {
    return static_cast<int>((t.count() + 999) / 1000);
}

qint64 nanoseconds(std::chrono::microseconds t) {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(t).count();
}

} // namespace

Link::Link(std::unique_ptr<Transport> transport, LinkSettings settings, QObject* parent)
    : QObject(parent)
    , transport_(std::move(transport))
    , settings_(settings)
    , auth_(Role::Console, settings.key)
    , period_(settings.period) {
    encoder_.attach(auth_);
    decoder_.attach(auth_);
    // A child, so that moving the link to the loop's thread moves its transport too.
    transport_->setParent(this);
    connect(transport_.get(), &Transport::opened, this, &Link::onOpened);
    connect(transport_.get(), &Transport::stateChanged, this, &Link::onTransportState);
    connect(transport_.get(), &Transport::bytesReceived, this, &Link::onBytes);

    watchdog_.setSingleShot(true);
    watchdog_.setTimerType(Qt::PreciseTimer);
    connect(&watchdog_, &QTimer::timeout, this, &Link::onWatchdog);
    helloTimer_.setInterval(settings_.helloInterval);
    connect(&helloTimer_, &QTimer::timeout, this, &Link::sendHello);
    heartbeatTimer_.setInterval(settings_.heartbeatInterval);
    connect(&heartbeatTimer_, &QTimer::timeout, this, &Link::sendHeartbeat);
}

Link::~Link() {
    // The transport goes first, while the timers still exist: closing its device may report a
    // loss, which must not reach a half-destroyed link.
    QObject::disconnect(transport_.get(), nullptr, this, nullptr);
    transport_.reset();
}

void Link::open() {
    if (state_ == State::Closed) {
        setState(State::Connecting, tr("opening %1").arg(transport_->describe()));
    }
    transport_->open();
}

void Link::close() {
    watchdog_.stop();
    helloTimer_.stop();
    heartbeatTimer_.stop();
    transport_->close();
    window_.clear();
    setState(State::Closed, tr("closed by hand"));
}

std::chrono::microseconds Link::watchdogTimeout() const {
    if (settings_.watchdogTimeout.count() > 0) {
        return settings_.watchdogTimeout;
    }
    return period_ * settings_.watchdogPeriods;
}

LinkStatistics Link::statistics() const {
    LinkStatistics s = tracker_.snapshot(decoder_.stats(), monotonicNs());
    s.implausible = window_.stats();
    // Gaps and rewinds of the robot's own sequence: over the frames the window accepted, so
    // that a spoofed frame far ahead does not read as hundreds of frames lost (issue 12).
    s.received.seqGaps = s.implausible.missing;
    s.received.seqRewinds = s.implausible.rewinds;
    s.authenticated = auth_.keyed();
    s.unauthentic = auth_.stats();
    return s;
}

std::optional<std::uint16_t> Link::send(const Message& message) {
    if (!transport_->isOpen()) {
        // Not encoded: a frame never sent must not take a sequence number (the robot would
        // count it as lost).
        tracker_.sendFailed();
        return std::nullopt;
    }
    if (auth_.keyed() && !auth_.established() && !std::holds_alternative<Hello>(message)) {
        // No session yet: the robot could not check the frame and would drop it.
        tracker_.sendFailed();
        return std::nullopt;
    }
    return write(encoder_.encode(message));
}

std::optional<std::uint16_t> Link::write(const EncodedFrame& frame) {
    if (!transport_->isOpen() || !transport_->write(frame.bytes())) {
        tracker_.sendFailed();
        return std::nullopt;
    }
    tracker_.frameSent(frame.size);
    return frame.seq;
}

void Link::engageHold() {
    pendingHold_ = HoldMode::Engage;
    send(Hold{HoldMode::Engage});
}

void Link::releaseHold() {
    pendingHold_ = HoldMode::Release;
    send(Hold{HoldMode::Release});
}

void Link::onOpened() {
    // Whatever was half-received before belongs to the old connection.
    decoder_.resynchronise();
    encoder_.restart();
    window_.clear(); // the robot's next HELLO anchors it again
    if (everOpened_) {
        tracker_.reconnected();
    }
    everOpened_ = true;
    setState(State::Handshaking, tr("%1 open, waiting for the robot").arg(transport_->describe()));
    sendHello();
    helloTimer_.start();
    heartbeatTimer_.start();
}

void Link::onTransportState(Transport::State state, const QString& reason) {
    // The transport lost its device, or an attempt failed: either way nothing flows.
    if (state == Transport::State::Reconnecting && state_ != State::Closed &&
        state_ != State::Connecting) {
        lose(reason);
    }
}

void Link::lose(const QString& reason) {
    watchdog_.stop();
    const bool wasUp = state_ == State::Established;
    if (!transport_->isOpen()) {
        helloTimer_.stop();
        heartbeatTimer_.stop();
        setState(State::Connecting, reason);
    } else {
        setState(wasUp ? State::Lost : State::Handshaking, reason);
    }
    if (wasUp) {
        tracker_.linkLost();
        emit linkLost(reason);
    }
}

void Link::feedWatchdog(qint64 nowNs) {
    // A valid frame only moves the deadline: the timer is not restarted for every frame (that
    // was a timer unregistered and registered again each period, on the loop's latency path);
    // when it fires it looks at the last frame and waits for the rest of the time if need be.
    lastValidFrameNs_ = nowNs;
    watchdogGraceUsed_ = false;
    if (!watchdog_.isActive()) {
        armWatchdogFor(nowNs + nanoseconds(watchdogTimeout()));
    }
}

void Link::armWatchdogFor(qint64 dueNs) {
    watchdogDueNs_ = dueNs;
    const qint64 remainingNs = std::max<qint64>(dueNs - monotonicNs(), 0);
    watchdog_.start(ceilMs(std::chrono::microseconds((remainingNs + 999) / 1000)));
}

void Link::onWatchdog() {
    const qint64 now = monotonicNs();
    const qint64 timeoutNs = nanoseconds(watchdogTimeout());
    const qint64 deadline = std::max(lastValidFrameNs_ + timeoutNs, graceUntilNs_);
    if (now < deadline) {
        armWatchdogFor(deadline); // frames came since it was armed
        return;
    }
    // A timer that fires more than a period late says the console itself was not running (a
    // loaded or frozen machine): the robot's frames may be waiting unread, or the robot, on the
    // same frozen machine when simulated, has not had its turn yet. That silence is not the
    // robot's: wait one more timeout from now, once per silence, before calling the link lost.
    if (!watchdogGraceUsed_ && now - watchdogDueNs_ > nanoseconds(period_)) {
        watchdogGraceUsed_ = true;
        tracker_.consoleStalled();
        graceUntilNs_ = now + timeoutNs;
        armWatchdogFor(graceUntilNs_);
        return;
    }
    lose(tr("no valid sensor frame for %1 ms")
             .arg(static_cast<double>(watchdogTimeout().count()) / 1000.0));
    // The robot may have restarted and be waiting for a HELLO.
    helloTimer_.start();
}

void Link::onBytes(const QByteArray& bytes, qint64 arrivalNs) {
    const std::span<const std::uint8_t> view(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                             static_cast<std::size_t>(bytes.size()));
    const std::uint32_t failingBefore = decoder_.robotHellosFailingTag();
    decoder_.feed(view, [this, arrivalNs](const Frame& frame) { handle(frame, arrivalNs); });
    // A keyed console cannot tell a wrong key from a dead line by its own frames (the robot
    // drops them unanswered); what it sees is the robot's HELLO failing its tag. Before any
    // session that is the other key, not an attack on one: refuse, as for a key on one side
    // only. The robot cannot read an ERROR tagged with this key: none is sent.
    if (decoder_.robotHellosFailingTag() != failingBefore && state_ == State::Handshaking) {
        refuse(tr("the robot's HELLO fails its tag: the key is not the robot's (give the "
                  "console the robot's key, --key FILE)"),
               std::nullopt);
    }
}

void Link::handle(const Frame& frame, qint64 arrivalNs) {
    // Once a robot is accepted, a frame that cannot follow its last one is dropped here,
    // before anything (the watchdog, the hold, the loop, the gait clock) sees it. A HELLO is
    // the protocol's own re-base and goes to the handshake's rules.
    if (!std::holds_alternative<Hello>(frame.message)) {
        const auto* sensor = std::get_if<SensorFrame>(&frame.message);
        const auto rejection = window_.check(
            frame.seq, sensor ? std::optional<std::uint32_t>(sensor->robotTimeUs) : std::nullopt);
        if (rejection) {
            emit frameRejected(frame, *rejection, arrivalNs);
            return;
        }
    }
    emit frameReceived(frame, arrivalNs);
    std::visit(Overloaded{
                   [&](const Hello& h) { handleHello(h, frame.seq, frame.tagged); },
                   [&](const SensorFrame& s) { handleSensorFrame(frame.seq, s, arrivalNs); },
                   [&](const Heartbeat& h) { handleHeartbeat(h, arrivalNs); },
                   [&](const ErrorReport& e) { emit errorReported(e); },
                   [](const JointCommand&) {}, // console -> robot only: ignored here
                   [](const Hold&) {},
               },
               frame.message);
}

QString Link::keyRefusal(bool robotTagged, ErrorReport& report) const {
    if (robotTagged == auth_.keyed()) {
        return {};
    }
    // A keyed console never obeys an unauthenticated robot; an unkeyed one cannot check a tag.
    report.code = ErrorCode::KeyMismatch;
    report.detail = robotTagged ? 1 : 0;
    report.text = robotTagged ? "console has no key" : "console needs a key";
    return robotTagged ? tr("the robot authenticates its link and this console has no key: "
                            "give it the robot's key (--key FILE)")
                       : tr("the robot's link is not authenticated (it has no key) and this "
                            "console was given one: give the robot the same key, or connect "
                            "without --key for the bench");
}

void Link::refuse(const QString& refusal, const std::optional<ErrorReport>& report) {
    window_.clear();
    if (report && report->code == ErrorCode::VersionMismatch) {
        write(encoder_.encodePlain(*report)); // readable by a peer of any version
    } else if (report) {
        send(*report);
    }
    helloTimer_.stop(); // asking again will not change its answer
    emit robotRefused(refusal);
}

void Link::handleHello(const Hello& hello, std::uint16_t seq, bool tagged) {
    if (hello.role != Role::Robot) {
        return; // our own HELLO echoed by a loopback: not a robot
    }
    QString refusal;
    ErrorReport report{ErrorCode::Other, 0, seq, {}};
    if (hello.versionMajor != ZMP_WIRE_VERSION_MAJOR) {
        refusal = tr("the robot speaks protocol %1.%2, this console %3.%4")
                      .arg(hello.versionMajor)
                      .arg(hello.versionMinor)
                      .arg(ZMP_WIRE_VERSION_MAJOR)
                      .arg(ZMP_WIRE_VERSION_MINOR);
        report = {ErrorCode::VersionMismatch, ZMP_WIRE_VERSION_MAJOR, seq,
                  "console speaks v" + std::to_string(ZMP_WIRE_VERSION_MAJOR)};
    } else if (hello.sensorCount != kSensorCount || hello.jointCount != kJointCount) {
        refusal = tr("the robot reports %1 sensors and %2 joints; expected %3 and %4")
                      .arg(hello.sensorCount)
                      .arg(hello.jointCount)
                      .arg(kSensorCount)
                      .arg(kJointCount);
        report = {ErrorCode::CountMismatch,
                  static_cast<std::uint8_t>(hello.sensorCount != kSensorCount ? 0 : 1), seq,
                  "expected " + std::to_string(kSensorCount) + " sensors, " +
                      std::to_string(kJointCount) + " joints"};
    } else if (settings_.expectedRobotId != 0 && hello.robotId != settings_.expectedRobotId) {
        refusal = tr("robot %1 answered; expected robot %2")
                      .arg(hello.robotId)
                      .arg(settings_.expectedRobotId);
        report = {ErrorCode::Other, 0, seq, "not the robot expected"};
    } else {
        refusal = keyRefusal(tagged, report);
    }
    if (!refusal.isEmpty()) {
        refuse(refusal, report);
        return;
    }
    if (auth_.keyed()) {
        auth_.adopt(auth_.consoleNonce(), hello.nonce, seq); // the session this HELLO answers
    }
    robot_ = hello;
    robotClock_.reset();
    tracker_.robotRestarted();
    if (hello.periodUs > 0) {
        period_ = std::chrono::microseconds(hello.periodUs);
    }
    window_.anchor(seq, period_);
    helloTimer_.stop();
    setState(State::Established, tr("robot %1 answered").arg(hello.robotId));
    watchdog_.stop();
    feedWatchdog(monotonicNs());
    emit established(hello);
}

void Link::handleSensorFrame(std::uint16_t seq, const SensorFrame& frame, qint64 arrivalNs) {
    if (state_ != State::Established && state_ != State::Lost) {
        return; // before the handshake: not yet the loop's business
    }
    feedWatchdog(arrivalNs);
    ReceivedSensorFrame received{seq, frame, arrivalNs, robotClock_.unwrap(frame.robotTimeUs)};
    tracker_.sensorFrame(arrivalNs, received.robotTimeUs);
    if (state_ == State::Lost) {
        helloTimer_.stop();
        setState(State::Established, tr("sensor frames again"));
        emit linkRestored();
    }
    if (pendingHold_) {
        const bool holding = frame.has(HoldActive);
        if ((*pendingHold_ == HoldMode::Engage) == holding) {
            pendingHold_.reset(); // the robot confirmed
        } else {
            send(Hold{*pendingHold_});
        }
    }
    emit sensorFrameReceived(received);
}

void Link::handleHeartbeat(const Heartbeat& heartbeat, qint64 arrivalNs) {
    if (!heartbeat.echoSeq) {
        return; // the robot's own heartbeat: it is alive, the sensor frames say so already
    }
    for (auto& [seq, sentNs] : heartbeatsSent_) {
        if (sentNs != 0 && seq == *heartbeat.echoSeq) {
            tracker_.roundTrip(arrivalNs - sentNs);
            sentNs = 0;
            return;
        }
    }
}

void Link::sendHello() {
    if (auth_.keyed()) {
        auth_.begin(freshNonce()); // each HELLO a new session: an old answer cannot pass
    }
    Hello hello;
    hello.role = Role::Console;
    hello.robotId = settings_.expectedRobotId;
    send(hello);
}

void Link::sendHeartbeat() {
    if (auth_.keyed() && !auth_.established()) {
        return; // no session yet: the robot could not check it
    }
    const qint64 now = monotonicNs();
    const auto seq =
        send(Heartbeat{static_cast<std::uint32_t>((now / 1000) & 0xFFFFFFFF), std::nullopt});
    if (seq) {
        heartbeatsSent_[nextHeartbeatSlot_] = {*seq, now};
        nextHeartbeatSlot_ = (nextHeartbeatSlot_ + 1) % heartbeatsSent_.size();
    }
}

void Link::setState(State state, const QString& reason) {
    if (state == state_) {
        return;
    }
    state_ = state;
    emit stateChanged(state, reason);
}

} // namespace zmp::link
