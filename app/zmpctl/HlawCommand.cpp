// zmpctl hlaw: the H law's line (eq. 11's shape) fitted by least squares to (T_s, H_e) points.
#include "CliOptions.h"
#include "Command.h"

#include "estimation/EstimationError.h"
#include "estimation/HLawFit.h"

#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>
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

} // namespace

int runHlaw(const QStringList& arguments) {
    CliParser parser(QStringLiteral("hlaw"),
                     QStringLiteral("The least-squares line H = slope*T_s + intercept through "
                                    "measured (T_s, H_e) points; eq. 11 is Table 1's line."));
    parser.addOption({QStringLiteral("point"),
                      QStringLiteral("A measured point T_s,H (s, dimensionless); two at least."),
                      QStringLiteral("Ts,H")});
    parser.addOption({QStringLiteral("json"), QStringLiteral("One JSON object.")});
    parser.allowRepeated({QStringLiteral("point")}); // one --point a measured walk
    if (!parser.parse(arguments)) {
        return Ok;
    }
    std::vector<estimation::HPoint> points;
    for (const QString& text : parser.values(QStringLiteral("point"))) {
        points.push_back(point(text));
    }
    if (points.size() < 2) {
        throw UsageError("give two --point T_s,H at least");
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
                      {"points", fit.points}};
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
