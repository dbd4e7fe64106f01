#include "loop/Percentile.h"

#include <algorithm>
#include <cmath>

namespace zmp::loop {

double nearestRankPercentile(std::vector<double> values, double p) {
    if (values.empty()) {
        return std::nan("");
    }
    const auto n = values.size();
    const auto rank =
        static_cast<std::size_t>(std::ceil(std::clamp(p, 0.0, 1.0) * static_cast<double>(n)));
    const std::size_t k = std::min(rank == 0 ? 0 : rank - 1, n - 1);
    std::nth_element(values.begin(), values.begin() + static_cast<long>(k), values.end());
    return values[k];
}

} // namespace zmp::loop
