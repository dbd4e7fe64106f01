#include "Spread.h"

#include <QJsonValue>

#include <cmath>

namespace zmp::experiment {

Spread spreadOf(std::span<const double> values) {
    Spread s;
    s.n = static_cast<int>(values.size());
    if (values.empty()) {
        return s;
    }
    double sum = 0;
    for (double v : values) {
        sum += v;
    }
    s.mean = sum / s.n;
    if (s.n > 1) {
        double squares = 0;
        for (double v : values) {
            squares += (v - s.mean) * (v - s.mean);
        }
        s.sd = std::sqrt(squares / (s.n - 1));
    }
    return s;
}

QJsonObject toJson(const Spread& s) {
    return QJsonObject{{"mean", s.n > 0 ? QJsonValue(s.mean) : QJsonValue()},
                       {"sd", s.sd ? QJsonValue(*s.sd) : QJsonValue()},
                       {"n", s.n}};
}

QString spreadText(const Spread& s, int precision) {
    if (s.n == 0) {
        return QStringLiteral("-");
    }
    QString text = QString::number(s.mean, 'f', precision);
    if (s.sd) {
        text += QStringLiteral(" ± ") + QString::number(*s.sd, 'f', precision);
    }
    return text;
}

} // namespace zmp::experiment
