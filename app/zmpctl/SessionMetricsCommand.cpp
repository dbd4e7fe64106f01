// zmpctl session metrics: the paper's performance indexes over a session's steps (eqs. 12-13).
#include "CliOptions.h"
#include "Command.h"
#include "SessionSubcommands.h"

#include "session/PerformanceIndexes.h"

#include <QJsonArray>

#include <cstdio>

namespace zmp::cli {

namespace {

// X_S for eq. 12: --sensor-x, else the session's own sensor_x_m, else the paper's robot's.
double sensorX(const CliParser& parser, const session::SessionReader& reader) {
    const QString option = QStringLiteral("sensor-x");
    if (parser.isSet(option)) {
        return parser.number(option, session::kPaperSensorX_m, 1e-4, 10);
    }
    const auto& values = reader.metadata().values;
    const auto it = values.find(session::metadata_key::kSensorX_m);
    if (it == values.end()) {
        return session::kPaperSensorX_m;
    }
    bool ok = false;
    const double v = parseNumber(QString::fromStdString(it->second), &ok);
    if (!ok || v <= 0) {
        throw UsageError(reader.path() + ": metadata sensor_x_m '" + it->second +
                         "' is not a positive length; give --sensor-x");
    }
    return v;
}

} // namespace

int runSessionMetrics(const QStringList& arguments) {
    CliParser parser(QStringLiteral("session metrics"),
                     QStringLiteral("XN_RMS and NM_RMS (eqs. 12-13) of each step and the walk."));
    QList<QCommandLineOption> options = rangeOptions();
    options.append({QStringLiteral("sensor-x"),
                    QStringLiteral("X_S, the force sensors' x (m); default: the session's "
                                   "sensor_x_m, else 0.047 (the paper's robot)."),
                    QStringLiteral("M")});
    options.append({kJsonOption, QStringLiteral("One JSON object.")});
    if (!parseSub(parser, arguments, options)) {
        return Ok;
    }
    const session::SampleRange range = rangeOf(parser);
    session::SessionReader reader = openSession(parser);
    const double xs = sensorX(parser, reader);
    session::PerformanceAccumulator accumulator(xs);
    try {
        reader.forEachSample(range,
                             [&accumulator](const session::LoopSample& s) { accumulator.add(s); });
    } catch (const session::SessionError& e) {
        throwAsExitCode(e);
    }
    accumulator.finish();
    const session::WalkIndexes walk = accumulator.walk();
    std::size_t samples = 0;
    for (const auto& step : walk.steps) {
        samples += step.samples;
    }
    if (parser.isSet(kJsonOption)) {
        QJsonArray perStep;
        for (const auto& step : walk.steps) {
            perStep.append(QJsonObject{{"step", step.step},
                                       {"samples", static_cast<double>(step.samples)},
                                       {"xn_rms", jsonNumber(step.xnRms)},
                                       {"nm_rms", jsonNumber(step.nmRms_deg)}});
        }
        printJson(QJsonObject{{"sensor_x_m", xs},
                              {"steps", static_cast<double>(walk.steps.size())},
                              {"samples", static_cast<double>(samples)},
                              {"xn_rms", jsonNumber(walk.xnRms)},
                              {"nm_rms", jsonNumber(walk.nmRms_deg)},
                              {"per_step", perStep}});
        return Ok;
    }
    std::printf("step,samples,xn_rms,nm_rms_deg\n");
    for (const auto& step : walk.steps) {
        std::printf("%d,%zu,%s,%s\n", step.step, step.samples, qPrintable(number(step.xnRms)),
                    qPrintable(number(step.nmRms_deg)));
    }
    if (!walk.steps.empty()) {
        std::printf("walk,%zu,%s,%s\n", samples, qPrintable(number(walk.xnRms)),
                    qPrintable(number(walk.nmRms_deg)));
    }
    return Ok;
}

} // namespace zmp::cli
