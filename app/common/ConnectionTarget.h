#pragma once

#include "link/Authenticator.h"
#include "link/Transport.h"
#include "robot/RobotDescription.h"
#include "sim/Disturbance.h"
#include "sim/DisturbanceInbox.h"
#include "sim/SimConfig.h"

#include <QString>

#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

namespace zmp::app {

/// Where the console (GUI or zmpctl) finds the robot: a serial port, a TCP bridge (ser2net-style
/// Wi-Fi serial), or the built-in simulated robot.
struct ConnectionTarget {
    enum class Kind { Serial, Tcp, Simulator };
    Kind kind = Kind::Simulator;
    QString port;           ///< Serial: name or path (pseudo-terminals by path)
    qint32 baud = 115200;   ///< Serial
    QString host;           ///< Tcp
    quint16 tcpPort = 0;    ///< Tcp
    bool realTime = true;   ///< Simulator: paced like the robot; false: lock-step, fast
    std::uint64_t seed = 1; ///< Simulator: the same seed, the same run
    std::vector<sim::Disturbance> disturbances; ///< Simulator: scripted pushes, slopes, ...
    /// --key: the link's key, the console's and (Simulator) the simulated robot's too. None:
    /// the link is not authenticated.
    std::optional<link::LinkKey> key;
    /// The file `key` was read from (the console shows and remembers it); empty: none.
    QString keyFile;

    QString describe() const;
};

/// A bad "HOST:PORT" or similar; the message says what is wrong.
class TargetError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

/// Parses "HOST:PORT" (port 1-65535).
ConnectionTarget tcpTarget(const QString& hostPort);

/// Makes the target's transport (call it on the loop's thread: the transport lives there). The
/// simulated robot takes run-time disturbances from `inbox` when one is given.
std::unique_ptr<link::Transport> makeTransport(const ConnectionTarget& target,
                                               const robot::RobotDescription& robot,
                                               std::shared_ptr<sim::DisturbanceInbox> inbox = {});

} // namespace zmp::app
