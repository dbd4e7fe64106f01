#pragma once

#include <QString>

namespace zmp::widgets {

/// `value` with `decimals` decimals, locale-free ('.'), for the console's tables: a value that
/// rounds to zero reads "0.0000", never "-0.0000" (a sign the number shown does not have).
QString decimalText(double value, int decimals);

} // namespace zmp::widgets
