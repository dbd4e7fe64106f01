#include "ExperimentLimits.h"

#include "ExperimentError.h"
#include "GridAxis.h"

#include "loop/BalanceParameters.h"

#include <QThread>

#include <algorithm>
#include <cmath>

namespace zmp::experiment {

namespace {

[[noreturn]] void refuse(const QString& text, const NumberLimit& limit, const QString& what) {
    throw ExperimentUsageError(QStringLiteral("--%1: '%2' is not %3 in [%4, %5]")
                                   .arg(QString::fromLatin1(limit.option), text.left(40), what)
                                   .arg(limit.min)
                                   .arg(limit.max)
                                   .toStdString());
}

} // namespace

QStringList balanceControllerNames() {
    const auto model = loop::makeBalanceParameterModel();
    QStringList names;
    for (const std::string& c : model->specs()[model->indexOf(loop::param::kController)].choices) {
        names << QString::fromStdString(c);
    }
    return names;
}

int workersDefault() {
    return std::max(1, QThread::idealThreadCount());
}

double parseNumber(const QString& text, const NumberLimit& limit) {
    bool ok = false;
    const double v = text.trimmed().toDouble(&ok); // C locale: "0.07", never "0,07"
    if (!ok || !std::isfinite(v) || v < limit.min || v > limit.max) {
        refuse(text, limit, QStringLiteral("a number"));
    }
    return v;
}

int parseCount(const QString& text, const NumberLimit& limit) {
    bool ok = false;
    const long long v = text.trimmed().toLongLong(&ok);
    if (!ok || v < limit.min || v > limit.max) {
        refuse(text, limit, QStringLiteral("a whole number"));
    }
    return static_cast<int>(v);
}

GridAxis parseGridOf(const QString& text, const NumberLimit& limit) {
    return parseGridAxis(text, QStringLiteral("--") + QString::fromLatin1(limit.option), limit.min,
                         limit.max);
}

} // namespace zmp::experiment
