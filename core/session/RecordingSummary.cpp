#include "session/RecordingSummary.h"

#include "session/SessionError.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QString>

#include <cmath>
#include <limits>

namespace zmp::session {

namespace {

QJsonValue number(double v) {
    return std::isfinite(v) ? QJsonValue(v) : QJsonValue(QJsonValue::Null);
}

double numberOf(const QJsonObject& o, const char* key) {
    const QJsonValue v = o.value(QLatin1String(key));
    return v.isDouble() ? v.toDouble() : std::numeric_limits<double>::quiet_NaN();
}

std::string textOf(const QJsonObject& o, const char* key) {
    return o.value(QLatin1String(key)).toString().toStdString();
}

} // namespace

std::string RecordingSummary::toJson() const {
    const QJsonObject o{
        {"start_utc", QString::fromStdString(startUtc)},
        {"duration_s", number(duration_s)},
        {"robot", QString::fromStdString(robot)},
        {"gait", QString::fromStdString(gait)},
        {"reference", QString::fromStdString(reference)},
        {"alpha", number(alpha)},
        {"h_mode", QString::fromStdString(hMode)},
        {"h", number(h)},
        {"h_slope", number(hSlope)},
        {"h_intercept", number(hIntercept)},
        {"controller", QString::fromStdString(controller)},
        {"steps", static_cast<double>(steps)},
        {"ended", QString::fromStdString(ended)},
        {"xn_rms", number(xnRms)},
        {"nm_rms", number(nmRms_deg)},
    };
    return QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString();
}

RecordingSummary RecordingSummary::fromJson(const std::string& json, const std::string& path) {
    QJsonParseError error{};
    const QJsonDocument document = QJsonDocument::fromJson(QByteArray::fromStdString(json), &error);
    if (error.error != QJsonParseError::NoError || !document.isObject()) {
        throw SessionError(SessionError::Kind::InvalidValue,
                           path + ": metadata summary is not a JSON object");
    }
    const QJsonObject o = document.object();
    RecordingSummary s;
    s.startUtc = textOf(o, "start_utc");
    s.duration_s = numberOf(o, "duration_s");
    s.robot = textOf(o, "robot");
    s.gait = textOf(o, "gait");
    s.reference = textOf(o, "reference");
    s.alpha = numberOf(o, "alpha");
    s.hMode = textOf(o, "h_mode");
    s.h = numberOf(o, "h");
    s.hSlope = numberOf(o, "h_slope");
    s.hIntercept = numberOf(o, "h_intercept");
    s.controller = textOf(o, "controller");
    const double steps = numberOf(o, "steps");
    if (!(steps >= 0 && steps <= 1e15)) {
        throw SessionError(SessionError::Kind::InvalidValue,
                           path + ": metadata summary: steps is not a count");
    }
    s.steps = static_cast<std::uint64_t>(steps);
    s.ended = textOf(o, "ended");
    s.xnRms = numberOf(o, "xn_rms");
    s.nmRms_deg = numberOf(o, "nm_rms");
    return s;
}

} // namespace zmp::session
