#pragma once
// A recorded walk written by hand (SessionWriter, a real file) whose swing phases are known:
// `steps` steps of 50 single-support samples each, X_ZMP alternating between
// (centre +- amplitude) X_S, X_S = 0.047 m, walked at one swing time. So, by eqs. 9-10,
// H_e = amplitude and alpha_e = centre / (2 amplitude), exactly.
#include "session/SessionMetadata.h"
#include "session/SessionWriter.h"

#include <QString>

#include <string>
#include <vector>

namespace zmp::test {

inline constexpr double kSwingSessionSensorX_m = 0.047;

inline void writeSwingSession(const QString& path, double swingTime_s, double amplitude,
                              double centre = 0.0, int steps = 2) {
    using namespace zmp::session;
    SessionMetadata m;
    m.robotId = "sim";
    m.values["parameters"] = "{\"swing-time\": " + std::to_string(swingTime_s) + "}";
    m.values[metadata_key::kSensorX_m] = "0.047";
    SessionWriter writer(path.toStdString(), m);
    std::vector<LoopSample> samples;
    for (int i = 0; i < 50 * steps; ++i) {
        LoopSample s;
        s.period = static_cast<std::uint64_t>(i);
        s.arrival_ns = 1'000'000'000 + i * 10'000'000LL;
        s.state = LoopState::Walking;
        s.step = 1 + i / 50;
        s.phase = SupportPhase::Single;
        s.xZmp_m = (centre + (i % 2 ? amplitude : -amplitude)) * kSwingSessionSensorX_m;
        samples.push_back(s);
    }
    writer.write(samples, {});
    writer.close("walked");
}

} // namespace zmp::test
