#pragma once
// Test data shared by the session suites: samples whose every field differs from every other
// field and from sample to sample, and a field-by-field comparison written out by hand (not
// through the schema's column table, which is what is under test).
#include "session/LoopSample.h"
#include "session/ParameterSetRecord.h"
#include "session/SessionEvent.h"

#include <QString>

#include <cmath>
#include <cstdint>

namespace zmp::session::testdata {

inline constexpr std::int64_t kFirstArrival_ns = 1'700'000'000'123'456'789; // > 2^53: exact?
inline constexpr std::int64_t kPeriod_ns = 10'000'000;                      // 100 Hz

/// Sample i of a walk at 100 Hz: 10 samples a step, states cycling through every code.
inline LoopSample sample(int i) {
    LoopSample s;
    const double x = i;
    s.period = 1000 + static_cast<std::uint64_t>(i);
    s.sensorSequence = 4'294'967'000u + static_cast<std::uint32_t>(i % 200);
    s.parameterVersion = static_cast<std::uint32_t>(i % 7);
    s.robotTime_s = 12.5 + 0.01 * x;
    s.gaitTime_s = 0.01 * x;
    s.arrival_ns = kFirstArrival_ns + i * kPeriod_ns;
    s.latency_s = 1e-5 * (x + 1);
    s.state = static_cast<LoopState>(i % 6);
    s.step = i / 10 - 3;
    s.phase = static_cast<SupportPhase>(i % 2);
    s.supportFoot = static_cast<Foot>((i / 10) % 2);
    s.robotStatus = static_cast<std::uint16_t>(65535 - i % 1000);
    for (int k = 0; k < kForceSensorCount; ++k) {
        s.force_N[static_cast<std::size_t>(k)] = 0.1 * k + 0.001 * x + 1.0 / 3.0;
        s.forceCounts[static_cast<std::size_t>(k)] =
            static_cast<std::uint16_t>((i * 37 + k * 8191) % 65536); // 0 .. 65535
    }
    s.servoReported = i % 3 != 0;
    s.forceLeft_N = 11.0 + 1e-3 * x;
    s.forceRight_N = 12.0 - 1e-3 * x;
    s.xZmp_m = 0.02 * std::sin(0.1 * x);
    s.xZmpRef_m = 0.021 * std::sin(0.1 * x + 0.2);
    s.xComRef_m = i % 17 == 5 ? std::nan("") : 0.015 * std::cos(0.1 * x);
    s.error_m = s.xZmp_m - s.xZmpRef_m;
    s.deltaError_m = -1e-4 * x;
    s.comError_m = 3e-3 * std::cos(0.05 * x);
    s.deltaComError_m = -2e-5 * x;
    s.correction_rad = 0.05 * std::sin(0.3 * x);
    s.torsoCorrection_rad = 0.025 * std::sin(0.3 * x);
    s.ankleCorrection_rad = 0.025 / 2.76 * std::sin(0.3 * x);
    s.thetaTorso_rad = 0.1 * std::cos(0.05 * x);
    s.thetaAnkle_rad = -0.07 * std::cos(0.05 * x);
    s.thetaLateral_rad = 0.9 * std::sin(0.02 * x);
    for (int k = 0; k < kJointCount; ++k) {
        s.jointCommand_rad[static_cast<std::size_t>(k)] = 0.2 * k - 0.6 + 1e-4 * x;
        s.jointMeasured_rad[static_cast<std::size_t>(k)] = 0.2 * k - 0.6 + 1.1e-4 * x;
    }
    return s;
}

inline SessionEvent event(int i) {
    SessionEvent e;
    e.time_ns = kFirstArrival_ns + i * 3 * kPeriod_ns + 1;
    e.period = 1000 + static_cast<std::uint64_t>(i * 3);
    e.kind = static_cast<SessionEvent::Kind>(i % 5);
    e.text = "event " + std::to_string(i) + ": \"quoted\", comma, ünïcode, α = 0.125\nnew line";
    return e;
}

/// The values in force from period 1000 + 40 i on.
inline ParameterSetRecord parameterSet(int i) {
    return {1000 + 40 * static_cast<std::uint64_t>(i), kFirstArrival_ns + i * 40 * kPeriod_ns,
            static_cast<std::uint32_t>(i / 2 + 1),
            "{\"reference\":\"proposed\",\"alpha\":0." + std::to_string(i + 1) + ",\"h\":0.45}"};
}

inline bool same(double a, double b) {
    return (std::isnan(a) && std::isnan(b)) || a == b;
}

/// Empty when equal, else the first field that differs.
inline QString difference(const LoopSample& a, const LoopSample& b) {
#define ZMP_FIELD(f)                                                                               \
    if (!same(static_cast<double>(a.f), static_cast<double>(b.f))) {                               \
        return QStringLiteral(#f ": %1 vs %2")                                                     \
            .arg(static_cast<double>(a.f), 0, 'g', 17)                                             \
            .arg(static_cast<double>(b.f), 0, 'g', 17);                                            \
    }
    if (a.period != b.period) {
        return QStringLiteral("period");
    }
    if (a.arrival_ns != b.arrival_ns) {
        return QStringLiteral("arrival_ns");
    }
    if (a.state != b.state || a.phase != b.phase || a.supportFoot != b.supportFoot) {
        return QStringLiteral("state, phase or support foot");
    }
    ZMP_FIELD(sensorSequence)
    ZMP_FIELD(parameterVersion)
    ZMP_FIELD(robotTime_s)
    ZMP_FIELD(gaitTime_s)
    ZMP_FIELD(latency_s)
    ZMP_FIELD(step)
    ZMP_FIELD(robotStatus)
    for (std::size_t k = 0; k < a.forceCounts.size(); ++k) {
        ZMP_FIELD(forceCounts[k])
    }
    ZMP_FIELD(servoReported)
    for (std::size_t k = 0; k < a.force_N.size(); ++k) {
        ZMP_FIELD(force_N[k])
    }
    ZMP_FIELD(forceLeft_N)
    ZMP_FIELD(forceRight_N)
    ZMP_FIELD(xZmp_m)
    ZMP_FIELD(xZmpRef_m)
    ZMP_FIELD(xComRef_m)
    ZMP_FIELD(error_m)
    ZMP_FIELD(deltaError_m)
    ZMP_FIELD(comError_m)
    ZMP_FIELD(deltaComError_m)
    ZMP_FIELD(correction_rad)
    ZMP_FIELD(torsoCorrection_rad)
    ZMP_FIELD(ankleCorrection_rad)
    ZMP_FIELD(thetaTorso_rad)
    ZMP_FIELD(thetaAnkle_rad)
    ZMP_FIELD(thetaLateral_rad)
    for (std::size_t k = 0; k < a.jointCommand_rad.size(); ++k) {
        ZMP_FIELD(jointCommand_rad[k])
        ZMP_FIELD(jointMeasured_rad[k])
    }
#undef ZMP_FIELD
    return {};
}

inline QString difference(const SessionEvent& a, const SessionEvent& b) {
    if (a.time_ns != b.time_ns || a.period != b.period || a.kind != b.kind) {
        return QStringLiteral("time, period or kind");
    }
    if (a.text != b.text) {
        return QStringLiteral("text: %1 vs %2")
            .arg(QString::fromStdString(a.text), QString::fromStdString(b.text));
    }
    return {};
}

} // namespace zmp::session::testdata
