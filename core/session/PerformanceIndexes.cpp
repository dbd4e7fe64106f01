#include "session/PerformanceIndexes.h"

#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace zmp::session {

std::optional<double> recordedSensorX(const SessionMetadata& metadata) {
    const auto it = metadata.values.find(metadata_key::kSensorX_m);
    if (it == metadata.values.end()) {
        return kPaperSensorX_m;
    }
    const std::string& text = it->second;
    double v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v); // C locale
    const bool whole = ec == std::errc() && end == text.data() + text.size();
    return whole && v > 0 && std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

bool isWalkingState(LoopState state) {
    return state == LoopState::Walking || state == LoopState::Stopping;
}

PerformanceAccumulator::PerformanceAccumulator(double sensorX_m)
    : sensorX_m_(sensorX_m) {
    if (!(sensorX_m > 0) || !std::isfinite(sensorX_m)) {
        throw std::invalid_argument("X_S (the force sensors' x) must be a positive length");
    }
}

std::optional<StepIndexes> PerformanceAccumulator::add(const LoopSample& sample) {
    if (!isWalkingState(sample.state)) {
        return finish();
    }
    // eq. 12 names X_ZMP - X_ZMP_ref; the sample's error_m is the same difference as the
    // controller saw it, but the two stored positions are what the paper's index is about.
    return add(sample.step, sample.xZmp_m - sample.xZmpRef_m, sample.thetaTorso_rad);
}

std::optional<StepIndexes> PerformanceAccumulator::add(int step, double zmpError_m,
                                                       double thetaTorso_rad) {
    std::optional<StepIndexes> done;
    if (open_ && step != step_) {
        done = finish();
    }
    if (!open_) {
        open_ = true;
        step_ = step;
    }
    ++count_;
    sumErrorSquared_ += zmpError_m * zmpError_m;
    sumThetaSquared_ += thetaTorso_rad * thetaTorso_rad;
    return done;
}

std::optional<StepIndexes> PerformanceAccumulator::finish() {
    if (!open_) {
        return std::nullopt;
    }
    const double n = static_cast<double>(count_);
    StepIndexes step;
    step.step = step_;
    step.samples = count_;
    step.xnRms = std::sqrt(sumErrorSquared_ / n) / sensorX_m_;                     // eq. 12
    step.nmRms_deg = std::sqrt(sumThetaSquared_ / n) * (180.0 / std::numbers::pi); // eq. 13
    finished_.push_back(step);
    open_ = false;
    count_ = 0;
    sumErrorSquared_ = 0;
    sumThetaSquared_ = 0;
    return step;
}

WalkIndexes walkIndexes(std::vector<StepIndexes> steps) {
    WalkIndexes walk;
    walk.steps = std::move(steps);
    if (walk.steps.empty()) {
        walk.xnRms = std::numeric_limits<double>::quiet_NaN();
        walk.nmRms_deg = std::numeric_limits<double>::quiet_NaN();
        return walk;
    }
    double xn = 0;
    double nm = 0;
    for (const StepIndexes& s : walk.steps) {
        xn += s.xnRms;
        nm += s.nmRms_deg;
    }
    const double k = static_cast<double>(walk.steps.size());
    walk.xnRms = xn / k;     // eq. 12: (1/k) sum over steps
    walk.nmRms_deg = nm / k; // eq. 13
    return walk;
}

WalkIndexes PerformanceAccumulator::walk() const {
    return walkIndexes(finished_);
}

WalkIndexes performanceIndexes(std::span<const LoopSample> samples, double sensorX_m) {
    PerformanceAccumulator accumulator(sensorX_m);
    for (const LoopSample& s : samples) {
        accumulator.add(s);
    }
    accumulator.finish();
    return accumulator.walk();
}

} // namespace zmp::session
