#pragma once

#include <optional>

namespace zmp::widgets {

/// A plot axis's range, in the unit it shows.
struct AxisRange {
    double lo = 0;
    double hi = 0;
    double span() const { return hi - lo; }
    bool contains(const AxisRange& r) const { return r.lo >= lo && r.hi <= hi; }
};

/// The range a live plot's y axis shows for the data it shows now. An instrument's axis does
/// not breathe with every sample: the current range is kept while the data stays inside it and
/// fills at least 35 % of it; otherwise the data's range with a 10 % margin on each side, at
/// least `minSpan` wide (about its centre), with no current range or an empty data range alike.
AxisRange fitAxis(const std::optional<AxisRange>& current, AxisRange data, double minSpan);

} // namespace zmp::widgets
