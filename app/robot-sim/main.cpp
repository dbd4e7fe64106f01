// zmp-robot-sim: the simulated robot as a separate process, on a pseudo-terminal or a TCP port,
// so that the console connects to it exactly as to the real robot (docs/simulator.md).
#include "CliOptions.h"
#include "RobotSimOptions.h"
#include "StandardStreams.h"
#include "StopSignals.h"

#include "link/KeyFile.h"

#include "control/TextFile.h"
#include "sim/MjcfWriter.h"
#include "sim/MujocoModel.h"
#include "sim/PtyPort.h"
#include "sim/RobotCounters.h"
#include "sim/SimServer.h"
#include "sim/Simulator.h"
#include "sim/TcpPort.h"

#include "core/Version.h"

#include <QCoreApplication>

#include "system/ThreadScheduling.h"
#include <atomic>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace {

int writeMjcf(const zmp::robotsim::RobotSimOptions& o) {
    // Never onto the robot description it was made from; whole or not at all.
    zmp::control::refuseOutputOnInput(o.writeMjcf, {o.robotFile});
    zmp::control::writeTextFile(o.writeMjcf, zmp::sim::writeMjcf(o.robot, o.simulator.robot.model));
    return zmp::cli::Ok;
}

void printEvent(const zmp::sim::EndpointEvent& e) {
    const std::string_view kind = zmp::sim::name(e.kind);
    std::fprintf(stderr, "zmp-robot-sim: t=%.3f s: %.*s%s%s\n", e.timeS,
                 static_cast<int>(kind.size()), kind.data(), e.detail.empty() ? "" : ": ",
                 e.detail.c_str());
}

void printSummary(const zmp::sim::Simulator& sim, const zmp::sim::SimServer& server,
                  const zmp::sim::BytePort& port) {
    const auto& s = server.stats();
    const auto& e = sim.endpoint().stats();
    std::fprintf(
        stderr,
        "zmp-robot-sim: %.3f s simulated in %.3f s (x%.1f), %llu periods (%llu started more "
        "than a period late, at worst by %.1f ms; slowest period %.1f ms to simulate; %llu "
        "lock-step stalls), %llu sensor "
        "frames, %llu commands applied, %llu ignored; %s; to the console %llu bytes sent, "
        "%llu lost with no console there, %llu beyond the line's rate\n",
        sim.timeS(), s.wallS, s.wallS > 0 ? sim.timeS() / s.wallS : 0.0,
        static_cast<unsigned long long>(s.periods), static_cast<unsigned long long>(s.overruns),
        s.latestStartS * 1e3, s.slowestPeriodS * 1e3, static_cast<unsigned long long>(s.stalls),
        static_cast<unsigned long long>(e.sensorFrames),
        static_cast<unsigned long long>(e.commandsApplied),
        static_cast<unsigned long long>(e.commandsIgnored),
        zmp::sim::describeFromConsole(sim.endpoint().decoderStats(), sim.endpoint().authStats())
            .c_str(),
        static_cast<unsigned long long>(e.bytesSent),
        static_cast<unsigned long long>(port.bytesDropped()),
        static_cast<unsigned long long>(s.bytesOverflowed));
}

int serve(const zmp::robotsim::RobotSimOptions& o, const std::atomic<bool>& stop) {
    zmp::sim::Simulator sim(o.robot, o.simulator);
    for (const auto& d : o.disturbances) {
        sim.schedule(d);
    }
    sim.endpoint().setEventSink(&printEvent);
    std::unique_ptr<zmp::sim::BytePort> port;
    if (o.tcp) {
        auto tcp = std::make_unique<zmp::sim::TcpPort>(o.tcpPort, o.bindAddress, o.idleClientS);
        if (!tcp->loopbackOnly() && !o.simulator.endpoint.key) {
            std::fprintf(stderr,
                         "zmp-robot-sim: warning: listening on %s, beyond this machine: the link "
                         "is not authenticated (no --key), anyone who reaches this port can drive "
                         "the robot\n",
                         tcp->address().c_str());
        }
        std::printf("tcp %s\n", tcp->address().c_str());
        port = std::move(tcp);
    } else {
        auto pty = std::make_unique<zmp::sim::PtyPort>(o.server.baud, o.link);
        std::printf("pty %s\n", pty->address().c_str());
        if (!pty->link().empty()) {
            std::printf("link %s\n", pty->link().c_str());
        }
        port = std::move(pty);
    }
    std::fflush(stdout);
    if (o.simulator.endpoint.key) {
        std::fprintf(stderr,
                     "zmp-robot-sim: link authenticated (key %s): unkeyed consoles are "
                     "refused\n",
                     qPrintable(zmp::link::fingerprint(*o.simulator.endpoint.key)));
    } else {
        std::fprintf(stderr, "zmp-robot-sim: link unauthenticated (no --key)\n");
    }
    zmp::sim::SimServer server(sim, *port, o.server);
    // Above the console's loop (20): the simulated board, like a real one, keeps its period
    // whatever else the machine does. In fast mode it runs flat out: normal scheduling there.
    const auto scheduling = zmp::system::requestRealtimeScheduling(
        o.server.pace == zmp::sim::Pace::RealTime ? o.priority : 0, "the simulation");
    std::fprintf(stderr, "zmp-robot-sim: %s\n", scheduling.description.c_str());
    sim.endpoint().announce(); // the robot boots: an unprompted HELLO
    server.run(stop);
    printSummary(sim, server, *port);
    return zmp::cli::Ok;
}

int fail(const std::exception& e, const char* what, int code) {
    std::fprintf(stderr, "zmp-robot-sim: %s%s\n", what, e.what());
    return code;
}

// The program, its standard output checked by main() once it is done.
int run(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    zmp::cli::useLocaleFreeNumbers();
    QCoreApplication::setApplicationName(QStringLiteral("zmp-robot-sim"));
    QCoreApplication::setApplicationVersion(QString::fromUtf8(zmp::kVersion));
    QStringList arguments = QCoreApplication::arguments();
    arguments.removeFirst();
    if (arguments.contains(QStringLiteral("--version"))) {
        std::printf("zmp-robot-sim %s (MuJoCo %s)\n", zmp::kVersion, mj_versionString());
        return zmp::cli::Ok;
    }
    try {
        const auto options = zmp::robotsim::parseRobotSimOptions(arguments);
        if (!options) {
            return zmp::cli::Ok; // --help
        }
        if (!options->writeMjcf.empty()) {
            return writeMjcf(*options);
        }
        return serve(*options, zmp::cli::stopOnTerminationSignals());
    } catch (const zmp::cli::UsageError& e) {
        return fail(e, "", zmp::cli::BadInput);
    } catch (const zmp::cli::IoFailure& e) {
        return fail(e, "", zmp::cli::IoError);
    } catch (const zmp::control::InputError& e) {
        return fail(e, "--write-mjcf: ", zmp::cli::BadInput);
    } catch (const zmp::control::FileError& e) {
        return fail(e, "--write-mjcf: ", zmp::cli::IoError);
    } catch (const zmp::sim::PortError& e) {
        return fail(e, "", zmp::cli::IoError);
    } catch (const zmp::sim::SimError& e) {
        return fail(e, "the robot cannot be simulated: ", zmp::cli::BadInput);
    } catch (const std::exception& e) {
        return fail(e, "internal error: ", zmp::cli::Failure);
    }
}

} // namespace

int main(int argc, char** argv) {
    zmp::cli::guardStandardStreams();
    return zmp::cli::finishStandardOutput("zmp-robot-sim", run(argc, argv));
}
