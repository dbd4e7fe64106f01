#include "link/LinkStatisticsJson.h"

#include <QJsonValue>
#include <QString>

#include <optional>

namespace zmp::link {

namespace {

QJsonValue seconds(const std::optional<double>& s) {
    return s ? QJsonValue(*s) : QJsonValue(QJsonValue::Null);
}

template <class Reason> QString keyOf(Reason reason) {
    const std::string_view k = key(reason);
    return QString::fromLatin1(k.data(), static_cast<qsizetype>(k.size()));
}

} // namespace

QJsonObject toJson(const LinkStatistics& s) {
    const DecoderStats& r = s.received;
    QJsonObject json{
        {"frames_in", qint64(r.frames)},
        {"frames_out", qint64(s.framesSent)},
        {"bytes_in", qint64(r.bytes)},
        {"bytes_out", qint64(s.bytesSent)},
        {"sensor_frames", qint64(s.sensorFrames)},
        // Rejected, one key per reason: corrupted on the way ...
        {"crc_errors", qint64(r.crcFailures)},
        {"framing_errors", qint64(r.framingErrors)},
        {"malformed", qint64(r.malformed)},
        {"unknown_types", qint64(r.unknownTypes)},
        // ... and CRC-valid but not the robot's (the plausibility window).
        {keyOf(Rejection::OutOfSequence), qint64(s.implausible.outOfSequence)},
        {keyOf(Rejection::OutOfWindow), qint64(s.implausible.outOfWindow)},
        {"reanchors", qint64(s.implausible.reanchors)},
        // What went missing or had to be recovered.
        {"seq_gaps", qint64(r.seqGaps)},
        {"seq_rewinds", qint64(r.seqRewinds)},
        {"resyncs", qint64(r.resyncs)},
        {"bytes_discarded", qint64(r.bytesDiscarded)},
        {"send_failures", qint64(s.sendFailures)},
        {"losses", qint64(s.linkLosses)},
        {"reconnections", qint64(s.reconnections)},
        {"console_stalls", qint64(s.consoleStalls)},
        {"round_trip_s", seconds(s.roundTripS)},
        {"smoothed_round_trip_s", seconds(s.smoothedRoundTripS)},
        {"arrival_jitter_s", s.arrivalJitterS},
        {"last_sensor_frame_age_s", seconds(s.lastSensorFrameAgeS)},
        // Keyed (every frame tagged and checked) or the bench's "not authenticated" link.
        {"authenticated", s.authenticated},
    };
    // ... and CRC-valid but not authentic: one key per reason.
    for (const AuthRejection reason : kAuthRejections) {
        json.insert(keyOf(reason), qint64(s.unauthentic.count(reason)));
    }
    return json;
}

} // namespace zmp::link
