#include "session/SessionSwing.h"

#include "session/PerformanceIndexes.h"
#include "session/SessionReader.h"

#include <QByteArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>

namespace zmp::session {

namespace {

// T_s in a parameter set's JSON (loop::param::kSwingTime's name); none when it has none.
std::optional<double> swingTimeIn(const std::string& parametersJson) {
    const QJsonObject p =
        QJsonDocument::fromJson(QByteArray::fromStdString(parametersJson)).object();
    const QJsonValue v = p.value(QLatin1String("swing-time"));
    return v.isDouble() && std::isfinite(v.toDouble()) ? std::optional<double>(v.toDouble())
                                                       : std::nullopt;
}

} // namespace

SessionSwing readSessionSwing(SessionReader& reader) {
    SessionSwing swing;
    swing.sensorX_m = recordedSensorX(reader.metadata());
    // The values in force from a period on (schema 2); a schema 1 file has only the set it
    // started with, in its metadata.
    std::vector<ParameterSetRecord> sets = reader.parameterSets();
    std::stable_sort(sets.begin(), sets.end(),
                     [](const auto& a, const auto& b) { return a.period < b.period; });
    std::optional<double> initial;
    if (const auto it = reader.metadata().values.find("parameters");
        it != reader.metadata().values.end()) {
        initial = swingTimeIn(it->second);
    }
    std::size_t next = 0;
    std::optional<double> inForce = initial;
    reader.forEachSample(SampleRange::all(), [&](const LoopSample& s) {
        while (next < sets.size() && sets[next].period <= s.period) {
            if (const auto t = swingTimeIn(sets[next].parameters)) {
                inForce = t;
            }
            ++next;
        }
        // Single support is the gait's swing phase: only a walking gait has one. The state is
        // not asked: the sample that closes a walk's last step is recorded as standing.
        if (s.phase != SupportPhase::Single) {
            return;
        }
        if (!std::isfinite(s.xZmp_m)) {
            ++swing.unmeasured;
            return;
        }
        swing.samples.push_back({s.step, s.xZmp_m});
        if (inForce && std::find(swing.swingTimes_s.begin(), swing.swingTimes_s.end(), *inForce) ==
                           swing.swingTimes_s.end()) {
            swing.swingTimes_s.push_back(*inForce);
        }
    });
    return swing;
}

estimation::SwingEstimate estimateSession(const SessionSwing& swing, double sensorX_m) {
    return estimation::estimateSwing(swing.samples, sensorX_m);
}

void PooledSwingEstimate::add(const SessionSwing& swing, double sensorX_m) {
    // Step numbers of different sessions must not merge: each session's are moved into a range
    // of their own (a session has far fewer than 2^32 steps).
    constexpr long long kStepsApart = 1LL << 32;
    const long long offset = sessions_++ * kStepsApart;
    normalised_.reserve(normalised_.size() + swing.samples.size());
    for (const estimation::SwingSample& s : swing.samples) {
        normalised_.push_back({offset + s.step, s.xZmp / sensorX_m});
    }
}

estimation::SwingEstimate PooledSwingEstimate::estimate() const {
    return estimation::estimateSwing(normalised_, 1.0); // already normalised by each X_S
}

} // namespace zmp::session
