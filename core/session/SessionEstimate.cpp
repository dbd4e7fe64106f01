#include "session/SessionEstimate.h"

#include "session/SessionReader.h"

#include <sstream>

namespace zmp::session {

std::optional<double> SessionEstimate::swingTime_s() const {
    return swing.swingTimes_s.size() == 1 ? std::optional<double>(swing.swingTimes_s[0])
                                          : std::nullopt;
}

std::string SessionEstimate::hProblem() const {
    return estimation::hPointProblem(estimate.hE);
}

std::string SessionEstimate::hLawExclusion() const {
    if (swing.swingTimes_s.empty()) {
        return "it records no swing time (no parameters)";
    }
    if (swing.swingTimes_s.size() > 1) {
        return "its swing time changed during the walk (" +
               std::to_string(swing.swingTimes_s.size()) +
               " values): a point needs a walk at one T_s";
    }
    if (const std::string problem = hProblem(); !problem.empty()) {
        return "H_e: " + problem;
    }
    return {};
}

std::vector<std::string> SessionEstimate::warnings() const {
    std::vector<std::string> out;
    if (swing.unmeasured > 0) {
        out.push_back(std::to_string(swing.unmeasured) +
                      " single-support samples have no X_ZMP (nothing loaded the feet) and are "
                      "left out");
    }
    if (estimate.beyondXs > 0) {
        std::ostringstream text; // the classic locale: '.' whatever the user's is
        text << estimate.beyondXs << " samples lie beyond +-X_S = " << sensorX_m
             << " m (the measured ZMP left the foot)";
        out.push_back(text.str());
    }
    return out;
}

SessionEstimate estimateRecordedWalk(SessionReader& reader, std::optional<double> sensorX_m) {
    SessionEstimate e;
    e.path = reader.path();
    e.swing = readSessionSwing(reader);
    if (sensorX_m) {
        e.sensorX_m = *sensorX_m;
    } else if (e.swing.sensorX_m) {
        e.sensorX_m = *e.swing.sensorX_m;
    } else {
        throw UnknownSensorReach("its metadata sensor_x_m is not a positive length");
    }
    if (e.swing.samples.empty()) {
        throw estimation::EstimationError(
            "no single-support samples of a walk to estimate from (did the robot walk?)");
    }
    e.estimate = estimateSession(e.swing, e.sensorX_m); // eqs. 9-10
    return e;
}

HLawPoints hLawPoints(std::span<const SessionEstimate* const> estimates) {
    HLawPoints out;
    for (std::size_t i = 0; i < estimates.size(); ++i) {
        const SessionEstimate& e = *estimates[i];
        if (e.hLawExclusion().empty()) {
            out.points.push_back({*e.swingTime_s(), e.estimate.hE});
            out.used.push_back(i);
        }
    }
    return out;
}

} // namespace zmp::session
