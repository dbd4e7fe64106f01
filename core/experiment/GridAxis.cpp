#include "GridAxis.h"

#include "ExperimentError.h"

#include <QStringList>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <optional>

namespace zmp::experiment {

namespace {

/// A decimal M·10^E, read from the shortest text that reads back as `v` (what was typed,
/// for any value typed with at most 17 significant digits).
struct Decimal {
    std::int64_t mantissa = 0;
    int exponent = 0;
};

constexpr std::int64_t kExact = std::int64_t{1} << 53; // integers a double holds exactly

std::optional<Decimal> decimalOf(double v) {
    std::array<char, 40> text{};
    const auto [end, ec] = std::to_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc()) {
        return std::nullopt;
    }
    Decimal d;
    bool negative = false;
    const char* p = text.data();
    if (*p == '-') {
        negative = true;
        ++p;
    }
    for (bool fraction = false; p != end && *p != 'e'; ++p) {
        if (*p == '.') {
            fraction = true;
            continue;
        }
        d.mantissa = d.mantissa * 10 + (*p - '0'); // at most 17 digits: no overflow
        d.exponent -= fraction ? 1 : 0;
    }
    if (p != end) {
        int e = 0;
        if (std::from_chars(p + 1, end, e).ec != std::errc()) {
            return std::nullopt;
        }
        d.exponent += e;
    }
    d.mantissa = negative ? -d.mantissa : d.mantissa;
    return d;
}

/// 10^n for n in [0, 18].
std::int64_t power10(int n) {
    std::int64_t p = 1;
    while (n-- > 0) {
        p *= 10;
    }
    return p;
}

/// from + (to − from)·i/(N−1) worked out in decimals and rounded once, to the double nearest
/// the exact value (0.3:0.6:5 gives 0.45, not 0.3 + 0.15 = 0.44999999999999996); nullopt when
/// the decimals are too long for that to be exact in 53 bits.
std::optional<double> exactPoint(const Decimal& a, const Decimal& b, int i, int n) {
    const int e = std::min(a.exponent, b.exponent);
    if (a.exponent - e > 17 || b.exponent - e > 17 || e < -17 || e > 0) {
        return std::nullopt;
    }
    const std::int64_t sa = power10(a.exponent - e);
    const std::int64_t sb = power10(b.exponent - e);
    if (std::abs(a.mantissa) >= kExact / sa || std::abs(b.mantissa) >= kExact / sb) {
        return std::nullopt;
    }
    const std::int64_t ma = a.mantissa * sa;
    const std::int64_t mb = b.mantissa * sb;
    // value = (ma·(n−1−i) + mb·i) / ((n−1)·10^−e): one division of two exact integers, which
    // IEEE 754 rounds correctly. |ma|, |mb| < 2^53 and n ≤ 50: no overflow in 64 bits.
    const std::int64_t numerator = ma * (n - 1 - i) + mb * i;
    const std::int64_t denominator = static_cast<std::int64_t>(n - 1) * power10(-e);
    if (numerator >= kExact || numerator <= -kExact || denominator >= kExact) {
        return std::nullopt;
    }
    return static_cast<double>(numerator) / static_cast<double>(denominator);
}

} // namespace

std::vector<double> GridAxis::values() const {
    std::vector<double> v;
    const auto a = decimalOf(from);
    const auto b = decimalOf(to);
    for (int i = 0; i < count; ++i) {
        if (count == 1) {
            v.push_back(from);
            continue;
        }
        const auto exact = a && b ? exactPoint(*a, *b, i, count) : std::nullopt;
        // From the ends, not by adding a step: the last value is A1 exactly.
        v.push_back(exact ? *exact : from + (to - from) * i / (count - 1));
    }
    return v;
}

QString GridAxis::text() const {
    return QString("%1:%2:%3").arg(from).arg(to).arg(count);
}

GridAxis parseGridAxis(const QString& text, const QString& option, double min, double max) {
    const auto fail = [&](const QString& why) {
        throw ExperimentUsageError(
            QString("%1: '%2' %3").arg(option, text.left(40), why).toStdString());
    };
    const QStringList parts = text.split(QLatin1Char(':'));
    if (parts.size() != 3) {
        fail(QStringLiteral("is not FROM:TO:N"));
    }
    bool ok0 = false, ok1 = false, ok2 = false;
    GridAxis axis;
    axis.from = parts[0].trimmed().toDouble(&ok0);
    axis.to = parts[1].trimmed().toDouble(&ok1);
    axis.count = parts[2].trimmed().toInt(&ok2);
    if (!ok0 || !ok1 || !ok2 || !std::isfinite(axis.from) || !std::isfinite(axis.to)) {
        fail(QStringLiteral("is not FROM:TO:N (two numbers and a whole number)"));
    }
    if (axis.from < min || axis.from > max || axis.to < min || axis.to > max) {
        fail(QString("leaves [%1, %2]").arg(min).arg(max));
    }
    if (axis.count < 1 || axis.count > 50) {
        fail(QStringLiteral("asks for N outside 1-50"));
    }
    if (axis.count == 1 && axis.from != axis.to) {
        fail(QStringLiteral("asks for one value between two ends (N 1 needs FROM = TO)"));
    }
    if (axis.count > 1 && axis.from == axis.to) {
        fail(QStringLiteral("asks for several values at one point"));
    }
    return axis;
}

} // namespace zmp::experiment
