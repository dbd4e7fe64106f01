#include "GridAxis.h"

#include "ExperimentError.h"

#include <QStringList>

#include <cmath>

namespace zmp::experiment {

std::vector<double> GridAxis::values() const {
    std::vector<double> v;
    for (int i = 0; i < count; ++i) {
        // From the ends, not by adding a step: the last value is A1 exactly.
        v.push_back(count == 1 ? from : from + (to - from) * i / (count - 1));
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
