#pragma once
// Follows a Link and its transport and says, as one ConnectionState, where the connection
// stands and why. Lives in the link's thread; its changed() reaches other threads queued.

#include "link/ConnectionState.h"
#include "link/Link.h"

#include <QObject>

namespace zmp::link {

class ConnectionMonitor : public QObject {
    Q_OBJECT
public:
    explicit ConnectionMonitor(Link& link, QObject* parent = nullptr);

    [[nodiscard]] const ConnectionState& state() const { return state_; }

signals:
    void changed(const zmp::link::ConnectionState& state);

private:
    void update(const QString& reason);

    Link& link_;
    ConnectionState state_;
    bool wasConnected_ = false; ///< since the operator connected: a retry is a reconnection
    bool refused_ = false;      ///< the robot's HELLO was refused on this connection
};

} // namespace zmp::link
