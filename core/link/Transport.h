#pragma once
// One interface for every way bytes reach the robot: serial, TCP, in-process. A transport lives
// in the loop's thread, stamps the bytes with the monotonic clock as they arrive, and keeps
// reopening after it lost its device until it is closed by hand (docs/reliability.md).

#include "link/OpenFault.h"

#include <QByteArray>
#include <QObject>
#include <QString>
#include <QTimer>

#include <chrono>
#include <cstdint>
#include <optional>
#include <span>

namespace zmp::link {

/// Where a transport stands in its attempts to open (for the connection state the operator sees).
struct RetryStatus {
    int failedAttempts = 0;                ///< since open(), the last success or the last loss
    std::optional<qint64> nextAttemptNs;   ///< monotonicNs() of the next attempt, while retrying
    OpenFault lastFault = OpenFault::None; ///< why the last attempt failed
};

class Transport : public QObject {
    Q_OBJECT
public:
    enum class State {
        Closed,       ///< not wanted: closed by hand, or never opened
        Opening,      ///< the first attempt, or an attempt in progress
        Open,         ///< bytes flow
        Reconnecting, ///< wanted but lost or not there: retrying on a timer
    };
    Q_ENUM(State)

    explicit Transport(QObject* parent = nullptr);
    ~Transport() override;

    /// Opens, and keeps retrying until open; after a loss, reopens by itself.
    void open();
    /// Closes by hand: cancels any reconnection.
    void close();

    /// Writes now (no waiting for the event loop); false when not open or the device refused.
    virtual bool write(std::span<const std::uint8_t> bytes) = 0;
    /// What this transport connects to, for people ("serial /dev/ttyUSB0 at 115200").
    [[nodiscard]] virtual QString describe() const = 0;

    [[nodiscard]] State state() const { return state_; }
    [[nodiscard]] bool isOpen() const { return state_ == State::Open; }

    /// The attempts so far and the next one's time (read it on stateChanged()).
    [[nodiscard]] RetryStatus retryStatus() const { return retryStatus_; }

    /// Delay before the first retry, doubled on each failure up to `longest`.
    void setRetryDelays(std::chrono::milliseconds first, std::chrono::milliseconds longest);

signals:
    /// Bytes as they arrived; `arrivalNs` is monotonicNs() taken before reading them.
    void bytesReceived(const QByteArray& bytes, qint64 arrivalNs);
    void opened();
    /// An open transport lost its device; reconnection follows unless closed by hand.
    void lost(const QString& reason);
    void stateChanged(zmp::link::Transport::State state, const QString& reason);

protected:
    enum class Attempt { Opened, Pending, Failed };

    /// One attempt to open. Pending: the implementation calls attemptSucceeded() or
    /// attemptFailed() later. On Failed, `error` says why.
    virtual Attempt attemptOpen(QString& error) = 0;
    /// Releases the device (after a loss or on close()); must not emit anything.
    virtual void release() = 0;
    /// Called by close() before release(), while the state is still the one before.
    virtual void closingByHand() {}

    void attemptSucceeded();
    void attemptFailed(const QString& error);
    /// The class of the failure about to be reported (attemptOpen's Failed or attemptFailed());
    /// without it a failure counts as OpenFault::Other.
    void noteFault(OpenFault fault) { pendingFault_ = fault; }
    /// The device went away while open.
    void connectionLost(const QString& reason);
    void deliver(const QByteArray& bytes, qint64 arrivalNs);

private:
    void tryNow();
    void scheduleRetry(const QString& reason);
    void setState(State state, const QString& reason);

    State state_ = State::Closed;
    QTimer retry_{this}; // a child: moves with the transport to the loop's thread
    std::chrono::milliseconds firstDelay_{100};
    std::chrono::milliseconds longestDelay_{1000};
    std::chrono::milliseconds nextDelay_{100};
    RetryStatus retryStatus_;
    OpenFault pendingFault_ = OpenFault::None;
};

} // namespace zmp::link
