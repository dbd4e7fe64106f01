// zmpctl hlaw: the H law's line (eq. 11's shape) fitted by least squares to (T_s, H_e) points.
#include "CliOptions.h"
#include "Command.h"
#include "SessionSwingInput.h"

#include "estimation/EstimationError.h"
#include "estimation/HLawFit.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>
#include <optional>
#include <vector>

namespace zmp::cli {
namespace {

estimation::HPoint point(const QString& text) {
    const QStringList parts = text.split(QLatin1Char(','));
    bool okT = false;
    bool okH = false;
    if (parts.size() == 2) {
        const estimation::HPoint p{parseNumber(parts.at(0), &okT), parseNumber(parts.at(1), &okH)};
        if (okT && okH) {
            return p;
        }
    }
    throw UsageError(QStringLiteral("--point '%1': expected T_s,H (two finite numbers, swing "
                                    "time in s and H, separated by a comma)")
                         .arg(text)
                         .toStdString());
}

// A recorded walk as a point (T_s, H_e), or why it is none (said on standard error, and in the
// JSON's "excluded"): a walk of several swing times, none recorded, or an H_e outside [0, 1].
std::optional<estimation::HPoint> sessionPoint(const QString& file, QJsonArray& used,
                                               QJsonArray& excluded) {
    const session::SessionEstimate in = readSessionSwingInput(file, std::nullopt, "hlaw");
    const QString why = QString::fromStdString(in.hLawExclusion());
    if (!why.isEmpty()) {
        std::fprintf(stderr, "zmpctl hlaw: warning: %s is left out: %s\n",
                     qPrintable(printable(file, kQuotedInputChars)), qPrintable(why));
        excluded.append(QJsonObject{{"file", file}, {"h_e", in.estimate.hE}, {"why", why}});
        return std::nullopt;
    }
    const estimation::HPoint p{*in.swingTime_s(), in.estimate.hE};
    used.append(QJsonObject{{"file", file}, {"swing_time_s", p.swingTime}, {"h_e", p.h}});
    return p;
}

} // namespace

int runHlaw(const QStringList& arguments) {
    CliParser parser(QStringLiteral("hlaw"),
                     QStringLiteral("The least-squares line H = slope*T_s + intercept through "
                                    "measured (T_s, H_e) points, given or from recorded walks; "
                                    "eq. 11 is Table 1's line."));
    parser.addOption({QStringLiteral("point"),
                      QStringLiteral("A measured point T_s,H (s, dimensionless); two at least."),
                      QStringLiteral("Ts,H")});
    parser.addOption({QStringLiteral("session"),
                      QStringLiteral("A recorded walk (.db) as a point: its swing time and H_e "
                                     "(eq. 10); more files may follow. A walk whose H_e is "
                                     "outside [0, 1] is left out, saying why."),
                      QStringLiteral("FILE")});
    parser.addPositional(QStringLiteral("[FILE...]"),
                         QStringLiteral("More session files, after --session."));
    parser.addOption({QStringLiteral("json"), QStringLiteral("One JSON object.")});
    parser.allowRepeated({QStringLiteral("point"), QStringLiteral("session")});
    if (!parser.parse(arguments, static_cast<int>(kMaxSessionFiles))) {
        return Ok;
    }
    std::vector<estimation::HPoint> points;
    for (const QString& text : parser.values(QStringLiteral("point"))) {
        points.push_back(point(text));
    }
    const QStringList files = parser.values(QStringLiteral("session")) + parser.positional().mid(1);
    if (!files.isEmpty() && !parser.isSet(QStringLiteral("session"))) {
        throw UsageError(QStringLiteral("unexpected argument '%1' (session files follow --session)")
                             .arg(printable(files.first(), kQuotedInputChars))
                             .toStdString());
    }
    QJsonArray used;
    QJsonArray excluded;
    if (!files.isEmpty()) {
        checkSessionFileCount(files);
        for (const QString& file : files) {
            if (const auto p = sessionPoint(file, used, excluded)) {
                points.push_back(*p);
            }
        }
    }
    if (points.size() < 2) {
        throw UsageError(excluded.isEmpty()
                             ? "give two points at least (--point T_s,H or --session FILE)"
                             : "fewer than two points are left to fit (see the warnings)");
    }
    estimation::HLawFit fit{};
    try {
        fit = estimation::fitHLaw(points);
    } catch (const estimation::EstimationError& e) {
        throw UsageError(e.what());
    }
    const std::optional<double> zero = fit.law.zeroSwingTime();
    if (parser.isSet(QStringLiteral("json"))) {
        QJsonObject o{{"slope_per_s", fit.law.slope},
                      {"intercept", fit.law.intercept},
                      {"residual_rms", fit.residualRms},
                      {"points", fit.points},
                      {"sessions", used},
                      {"excluded", excluded}};
        o.insert(QStringLiteral("zero_swing_time_s"), zero ? QJsonValue(*zero) : QJsonValue());
        std::printf("%s\n", QJsonDocument(o).toJson(QJsonDocument::Compact).constData());
        return Ok;
    }
    std::printf("slope_per_s,intercept,zero_swing_time_s,residual_rms,points\n");
    std::printf("%.10g,%.10g,", fit.law.slope, fit.law.intercept);
    if (zero) {
        std::printf("%.10g", *zero);
    }
    std::printf(",%.10g,%d\n", fit.residualRms, fit.points);
    return Ok;
}

} // namespace zmp::cli
