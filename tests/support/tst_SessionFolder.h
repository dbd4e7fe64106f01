#pragma once
// Folders of real session files for the browser's and the export's tests and benchmarks: each
// written with SessionWriter and closed, so that its summary (what the browser lists) is the one
// a recording writes. What a session holds is chosen here, so that the tests know what the
// listing must say without reading it through the code under test.
#include "session/SessionMetadata.h"
#include "session/SessionWriter.h"

#include <QString>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace zmp::test {

/// What one session of a folder holds.
struct SessionSpec {
    int steps = 1; ///< steps walked, each kSamplesPerStep samples
    std::string reference = "proposed";
    double alpha = 0.3;
    double h = 0.45;
    std::string controller = "pd";
    double amplitude_m = 0.001; ///< the ZMP error's amplitude
    std::string ended = "walked";
    std::string startUtc; ///< empty: now
    int samplesPerStep = 50;
    /// Extra standing samples before the walk (a long session: hours of them).
    std::int64_t standingSamples = 0;
};

inline constexpr std::int64_t kSessionPeriod_ns = 10'000'000; // 100 Hz
inline constexpr std::int64_t kSessionFirst_ns = 5'000'000'000;

inline std::string parametersJson(const SessionSpec& s) {
    return "{\"reference\":\"" + s.reference + "\",\"alpha\":" + std::to_string(s.alpha) +
           ",\"h-mode\":\"constant\",\"h\":" + std::to_string(s.h) + ",\"controller\":\"" +
           s.controller + "\"}";
}

/// Writes `spec` as a closed session at `path` (which must not exist).
inline void writeSession(const QString& path, const SessionSpec& spec) {
    session::SessionMetadata m;
    m.robotId = "sim";
    m.startTimeUtc = spec.startUtc;
    m.values[session::metadata_key::kSensorX_m] = "0.06";
    m.values["parameters"] = parametersJson(spec);
    m.values["gait"] = "designed";
    session::SessionWriter writer(path.toStdString(), m);
    std::vector<session::LoopSample> batch;
    std::int64_t i = 0;
    const auto add = [&](session::LoopSample s) {
        s.period = static_cast<std::uint64_t>(i);
        s.arrival_ns = kSessionFirst_ns + i * kSessionPeriod_ns;
        s.robotTime_s = 1.0 + static_cast<double>(i) * 0.01;
        batch.push_back(s);
        ++i;
        if (batch.size() == 20000) {
            writer.write(batch, {});
            batch.clear();
        }
    };
    for (std::int64_t k = 0; k < spec.standingSamples; ++k) {
        session::LoopSample s;
        s.state = session::LoopState::Standing;
        s.xZmp_m = 0.0005 * std::sin(0.01 * static_cast<double>(k));
        add(s);
    }
    for (int step = 1; step <= spec.steps; ++step) {
        for (int k = 0; k < spec.samplesPerStep; ++k) {
            session::LoopSample s;
            s.state = session::LoopState::Walking;
            s.step = step;
            s.phase = session::SupportPhase::Single;
            s.xZmpRef_m = 0.01 * std::sin(0.1 * k);
            s.xZmp_m = s.xZmpRef_m + spec.amplitude_m * std::sin(0.3 * k + step);
            s.error_m = s.xZmp_m - s.xZmpRef_m;
            s.thetaTorso_rad = 0.01 * std::sin(0.2 * k);
            add(s);
        }
    }
    writer.write(batch, {});
    writer.close(spec.ended);
}

} // namespace zmp::test
