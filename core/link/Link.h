#pragma once
// The console's end of the link: a transport, the decoder and encoder, the handshake, the
// heartbeat, the statistics and the watchdog (docs/protocol.md, docs/reliability.md).
//
// Lives in the loop's thread with its transport (its child). Received messages come out as
// signals, stamped with their arrival; commands go out through send(), written at once.
// The watchdog raises linkLost() when no valid sensor frame arrived for watchdogTimeout().

#include "link/Decoder.h"
#include "link/Encoder.h"
#include "link/LinkSettings.h"
#include "link/LinkStatistics.h"
#include "link/PlausibilityWindow.h"
#include "link/RobotClock.h"
#include "link/Transport.h"

#include <QObject>
#include <QTimer>

#include <array>
#include <memory>
#include <optional>

namespace zmp::link {

/// A sensor frame as the loop wants it: with its sequence (to answer it), its arrival on the
/// monotonic clock and the robot's time unwrapped to 64 bits.
struct ReceivedSensorFrame {
    std::uint16_t seq = 0;
    SensorFrame frame;
    qint64 arrivalNs = 0;
    std::int64_t robotTimeUs = 0;
};

class Link : public QObject {
    Q_OBJECT
public:
    enum class State {
        Closed,      ///< not opened, or closed by hand
        Connecting,  ///< the transport is not open (yet, or again)
        Handshaking, ///< the transport is open, no valid robot HELLO yet
        Established, ///< the robot answered; sensor frames flow
        Lost,        ///< established, then the watchdog fired; waiting for frames again
    };
    Q_ENUM(State)

    explicit Link(std::unique_ptr<Transport> transport, LinkSettings settings = {},
                  QObject* parent = nullptr);
    ~Link() override;

    void open();
    /// By hand: closes the transport and cancels its reconnection.
    void close();

    /// Encodes and writes at once; the sequence number the frame carries, or nothing when the
    /// transport is not open or refused it. Throws std::invalid_argument for what the wire
    /// cannot carry (an angle beyond +-kMaxWireAngleRad).
    std::optional<std::uint16_t> send(const Message& message);

    /// Sends HOLD ENGAGE, again with each sensor frame until the robot reports the hold.
    void engageHold();
    /// Sends HOLD RELEASE, again with each sensor frame until the robot reports no hold.
    void releaseHold();

    [[nodiscard]] State state() const { return state_; }
    [[nodiscard]] std::optional<Hello> robot() const { return robot_; }
    [[nodiscard]] std::chrono::microseconds watchdogTimeout() const;
    [[nodiscard]] LinkStatistics statistics() const;
    [[nodiscard]] Transport& transport() { return *transport_; }

signals:
    void stateChanged(zmp::link::Link::State state, const QString& reason);
    /// The robot's HELLO was accepted (again, after a restart or a reconnection).
    void established(const zmp::link::Hello& robot);
    void sensorFrameReceived(const zmp::link::ReceivedSensorFrame& frame);
    /// Every valid message, sensor frames included, with its arrival time.
    void frameReceived(const zmp::link::Frame& frame, qint64 arrivalNs);
    /// A CRC-valid frame that cannot be the robot's (the plausibility window): counted in the
    /// statistics and not acted on; for the event log and the recording.
    void frameRejected(const zmp::link::Frame& frame, zmp::link::Rejection reason,
                       qint64 arrivalNs);
    void errorReported(const zmp::link::ErrorReport& error);
    /// The robot's HELLO was refused (version, counts, identity); the link does not command.
    void robotRefused(const QString& reason);
    /// Established, then lost: the watchdog fired or the transport went away.
    void linkLost(const QString& reason);
    /// Sensor frames flow again after a loss the transport did not see.
    void linkRestored();

private:
    void onOpened();
    void onTransportState(Transport::State state, const QString& reason);
    void onBytes(const QByteArray& bytes, qint64 arrivalNs);
    void handle(const Frame& frame, qint64 arrivalNs);
    void handleHello(const Hello& hello, std::uint16_t seq, bool tagged);
    /// The robot refused (robotRefused): the report, if any, tells the robot why.
    void refuse(const QString& refusal, const std::optional<ErrorReport>& report);
    std::optional<std::uint16_t> write(const EncodedFrame& frame);
    [[nodiscard]] QString keyRefusal(bool robotTagged, ErrorReport& report) const;
    void handleSensorFrame(std::uint16_t seq, const SensorFrame& frame, qint64 arrivalNs);
    void handleHeartbeat(const Heartbeat& heartbeat, qint64 arrivalNs);
    void onWatchdog();
    void sendHello();
    void sendHeartbeat();
    void setState(State state, const QString& reason);
    void lose(const QString& reason);
    void feedWatchdog(qint64 nowNs);
    void armWatchdogFor(qint64 dueNs);

    std::unique_ptr<Transport> transport_;
    LinkSettings settings_;
    Authenticator auth_; ///< before the encoder and decoder, which point into it
    Encoder encoder_;
    Decoder decoder_;
    RobotClock robotClock_;
    PlausibilityWindow window_;
    LinkStatisticsTracker tracker_;
    State state_ = State::Closed;
    std::optional<Hello> robot_;
    std::chrono::microseconds period_;
    std::optional<HoldMode> pendingHold_;
    bool everOpened_ = false;
    qint64 lastValidFrameNs_ = 0;    ///< arrival of the last valid sensor frame (or the HELLO)
    qint64 watchdogDueNs_ = 0;       ///< when the running watchdog timer is due
    qint64 graceUntilNs_ = 0;        ///< the end of the grace after a console stall
    bool watchdogGraceUsed_ = false; ///< since the last valid sensor frame
    // Children (parent `this`), so that moveToThread() takes them along.
    QTimer watchdog_{this};
    QTimer helloTimer_{this};
    QTimer heartbeatTimer_{this};
    /// Heartbeats awaiting their reply: sequence and the time sent.
    std::array<std::pair<std::uint16_t, qint64>, 4> heartbeatsSent_{};
    std::size_t nextHeartbeatSlot_ = 0;
};

} // namespace zmp::link
