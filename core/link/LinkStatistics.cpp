#include "link/LinkStatistics.h"

#include <cmath>

namespace zmp::link {

void LinkStatisticsTracker::frameSent(std::size_t bytes) {
    ++totals_.framesSent;
    totals_.bytesSent += bytes;
}

void LinkStatisticsTracker::sendFailed() {
    ++totals_.sendFailures;
}

void LinkStatisticsTracker::sensorFrame(std::int64_t arrivalNs, std::int64_t robotTimeUs) {
    ++totals_.sensorFrames;
    if (lastArrivalNs_ && lastRobotTimeUs_) {
        // RFC 3550, 6.4.1: D = (R_i - R_j) - (S_i - S_j), J += (|D| - J) / 16. The robot's
        // own sampling time is S, so a robot with an irregular period adds no jitter.
        const double d = static_cast<double>(arrivalNs - *lastArrivalNs_) -
                         1000.0 * static_cast<double>(robotTimeUs - *lastRobotTimeUs_);
        jitterNs_ += (std::fabs(d) - jitterNs_) / 16.0;
    }
    lastArrivalNs_ = arrivalNs;
    lastRobotTimeUs_ = robotTimeUs;
}

void LinkStatisticsTracker::roundTrip(std::int64_t ns) {
    const double s = static_cast<double>(ns) * 1e-9;
    totals_.roundTripS = s;
    totals_.smoothedRoundTripS =
        totals_.smoothedRoundTripS
            ? *totals_.smoothedRoundTripS + (s - *totals_.smoothedRoundTripS) / 8.0
            : s;
}

void LinkStatisticsTracker::linkLost() {
    ++totals_.linkLosses;
}

void LinkStatisticsTracker::consoleStalled() {
    ++totals_.consoleStalls;
}

void LinkStatisticsTracker::reconnected() {
    ++totals_.reconnections;
}

void LinkStatisticsTracker::robotRestarted() {
    lastRobotTimeUs_.reset(); // the next frame starts a new jitter pair
}

LinkStatistics LinkStatisticsTracker::snapshot(const DecoderStats& received,
                                               std::int64_t nowNs) const {
    LinkStatistics s = totals_;
    s.received = received;
    s.arrivalJitterS = jitterNs_ * 1e-9;
    if (lastArrivalNs_) {
        s.lastSensorFrameAgeS = static_cast<double>(nowNs - *lastArrivalNs_) * 1e-9;
    }
    return s;
}

} // namespace zmp::link
