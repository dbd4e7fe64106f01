#pragma once

#include <cmath>
#include <cstring>

namespace zmp::session {

/// A number as a session file gives it back. SQLite writes a REAL that has no fractional part
/// as an integer, so -0.0 reads back as +0.0; every other finite value comes back to the bit,
/// and NaN (written as NULL) as NaN. What the balance loop takes in is made so (its servo
/// positions), so that a re-run from the file is given exactly what the loop was given.
inline double asStored(double v) {
    return v == 0.0 ? 0.0 : v;
}

/// Whether `a` and `b` are the same number once stored: bit for bit, but for the sign of zero
/// and NaN's payload, which the file does not keep.
inline bool sameAsStored(double a, double b) {
    if (std::isnan(a) || std::isnan(b)) {
        return std::isnan(a) && std::isnan(b);
    }
    const double x = asStored(a);
    const double y = asStored(b);
    return std::memcmp(&x, &y, sizeof x) == 0;
}

} // namespace zmp::session
