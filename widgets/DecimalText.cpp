#include "widgets/DecimalText.h"

namespace zmp::widgets {

QString decimalText(double value, int decimals) {
    const QString text = QString::number(value, 'f', decimals);
    // "-0.0000" reads back as zero: the zero it shows, unsigned.
    return text.toDouble() == 0.0 ? QString::number(0.0, 'f', decimals) : text;
}

} // namespace zmp::widgets
