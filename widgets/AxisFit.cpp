#include "widgets/AxisFit.h"

#include <algorithm>

namespace zmp::widgets {

namespace {
constexpr double kMinFill = 0.35;
constexpr double kMargin = 0.10;
} // namespace

AxisRange fitAxis(const std::optional<AxisRange>& current, AxisRange data, double minSpan) {
    if (data.hi < data.lo)
        std::swap(data.lo, data.hi);
    if (current && current->contains(data) && data.span() >= kMinFill * current->span())
        return *current;
    AxisRange r{data.lo - kMargin * data.span(), data.hi + kMargin * data.span()};
    if (r.span() < minSpan) {
        const double centre = 0.5 * (data.lo + data.hi);
        r = {centre - 0.5 * minSpan, centre + 0.5 * minSpan};
    }
    return r;
}

} // namespace zmp::widgets
