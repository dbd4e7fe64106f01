// zmpctl walk's options that say where the robot is and which parameters to walk with.
#include "WalkOptions.h"

#include "Command.h"
#include "DefaultSvr.h"
#include "KeyOption.h"

#include "control/Errors.h"
#include "control/SvrController.h"

#include "loop/BalanceParameters.h"
#include "robot/DescriptionLoader.h"

#include <filesystem>
#include <optional>
#include <stdexcept>

namespace zmp::cli {

namespace {

QString optionName(const loop::ParameterSpec& spec) {
    return spec.name == "h" ? kConstantHOption : QString::fromStdString(spec.name);
}

} // namespace

void addParameterOptions(CliParser& parser, const loop::ParameterModel& model) {
    for (const auto& spec : model.specs()) {
        QString help = QString::fromStdString(spec.description);
        if (spec.isChoice()) {
            QStringList names;
            for (const auto& c : spec.choices)
                names << QString::fromStdString(c);
            help += QStringLiteral(" One of %1 (default %2).")
                        .arg(names.join(QStringLiteral(", ")),
                             names.at(static_cast<int>(spec.defaultValue)));
        } else {
            help += QStringLiteral(" [%1, %2] %3 (default %4).")
                        .arg(spec.min)
                        .arg(spec.max)
                        .arg(QString::fromStdString(spec.unit))
                        .arg(spec.defaultValue);
        }
        parser.addOption({optionName(spec), help, QStringLiteral("value")});
    }
}

namespace {

// An H the operator typed is never dropped for the mode they also typed: --h with --h-mode law,
// or the law's slope or intercept with --h-mode constant, is a contradiction, not a choice.
void refuseHModeContradictions(const CliParser& parser) {
    const QString mode = QString::fromLatin1(loop::param::kHMode);
    if (!parser.isSet(mode)) {
        return;
    }
    const QString chosen = parser.value(mode);
    if (chosen == QLatin1String("law") && parser.isSet(kConstantHOption)) {
        throw UsageError("--h sets a constant H and --h-mode law asks for the H law: give one");
    }
    for (const char* lawOption : {loop::param::kHSlope, loop::param::kHIntercept}) {
        if (chosen == QLatin1String("constant") && parser.isSet(QString::fromLatin1(lawOption))) {
            throw UsageError(std::string("--") + lawOption +
                             " sets the H law and --h-mode constant does not use it: give one");
        }
    }
}

} // namespace

loop::ParameterSet parametersFrom(const CliParser& parser,
                                  std::shared_ptr<const loop::ParameterModel> model) {
    refuseHModeContradictions(parser);
    auto set = loop::ParameterSet::defaults(model);
    try {
        for (const auto& spec : model->specs()) {
            const QString name = optionName(spec);
            if (!parser.isSet(name))
                continue;
            if (spec.isChoice()) {
                set = set.withChoice(spec.name, parser.value(name).toStdString());
            } else {
                set = set.with(spec.name, parser.number(name, spec.defaultValue, -1e300, 1e300));
            }
        }
        if (parser.isSet(kConstantHOption)) {
            set = set.withChoice(loop::param::kHMode, "constant");
        }
    } catch (const loop::ParameterError& e) {
        throw UsageError(std::string("--") + e.what());
    }
    return set;
}

app::ConnectionTarget targetFrom(const CliParser& parser) {
    const int given =
        int(parser.isSet("port")) + int(parser.isSet("tcp")) + int(parser.isSet("simulate"));
    if (given != 1) {
        throw UsageError(
            "say where the robot is: exactly one of --port DEV, --tcp HOST:PORT, --simulate");
    }
    refuseBaudWithoutPort(parser);
    app::ConnectionTarget t;
    if (parser.isSet("port")) {
        t.kind = app::ConnectionTarget::Kind::Serial;
        t.port = parser.value("port");
        t.baud = static_cast<qint32>(parser.integer("baud", 115200, 50, 4000000));
    } else if (parser.isSet("tcp")) {
        try {
            t = app::tcpTarget(parser.value("tcp"));
        } catch (const app::TargetError& e) {
            throw UsageError(std::string("--tcp: ") + e.what());
        }
    } else {
        t.kind = app::ConnectionTarget::Kind::Simulator;
        t.realTime = parser.isSet("realtime");
        t.seed = static_cast<std::uint64_t>(parser.integer("seed", 1, 0, 1LL << 53));
        try {
            for (const QString& p : parser.values("push"))
                t.disturbances.push_back(sim::parsePush(p.toStdString()));
            for (const QString& p : parser.values("slope"))
                t.disturbances.push_back(sim::parseSlope(p.toStdString()));
            for (const QString& p : parser.values("noise"))
                t.disturbances.push_back(sim::parseSensorNoise(p.toStdString()));
            for (const QString& p : parser.values("drop-link"))
                t.disturbances.push_back(sim::parseLinkDrop(p.toStdString()));
        } catch (const std::invalid_argument& e) {
            throw UsageError(e.what());
        }
    }
    const bool disturbed = parser.isSet("push") || parser.isSet("slope") || parser.isSet("noise") ||
                           parser.isSet("drop-link");
    if (disturbed && t.kind != app::ConnectionTarget::Kind::Simulator) {
        throw UsageError("--push, --slope, --noise and --drop-link need --simulate");
    }
    t.key = keyFromOption(parser); // the simulated robot, too, is keyed with it
    return t;
}

robot::RobotDescription robotFrom(const CliParser& parser) {
    try {
        return parser.isSet("robot")
                   ? robot::loadRobotDescription(parser.value("robot").toStdString())
                   : robot::paperRobot();
    } catch (const robot::DescriptionFileError& e) {
        throw IoFailure(e.what());
    } catch (const std::exception& e) {
        throw UsageError(std::string("--robot: ") + e.what());
    }
}

std::shared_ptr<control::SvrController> svrFrom(const CliParser& parser) {
    std::optional<std::filesystem::path> modelPath;
    if (parser.isSet("model")) {
        modelPath = parser.value("model").toStdString();
    } else {
        modelPath = app::defaultSvrModelPath();
    }
    if (!modelPath) {
        throw UsageError("the SVR needs --model FILE: the default model is not installed "
                         "(share/zmp-console/control/default-svr.model; `zmpctl svr train "
                         "--from-session` trains one from PD walks)");
    }
    try {
        return app::loadSvrController(*modelPath, parser.isSet("scaling")
                                                      ? std::optional<std::filesystem::path>(
                                                            parser.value("scaling").toStdString())
                                                      : std::nullopt);
    } catch (const control::FileError& e) {
        throw IoFailure(e.what());
    } catch (const std::exception& e) {
        throw UsageError(std::string("--model: ") + e.what());
    }
}

} // namespace zmp::cli
