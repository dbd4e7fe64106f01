#pragma once
// The connection as the operator sees it (docs/reliability.md, "Connection states"): one phase
// and the reason the transport or the link gave for it, with the retries and the next
// attempt's time while it is trying. ConnectionMonitor makes it; the widgets only show it.

#include "link/OpenFault.h"

#include <QMetaType>
#include <QString>

#include <optional>

namespace zmp::link {

struct ConnectionState {
    enum class Phase {
        Disconnected, ///< not wanted: never connected, or closed by hand
        Connecting,   ///< trying to reach the robot for the first time since connecting
        Connected,    ///< the robot answered; sensor frames flow
        Lost,         ///< it was connected: the frames stopped, the device is still open
        Reconnecting, ///< it was connected: the device or server went away, trying again
        Refused,      ///< the robot answered and was refused (its HELLO: version, counts, id)
    };
    Phase phase = Phase::Disconnected;
    QString reason;                      ///< the transport's or the link's words
    OpenFault fault = OpenFault::None;   ///< why the last attempt to open failed
    int failedAttempts = 0;              ///< attempts that failed while connecting
    std::optional<qint64> nextAttemptNs; ///< monotonicNs() of the next attempt

    friend bool operator==(const ConnectionState&, const ConnectionState&) = default;
};

/// "disconnected", "connecting", "connected", "lost", "reconnecting", "refused".
const char* toString(ConnectionState::Phase phase);

} // namespace zmp::link

Q_DECLARE_METATYPE(zmp::link::ConnectionState)
