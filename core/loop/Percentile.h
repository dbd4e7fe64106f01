#pragma once
// The one percentile of the loop's figures (the walk's summary, the link panel's latency).

#include <vector>

namespace zmp::loop {

/// The nearest-rank percentile, p in [0, 1]: the smallest value with at least p of all values
/// at or below it (p = 1: the largest; p = 0: the smallest). NaN when `values` is empty.
/// Reorders `values` (a partial sort), hence the copy.
double nearestRankPercentile(std::vector<double> values, double p);

} // namespace zmp::loop
