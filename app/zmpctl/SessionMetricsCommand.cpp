// zmpctl session metrics: the paper's performance indexes over a session's steps (eqs. 12-13).
#include "CliOptions.h"
#include "Command.h"
#include "SessionSubcommands.h"

#include "session/PerformanceIndexes.h"

#include <QJsonArray>

#include <cstdio>

namespace zmp::cli {

int runSessionMetrics(const QStringList& arguments) {
    CliParser parser(QStringLiteral("session metrics"),
                     QStringLiteral("XN_RMS and NM_RMS (eqs. 12-13) of each step and the walk."));
    QList<QCommandLineOption> options = rangeOptions();
    options.append(sensorXOption());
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
