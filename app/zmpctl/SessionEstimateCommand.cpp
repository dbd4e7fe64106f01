// zmpctl session estimate FILE... [--json]: alpha_e and H_e (eqs. 9-10) from the single-support
// phases of recorded walks, per session and over all of them.
#include "CliOptions.h"
#include "Command.h"
#include "SessionSubcommands.h"
#include "SessionSwingInput.h"

#include "estimation/EstimationError.h"
#include "estimation/HLawFit.h"

#include <QJsonArray>

#include <cstdio>
#include <optional>

namespace zmp::cli {

namespace {

QJsonValue alphaJson(const estimation::SwingEstimate& e) {
    return e.alphaE ? QJsonValue(*e.alphaE) : QJsonValue(QJsonValue::Null);
}

QString alphaText(const estimation::SwingEstimate& e) {
    return e.alphaE ? number(*e.alphaE) : QString();
}

// RFC 4180: a file name may hold a comma or a quote.
QString quoted(const QString& text) {
    QString q = text;
    q.replace(QLatin1Char('"'), QStringLiteral("\"\""));
    return QLatin1Char('"') + q + QLatin1Char('"');
}

void warnOutOfRange(const QString& what, const std::string& why) {
    if (!why.empty()) {
        std::fprintf(stderr, "zmpctl session estimate: warning: %s: H_e: %s\n",
                     printable(what.toStdString()).c_str(), why.c_str());
    }
}

} // namespace

int runSessionEstimate(const QStringList& arguments) {
    CliParser parser(QStringLiteral("session estimate"),
                     QStringLiteral("alpha_e and H_e (eqs. 9-10) from the single-support phases "
                                    "of recorded walks: per session and over all of them."));
    parser.addPositional(QStringLiteral("FILE..."), QStringLiteral("Session files (.db)."));
    parser.addOption(sensorXOption());
    parser.addOption({kJsonOption, QStringLiteral("One JSON object.")});
    if (!parser.parse(arguments, static_cast<int>(kMaxSessionFiles) + 1)) {
        return Ok;
    }
    const QStringList files = parser.positional().mid(1);
    checkSessionFileCount(files);
    std::optional<double> xs;
    if (parser.isSet(QStringLiteral("sensor-x"))) {
        xs = parser.number(QStringLiteral("sensor-x"), 0, 1e-4, 10);
    }
    session::PooledSwingEstimate pooled;
    QJsonArray perSession;
    QStringList rows;
    for (const QString& file : files) {
        const session::SessionEstimate in = readSessionSwingInput(file, xs, "session estimate");
        pooled.add(in.swing, in.sensorX_m);
        warnOutOfRange(file, in.hProblem());
        const std::optional<double> ts = in.swingTime_s();
        perSession.append(QJsonObject{{"file", file},
                                      {"alpha_e", alphaJson(in.estimate)},
                                      {"h_e", in.estimate.hE},
                                      {"steps", in.estimate.steps},
                                      {"xs_m", in.sensorX_m},
                                      {"beyond_xs", in.estimate.beyondXs},
                                      {"swing_time_s", ts ? QJsonValue(*ts) : QJsonValue()}});
        // One arg() call: a '%' in a file name is never taken for a placeholder.
        rows << QStringLiteral("%1,%2,%3,%4,%5,%6")
                    .arg(quoted(file), alphaText(in.estimate), number(in.estimate.hE),
                         QString::number(in.estimate.steps), number(in.sensorX_m),
                         ts ? number(*ts) : QString());
    }
    estimation::SwingEstimate all{};
    try {
        all = pooled.estimate();
    } catch (const estimation::EstimationError& e) {
        throw UsageError(e.what());
    }
    if (files.size() > 1) {
        warnOutOfRange(QStringLiteral("all sessions"), estimation::hPointProblem(all.hE));
    }
    if (parser.isSet(kJsonOption)) {
        printJson(QJsonObject{{"alpha_e", alphaJson(all)},
                              {"h_e", all.hE},
                              {"steps", all.steps},
                              {"sessions", perSession}});
        return Ok;
    }
    std::printf("session,alpha_e,h_e,steps,xs_m,swing_time_s\n");
    for (const QString& row : rows) {
        std::printf("%s\n", qPrintable(printable(row)));
    }
    std::printf("all,%s,%s,%d,,\n", qPrintable(alphaText(all)), qPrintable(number(all.hE)),
                all.steps);
    return Ok;
}

} // namespace zmp::cli
