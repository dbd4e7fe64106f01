#pragma once
// The centre of pressure from the 8 force sensors (section V): per foot the force-weighted mean
// of its sensors' positions; over both feet in double support; which foot is loaded; the CoP in
// the support foot's frame; and a defined result, flagged, when there is too little force.

#include "robot/ForceCalibration.h"

#include <array>
#include <optional>

namespace zmp::robot {

enum class Contact { None, Left, Right, Both };

struct FootPressure {
    double forceN = 0;
    /// In the foot's sole frame (x, y); the sole's centre (0, 0) when the foot is not in contact.
    Eigen::Vector2d copM = Eigen::Vector2d::Zero();
    /// forceN ≥ the contact threshold.
    bool inContact = false;
};

struct CopReading {
    std::array<FootPressure, 2> feet{}; ///< indexed by Side
    double totalForceN = 0;
    Contact contact = Contact::None;
    /// The foot carrying more force (the left one on a tie).
    Side loadedFoot = Side::Left;
    /// The foot whose sole frame `copM` is given in.
    Side supportFoot = Side::Left;
    /// Over the feet in contact (both feet when neither reaches the threshold alone), in the
    /// support foot's sole frame; that frame's origin when lifted.
    Eigen::Vector2d copM = Eigen::Vector2d::Zero();
    /// totalForceN is below the contact threshold: the robot is in the air.
    bool lifted = true;
};

class CenterOfPressure {
public:
    explicit CenterOfPressure(const RobotDescription& description);

    /// `rightFromLeftM`: the right sole's centre in the left sole's frame (x, y), the feet parallel
    /// (from the kinematics or the gait). The support foot is the loaded one.
    void estimate(const SensorValues& forcesN, const Eigen::Vector2d& rightFromLeftM,
                  CopReading& reading) const;
    /// The same with the support foot given (by the gait's phase).
    void estimate(const SensorValues& forcesN, const Eigen::Vector2d& rightFromLeftM,
                  Side supportFoot, CopReading& reading) const;

    /// The right sole's centre in the left sole's frame when the feet stand side by side under the
    /// hips: (0, −hip spacing).
    Eigen::Vector2d sideBySide() const { return {0.0, -hipSpacingM_}; }

    double contactThresholdN() const { return thresholdN_; }

private:
    void compute(const SensorValues& forcesN, const Eigen::Vector2d& rightFromLeftM,
                 std::optional<Side> supportFoot, CopReading& reading) const;

    std::array<Eigen::Vector2d, kSensorCount> positionsM_;
    double thresholdN_;
    double hipSpacingM_;
};

} // namespace zmp::robot
