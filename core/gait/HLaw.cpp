#include "gait/HLaw.h"

#include <algorithm>

namespace zmp::gait {

double LinearHLaw::operator()(double swingTime) const {
    return std::clamp(line(swingTime), 0.0, 1.0);
}

std::optional<double> LinearHLaw::zeroSwingTime() const {
    if (slope == 0.0) {
        return std::nullopt;
    }
    return -intercept / slope;
}

} // namespace zmp::gait
