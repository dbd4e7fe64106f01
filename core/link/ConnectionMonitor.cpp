#include "link/ConnectionMonitor.h"

namespace zmp::link {

ConnectionMonitor::ConnectionMonitor(Link& link, QObject* parent)
    : QObject(parent)
    , link_(link) {
    qRegisterMetaType<zmp::link::ConnectionState>();
    // The transport's signal reaches the link first (it connected first), so both states are
    // current when update() reads them.
    connect(&link, &Link::stateChanged, this,
            [this](Link::State, const QString& reason) { update(reason); });
    connect(&link.transport(), &Transport::stateChanged, this,
            [this](Transport::State, const QString& reason) { update(reason); });
    connect(&link, &Link::robotRefused, this, [this](const QString& reason) {
        refused_ = true;
        update(reason);
    });
    connect(&link, &Link::linkLost, this, [this](const QString& reason) { update(reason); });
    state_.reason = tr("not connected");
}

void ConnectionMonitor::update(const QString& reason) {
    using Phase = ConnectionState::Phase;
    ConnectionState next;
    next.reason = reason;
    const RetryStatus retry = link_.transport().retryStatus();
    switch (link_.state()) {
    case Link::State::Closed:
        wasConnected_ = false;
        refused_ = false;
        next.phase = Phase::Disconnected;
        break;
    case Link::State::Established:
        wasConnected_ = true;
        refused_ = false;
        next.phase = Phase::Connected;
        break;
    case Link::State::Lost:
        next.phase = Phase::Lost;
        break;
    case Link::State::Connecting:
    case Link::State::Handshaking:
        if (link_.state() == Link::State::Connecting) {
            refused_ = false; // a new connection: the robot may be another
        }
        next.phase = refused_        ? Phase::Refused
                     : wasConnected_ ? Phase::Reconnecting
                                     : Phase::Connecting;
        if (link_.transport().state() == Transport::State::Reconnecting) {
            next.fault = retry.lastFault;
            next.failedAttempts = retry.failedAttempts;
            next.nextAttemptNs = retry.nextAttemptNs;
        }
        break;
    }
    if (next.phase == Phase::Refused && !state_.reason.isEmpty() &&
        state_.phase == Phase::Refused) {
        next.reason = state_.reason; // the refusal stays the reason while the link waits
    }
    if (next == state_) {
        return;
    }
    state_ = next;
    emit changed(state_);
}

} // namespace zmp::link
