#include "ConnectionTarget.h"

#include "link/SerialTransport.h"
#include "link/TcpTransport.h"
#include "sim/SimTransport.h"

namespace zmp::app {

QString ConnectionTarget::describe() const {
    switch (kind) {
    case Kind::Serial:
        return QStringLiteral("serial %1 at %2 baud").arg(port).arg(baud);
    case Kind::Tcp:
        return QStringLiteral("tcp %1:%2").arg(host).arg(tcpPort);
    case Kind::Simulator:
        return realTime ? QStringLiteral("simulated robot (real time)")
                        : QStringLiteral("simulated robot (lock-step)");
    }
    return {};
}

ConnectionTarget tcpTarget(const QString& hostPort) {
    const int colon = hostPort.lastIndexOf(QLatin1Char(':'));
    if (colon <= 0) {
        throw TargetError("'" + hostPort.toStdString() + "' is not HOST:PORT");
    }
    bool ok = false;
    const int port = hostPort.mid(colon + 1).toInt(&ok);
    if (!ok || port < 1 || port > 65535) {
        throw TargetError("'" + hostPort.mid(colon + 1).toStdString() +
                          "' is not a port (1-65535)");
    }
    ConnectionTarget t;
    t.kind = ConnectionTarget::Kind::Tcp;
    t.host = hostPort.left(colon);
    t.tcpPort = static_cast<quint16>(port);
    return t;
}

std::unique_ptr<link::Transport> makeTransport(const ConnectionTarget& target,
                                               const robot::RobotDescription& robot,
                                               std::shared_ptr<sim::DisturbanceInbox> inbox) {
    switch (target.kind) {
    case ConnectionTarget::Kind::Serial:
        return std::make_unique<link::SerialTransport>(
            link::SerialSettings{target.port, target.baud, true});
    case ConnectionTarget::Kind::Tcp:
        return std::make_unique<link::TcpTransport>(target.host, target.tcpPort);
    case ConnectionTarget::Kind::Simulator: {
        sim::SimulatorConfig config;
        config.robot.seed = target.seed;
        config.endpoint.key = target.key;
        auto transport = std::make_unique<sim::SimTransport>(
            robot, config,
            target.realTime ? sim::SimTransport::Pacing::RealTime
                            : sim::SimTransport::Pacing::LockStep);
        transport->setDisturbances(target.disturbances);
        transport->setInbox(std::move(inbox));
        return transport;
    }
    }
    return nullptr;
}

} // namespace zmp::app
