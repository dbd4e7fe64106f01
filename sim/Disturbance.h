#pragma once
// Disturbances on demand (docs/simulator.md, "Disturbances"): pushes at the torso, a slope, extra
// sensor noise, a dropped link; each at a chosen simulated time, so that a run is a script.

#include <string>
#include <string_view>
#include <vector>

namespace zmp::sim {

class SimulatedRobot;
class RobotEndpoint;

struct Disturbance {
    enum class Kind {
        Impulse,     ///< value: N·s at the torso, positive forward
        Force,       ///< value: N at the torso, positive forward, for durationS
        Slope,       ///< value: rad, positive when the ground rises ahead
        SensorNoise, ///< value: N, standard deviation added to every force reading
        LinkDrop,    ///< every byte either way lost for durationS
    };
    Kind kind = Kind::Impulse;
    double atS = 0; ///< simulated time at which it begins
    double value = 0;
    double durationS = 0;

    /// The robot's side of it (the link drop is the endpoint's).
    void apply(SimulatedRobot& robot, RobotEndpoint& endpoint) const;
};

/// The command line's forms (zmp-robot-sim, docs/simulator.md), `@T` giving the start in
/// simulated seconds (default 0):
///   push:  "IMPULSE_Ns[@T]" or "FORCE_N:DURATION_s[@T]"   (negative: backwards)
///   slope: "DEG[@T]"   noise: "SIGMA_N[@T]"   drop: "MS[@T]"
/// Each throws std::invalid_argument naming what is wrong.
Disturbance parsePush(std::string_view text);
Disturbance parseSlope(std::string_view text);
Disturbance parseSensorNoise(std::string_view text);
Disturbance parseLinkDrop(std::string_view text);

/// Disturbances waiting for their time.
class DisturbanceSchedule {
public:
    void add(const Disturbance& d);
    /// Applies, in time order, those whose time has come by `nowS`, and forgets them.
    void applyDue(double nowS, SimulatedRobot& robot, RobotEndpoint& endpoint);
    bool empty() const { return pending_.empty(); }
    std::size_t size() const { return pending_.size(); }

private:
    std::vector<Disturbance> pending_; ///< sorted by atS
};

} // namespace zmp::sim
