#pragma once
// One axis of a sweep's grid: "A0:A1:N", N values evenly from A0 to A1 (both included).

#include <QString>

#include <vector>

namespace zmp::experiment {

struct GridAxis {
    double from = 0;
    double to = 0;
    int count = 1;

    /// The N values; one value: `from`.
    std::vector<double> values() const;
    /// "0:0.25:6"
    QString text() const;
};

/// Parses "A0:A1:N" for `option` ("--alpha"), each value in [min, max], N in [1, 50], A0 = A1
/// when N is 1. Throws ExperimentUsageError naming the option and what is wrong.
GridAxis parseGridAxis(const QString& text, const QString& option, double min, double max);

} // namespace zmp::experiment
