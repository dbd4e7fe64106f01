#include "RobotSimOptions.h"

#include "CliOptions.h"
#include "KeyOption.h"

#include "robot/DescriptionLoader.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace zmp::robotsim {

namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180;

struct OptionSpec {
    const char* name;
    const char* valueName; ///< "" for a flag
    const char* description;
};

// docs/simulator.md lists the same options.
constexpr OptionSpec kOptions[] = {
    {"tcp", "PORT",
     "Serve on this TCP port instead of a pseudo-terminal (0: any free port; the one taken is "
     "printed)."},
    {"bind", "ADDRESS",
     "The address the TCP port listens on (default 127.0.0.1; another address is warned "
     "about when the link is not authenticated: see --key)."},
    {"idle-client-ms", "MS",
     "TCP: a new console replaces one that has sent no valid frame for this long (default "
     "3000)."},
    {"link", "PATH", "Make a symlink of this name to the pseudo-terminal."},
    {"baud", "B", "The line's baud rate, whose byte timing real time respects (default 115200)."},
    {"mode", "MODE",
     "realtime (default) or fast: as fast as possible, in lock-step with the console."},
    {"stall-ms", "MS",
     "fast mode: silence after which pacing falls back to real time (default 250)."},
    {"period-ms", "MS", "The sensor frame period (default 10: 100 Hz)."},
    {"timestep-ms", "MS", "The physics time step (default 1)."},
    {"duration", "S", "Stop after this much simulated time."},
    {"robot", "FILE", "The robot description (default: the paper's robot)."},
    {"write-mjcf", "FILE", "Write the MJCF model (for mujoco-simulate) and exit."},
    {"seed", "N", "Seed of every random part of the run (default 1)."},
    {"priority", "N",
     "Real-time (SCHED_FIFO) priority of the simulation, 1-99, or 0 for normal scheduling "
     "(default 30: a robot's board keeps its period; refused without CAP_SYS_NICE or "
     "'ulimit -r', then normal, as standard error says)."},
    {"robot-id", "N", "The robot id the HELLO reports."},
    {"no-positions", "", "Do not report servo positions in the sensor frames."},
    {"command-timeout-ms", "MS",
     "The robot's watchdog: silence from the console that engages the hold (default 500)."},
    {"ideal", "",
     "No sensor noise, offsets, servo deadband, delay or quantisation: the physics alone."},
    {"sensor-noise", "N", "White noise on each force reading, N (default 0.03)."},
    {"vibration", "N", "Noise per rad/s of the summed joint speeds, N (default 0.02)."},
    {"offset-spread", "COUNTS",
     "Each channel's offset drift is drawn in ± this many counts (default 2)."},
    {"servo-delay-ms", "MS", "Command delay of the servos (default 2)."},
    {"deadband-deg", "DEG", "Servo deadband (default 0.1)."},
    {"resolution-deg", "DEG", "Servo target resolution (default 0.086)."},
    {"fall-pitch-deg", "DEG", "Torso pitch that counts as a fall (default 45)."},
    {"push", "SPEC",
     "A push at the torso: IMPULSE_Ns[@T] or FORCE_N:DURATION_s[@T], positive forward, at "
     "simulated time T (default 0). Repeatable."},
    {"slope", "SPEC", "The ground's slope, DEG[@T], positive rising ahead. Repeatable."},
    {"noise", "SPEC", "Extra sensor noise, SIGMA_N[@T]. Repeatable."},
    {"drop", "SPEC", "Drop the link for MS[@T] milliseconds. Repeatable."},
};

void addOptions(cli::CliParser& p) {
    for (const OptionSpec& o : kOptions) {
        const QString name = QString::fromLatin1(o.name);
        const QString description = QString::fromUtf8(o.description);
        if (*o.valueName == '\0') {
            p.addOption({name, description});
        } else {
            p.addOption({name, description, QString::fromLatin1(o.valueName)});
        }
    }
}

robot::RobotDescription description(const cli::CliParser& p) {
    if (!p.isSet(QStringLiteral("robot"))) {
        return robot::paperRobot();
    }
    const std::string file = p.value(QStringLiteral("robot")).toStdString();
    try {
        return robot::loadRobotDescription(file);
    } catch (const robot::DescriptionFileError& e) {
        throw cli::IoFailure(e.what());
    } catch (const robot::DescriptionError& e) {
        throw cli::UsageError("--robot " + file + ": " + e.what());
    }
}

void disturbances(const cli::CliParser& p, const QString& name,
                  sim::Disturbance (*parse)(std::string_view), RobotSimOptions& out) {
    for (const QString& spec : p.values(name)) {
        try {
            out.disturbances.push_back(parse(spec.toStdString()));
        } catch (const std::invalid_argument& e) {
            throw cli::UsageError(QStringLiteral("--%1 '%2': %3")
                                      .arg(name, spec, QString::fromUtf8(e.what()))
                                      .toStdString());
        }
    }
}

void models(const cli::CliParser& p, sim::SimulatedRobotConfig& c) {
    if (p.isSet(QStringLiteral("ideal"))) {
        const sim::ModelOptions model = c.model;
        c = sim::SimulatedRobotConfig::ideal();
        c.model = model;
    }
    sim::SensorConfig& s = c.sensors;
    s.noiseN = p.number(QStringLiteral("sensor-noise"), s.noiseN, 0, 100);
    s.vibrationNPerRadS = p.number(QStringLiteral("vibration"), s.vibrationNPerRadS, 0, 100);
    s.offsetSpreadCounts = p.number(QStringLiteral("offset-spread"), s.offsetSpreadCounts, 0, 1000);
    sim::ServoConfig& v = c.servo;
    v.commandDelayS =
        p.number(QStringLiteral("servo-delay-ms"), v.commandDelayS * 1e3, 0, 1000) / 1e3;
    v.deadbandRad =
        p.number(QStringLiteral("deadband-deg"), v.deadbandRad / kRadPerDeg, 0, 10) * kRadPerDeg;
    v.resolutionRad =
        p.number(QStringLiteral("resolution-deg"), v.resolutionRad / kRadPerDeg, 0, 10) *
        kRadPerDeg;
    c.fall.torsoPitchLimitRad =
        p.number(QStringLiteral("fall-pitch-deg"), c.fall.torsoPitchLimitRad / kRadPerDeg, 5, 90) *
        kRadPerDeg;
}

} // namespace

std::optional<RobotSimOptions> parseRobotSimOptions(const QStringList& arguments) {
    auto p = cli::CliParser::forProgram(
        QStringLiteral("zmp-robot-sim"),
        QStringLiteral("The simulated robot (MuJoCo) behind the wire protocol, on a "
                       "pseudo-terminal or a TCP port."));
    addOptions(p);
    p.addOption(cli::keyOption());
    // Disturbances are events of the run, each at its own time; every other option once.
    p.allowRepeated({QStringLiteral("push"), QStringLiteral("slope"), QStringLiteral("noise"),
                     QStringLiteral("drop")});
    p.addExclusive({QStringLiteral("tcp"), QStringLiteral("link")});
    if (!p.parse(arguments)) {
        return std::nullopt;
    }
    RobotSimOptions o;
    o.robot = description(p);
    o.robotFile = p.value(QStringLiteral("robot")).toStdString();
    o.writeMjcf = p.value(QStringLiteral("write-mjcf")).toStdString();

    sim::SimulatedRobotConfig& r = o.simulator.robot;
    r.model.timestepS = p.number(QStringLiteral("timestep-ms"), 1, 0.1, 10) / 1e3;
    r.seed = static_cast<std::uint64_t>(
        p.integer(QStringLiteral("seed"), 1, 0, std::numeric_limits<long long>::max()));
    models(p, r);

    sim::EndpointConfig& e = o.simulator.endpoint;
    const double periodMs = p.number(QStringLiteral("period-ms"), 10, 0.1, 1000);
    const double steps = periodMs / 1e3 / r.model.timestepS;
    if (std::fabs(steps - std::round(steps)) > 1e-6) {
        throw cli::UsageError(QStringLiteral("--period-ms: %1 ms is not a whole number of "
                                             "physics steps of %2 ms")
                                  .arg(periodMs)
                                  .arg(r.model.timestepS * 1e3)
                                  .toStdString());
    }
    e.periodUs = static_cast<std::uint32_t>(std::lround(periodMs * 1e3));
    e.robotId = static_cast<std::uint32_t>(
        p.integer(QStringLiteral("robot-id"), e.robotId, 0, 0xFFFFFFFFLL));
    e.reportServoPositions = !p.isSet(QStringLiteral("no-positions"));
    e.commandTimeoutS =
        p.number(QStringLiteral("command-timeout-ms"), e.commandTimeoutS * 1e3, 1, 60000) / 1e3;
    e.key = cli::keyFromOption(p);

    sim::ServerConfig& s = o.server;
    s.pace = p.choice(QStringLiteral("mode"), QStringLiteral("realtime"),
                      {QStringLiteral("realtime"), QStringLiteral("fast")}) == QLatin1String("fast")
                 ? sim::Pace::Fast
                 : sim::Pace::RealTime;
    s.baud = static_cast<int>(p.integer(QStringLiteral("baud"), 115200, 300, 4000000));
    s.stallTimeoutS = p.number(QStringLiteral("stall-ms"), 250, 1, 60000) / 1e3;
    s.durationS = p.number(QStringLiteral("duration"), 0, 0, 1e7);
    o.priority = static_cast<int>(p.integer(QStringLiteral("priority"), 30, 0, 99));

    o.tcp = p.isSet(QStringLiteral("tcp"));
    o.tcpPort = static_cast<int>(p.integer(QStringLiteral("tcp"), 0, 0, 65535));
    o.bindAddress = p.isSet(QStringLiteral("bind")) ? p.value(QStringLiteral("bind")).toStdString()
                                                    : o.bindAddress;
    o.idleClientS =
        p.number(QStringLiteral("idle-client-ms"), o.idleClientS * 1e3, 10, 3.6e6) / 1e3;
    if (!o.tcp && p.isSet(QStringLiteral("idle-client-ms"))) {
        throw cli::UsageError("--idle-client-ms goes with --tcp");
    }
    o.link = p.value(QStringLiteral("link")).toStdString();
    if (!o.tcp && p.isSet(QStringLiteral("bind"))) {
        throw cli::UsageError("--bind goes with --tcp");
    }

    disturbances(p, QStringLiteral("push"), &sim::parsePush, o);
    disturbances(p, QStringLiteral("slope"), &sim::parseSlope, o);
    disturbances(p, QStringLiteral("noise"), &sim::parseSensorNoise, o);
    disturbances(p, QStringLiteral("drop"), &sim::parseLinkDrop, o);
    return o;
}

} // namespace zmp::robotsim
