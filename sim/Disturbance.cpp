#include "sim/Disturbance.h"

#include "sim/RobotEndpoint.h"
#include "sim/SimulatedRobot.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace zmp::sim {

namespace {

double number(std::string_view text, std::string_view what) {
    double v = 0;
    // from_chars takes no leading '+', which people type for "forward".
    const std::string_view digits = !text.empty() && text.front() == '+' ? text.substr(1) : text;
    const char* end = digits.data() + digits.size();
    const auto [ptr, ec] = std::from_chars(digits.data(), end, v);
    if (digits.empty() || ec != std::errc() || ptr != end || !std::isfinite(v)) {
        throw std::invalid_argument(std::string(what) + " '" + std::string(text) +
                                    "' is not a finite number");
    }
    return v;
}

/// "VALUE[:SECOND][@T]" into its parts; SECOND only where `allowSecond`.
struct Parts {
    double value = 0;
    double second = 0;
    bool hasSecond = false;
    double atS = 0;
};

Parts split(std::string_view text, std::string_view valueName, std::string_view secondName) {
    Parts p;
    std::string_view body = text;
    if (const auto at = text.find('@'); at != std::string_view::npos) {
        body = text.substr(0, at);
        p.atS = number(text.substr(at + 1), "the time after '@'");
        if (p.atS < 0) {
            throw std::invalid_argument("the time after '@' must not be negative");
        }
    }
    if (const auto colon = body.find(':'); colon != std::string_view::npos) {
        if (secondName.empty()) {
            throw std::invalid_argument("takes one value, not '" + std::string(body) + "'");
        }
        p.second = number(body.substr(colon + 1), secondName);
        p.hasSecond = true;
        body = body.substr(0, colon);
    }
    p.value = number(body, valueName);
    return p;
}

} // namespace

void Disturbance::apply(SimulatedRobot& robot, RobotEndpoint& endpoint) const {
    switch (kind) {
    case Kind::Impulse:
        robot.push(value);
        break;
    case Kind::Force:
        robot.pushFor(value, durationS);
        break;
    case Kind::Slope:
        robot.setSlope(value);
        break;
    case Kind::SensorNoise:
        robot.setExtraSensorNoise(value);
        break;
    case Kind::LinkDrop:
        endpoint.dropLink(durationS);
        break;
    }
}

Disturbance parsePush(std::string_view text) {
    const Parts p = split(text, "the push", "the duration");
    Disturbance d;
    d.atS = p.atS;
    d.value = p.value;
    if (p.hasSecond) {
        if (p.second <= 0) {
            throw std::invalid_argument("the push's duration must be positive");
        }
        d.kind = Disturbance::Kind::Force;
        d.durationS = p.second;
    } else {
        d.kind = Disturbance::Kind::Impulse;
    }
    return d;
}

Disturbance parseSlope(std::string_view text) {
    const Parts p = split(text, "the slope", {});
    if (std::fabs(p.value) >= 45) {
        throw std::invalid_argument("the slope must lie within ±45°");
    }
    return {Disturbance::Kind::Slope, p.atS, p.value * std::numbers::pi / 180, 0};
}

Disturbance parseSensorNoise(std::string_view text) {
    const Parts p = split(text, "the noise", {});
    if (p.value < 0) {
        throw std::invalid_argument("the noise must not be negative");
    }
    return {Disturbance::Kind::SensorNoise, p.atS, p.value, 0};
}

Disturbance parseLinkDrop(std::string_view text) {
    const Parts p = split(text, "the drop", {});
    if (p.value <= 0) {
        throw std::invalid_argument("the drop's length must be positive");
    }
    return {Disturbance::Kind::LinkDrop, p.atS, 0, p.value / 1e3};
}

void DisturbanceSchedule::add(const Disturbance& d) {
    const auto later =
        std::upper_bound(pending_.begin(), pending_.end(), d.atS,
                         [](double t, const Disturbance& other) { return t < other.atS; });
    pending_.insert(later, d);
}

void DisturbanceSchedule::applyDue(double nowS, SimulatedRobot& robot, RobotEndpoint& endpoint) {
    std::size_t due = 0;
    while (due < pending_.size() && pending_[due].atS <= nowS + 1e-9) {
        pending_[due].apply(robot, endpoint);
        ++due;
    }
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(due));
}

} // namespace zmp::sim
