#include "session/RecordingTally.h"

#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <limits>
#include <optional>

namespace zmp::session {

namespace {

std::string valueOr(const SessionMetadata& metadata, const char* key) {
    const auto it = metadata.values.find(key);
    return it == metadata.values.end() ? std::string() : it->second;
}

} // namespace

RecordingTally::RecordingTally(const SessionMetadata& metadata)
    : metadata_(metadata)
    , xsKnown_(recordedSensorX(metadata).has_value())
    , indexes_(recordedSensorX(metadata).value_or(kPaperSensorX_m))
    , parameters_(valueOr(metadata, "parameters")) {}

void RecordingTally::add(const LoopSample& sample) {
    if (!any_) {
        firstArrival_ns_ = sample.arrival_ns;
        any_ = true;
    }
    lastArrival_ns_ = sample.arrival_ns;
    indexes_.add(sample);
}

void RecordingTally::add(const ParameterSetRecord& parameters) {
    parameters_ = parameters.parameters;
}

RecordingSummary RecordingTally::summary(const std::string& ended, const std::string& gait) {
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    RecordingSummary s;
    s.startUtc = metadata_.startTimeUtc;
    s.duration_s = any_ ? static_cast<double>(lastArrival_ns_ - firstArrival_ns_) / 1e9 : 0.0;
    s.robot = metadata_.robotId;
    s.gait = gait.empty() ? valueOr(metadata_, "gait") : gait;
    const QJsonObject p =
        QJsonDocument::fromJson(QByteArray::fromStdString(parameters_)).object(); // {} if none
    const auto number = [&p](const char* key) {
        const QJsonValue v = p.value(QLatin1String(key));
        return v.isDouble() ? v.toDouble() : kNaN;
    };
    s.reference = p.value("reference").toString().toStdString();
    s.alpha = number("alpha");
    s.hMode = p.value("h-mode").toString().toStdString();
    s.h = number("h");
    s.hSlope = number("h-slope");
    s.hIntercept = number("h-intercept");
    s.controller = p.contains("controller") ? p.value("controller").toString().toStdString()
                                            : valueOr(metadata_, "controller");
    PerformanceAccumulator indexes = indexes_; // the step in progress counts as finished
    indexes.finish();
    const WalkIndexes walk = indexes.walk();
    s.steps = walk.steps.size();
    s.ended = ended.empty() ? std::string("unknown") : ended;
    s.xnRms = xsKnown_ ? walk.xnRms : kNaN;
    s.nmRms_deg = walk.nmRms_deg;
    return s;
}

} // namespace zmp::session
