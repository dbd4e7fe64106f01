#pragma once
// The sagittal plane: x forward, z up; a pitch rotates about +y, positive tipping a link's top
// forward (docs/robot-description.md, "Units, frames and signs").

#include <Eigen/Core>

#include <cmath>

namespace zmp::robot {

/// A point or a frame origin in the x–z plane, with a frame's pitch.
struct PlanarPose {
    Eigen::Vector2d positionM = Eigen::Vector2d::Zero(); ///< (x, z)
    double pitchRad = 0;
};

/// A pitch rotation with its sine and cosine worked out once: turns a vector (x, z) of a frame
/// pitched by `pitch` into the parent frame's axes.
struct PitchRotation {
    explicit PitchRotation(double pitch)
        : c(std::cos(pitch))
        , s(std::sin(pitch)) {}

    Eigen::Vector2d operator()(const Eigen::Vector2d& v) const {
        return {c * v.x() + s * v.y(), -s * v.x() + c * v.y()};
    }

    double c;
    double s;
};

inline Eigen::Vector2d rotatePitch(double pitch, const Eigen::Vector2d& v) {
    return PitchRotation(pitch)(v);
}

/// The point `local` (x, z) of the frame `frame`, in the frame's parent.
inline Eigen::Vector2d transform(const PlanarPose& frame, const Eigen::Vector2d& local) {
    return frame.positionM + rotatePitch(frame.pitchRad, local);
}

} // namespace zmp::robot
