#pragma once
// Mean and spread of an experiment's measure over its seeds (docs/results.md).

#include <QJsonObject>
#include <QString>

#include <optional>
#include <span>

namespace zmp::experiment {

/// Mean and sample standard deviation over seeds (no deviation from one value).
struct Spread {
    double mean = 0;
    std::optional<double> sd;
    int n = 0;
};
Spread spreadOf(std::span<const double> values);
/// {mean, sd, n}; mean null from no value, sd null from fewer than two.
QJsonObject toJson(const Spread& s);
/// "0.203 ± 0.012" (no ± from one value; "-" from none), `precision` decimals.
QString spreadText(const Spread& s, int precision);

} // namespace zmp::experiment
