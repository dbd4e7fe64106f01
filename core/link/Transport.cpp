#include "link/Transport.h"

#include "link/MonotonicClock.h"

#include <algorithm>
#include <utility>

namespace zmp::link {

Transport::Transport(QObject* parent)
    : QObject(parent) {
    retry_.setSingleShot(true);
    connect(&retry_, &QTimer::timeout, this, &Transport::tryNow);
}

Transport::~Transport() = default;

void Transport::open() {
    if (state_ == State::Open || state_ == State::Opening) {
        return;
    }
    nextDelay_ = firstDelay_;
    retryStatus_ = {};
    setState(State::Opening, tr("opening %1").arg(describe()));
    tryNow();
}

void Transport::close() {
    retry_.stop();
    const bool wasClosed = state_ == State::Closed;
    closingByHand();
    release();
    retryStatus_ = {};
    if (!wasClosed) {
        setState(State::Closed, tr("closed by hand"));
    }
}

void Transport::setRetryDelays(std::chrono::milliseconds first, std::chrono::milliseconds longest) {
    firstDelay_ = first;
    longestDelay_ = std::max(first, longest);
    nextDelay_ = firstDelay_;
}

void Transport::tryNow() {
    if (state_ == State::Closed) {
        return;
    }
    retryStatus_.nextAttemptNs.reset(); // this is that attempt
    QString error;
    switch (attemptOpen(error)) {
    case Attempt::Opened:
        attemptSucceeded();
        break;
    case Attempt::Pending:
        setState(State::Opening, tr("connecting to %1").arg(describe()));
        break;
    case Attempt::Failed:
        attemptFailed(error);
        break;
    }
}

void Transport::attemptSucceeded() {
    if (state_ == State::Closed) {
        release();
        return;
    }
    nextDelay_ = firstDelay_;
    retryStatus_ = {};
    setState(State::Open, tr("open: %1").arg(describe()));
    emit opened();
}

void Transport::attemptFailed(const QString& error) {
    release();
    ++retryStatus_.failedAttempts;
    retryStatus_.lastFault =
        pendingFault_ == OpenFault::None ? OpenFault::Other : std::exchange(pendingFault_, {});
    if (state_ != State::Closed) {
        scheduleRetry(error);
    }
}

void Transport::connectionLost(const QString& reason) {
    if (state_ != State::Open) {
        return;
    }
    release();
    nextDelay_ = firstDelay_;
    retryStatus_ = {};
    scheduleRetry(reason);
    emit lost(reason);
}

void Transport::scheduleRetry(const QString& reason) {
    // A timer, never a loop: a device that keeps failing costs one attempt per delay.
    retry_.start(nextDelay_);
    retryStatus_.nextAttemptNs =
        monotonicNs() + std::chrono::duration_cast<std::chrono::nanoseconds>(nextDelay_).count();
    nextDelay_ = std::min(nextDelay_ * 2, longestDelay_);
    setState(State::Reconnecting, reason);
}

void Transport::deliver(const QByteArray& bytes, qint64 arrivalNs) {
    emit bytesReceived(bytes, arrivalNs);
}

void Transport::setState(State state, const QString& reason) {
    if (state == state_ && state != State::Reconnecting) {
        return;
    }
    state_ = state;
    emit stateChanged(state, reason);
}

} // namespace zmp::link
