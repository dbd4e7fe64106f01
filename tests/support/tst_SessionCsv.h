#pragma once
// A recorded session exported as CSV by zmpctl session export, and the paper's eqs. 9-10 and
// 12-13 recomputed from its columns: oracles for the experiments' tests that share no code with
// core/experiment or core/session's indexes.

#include "tst_ProgramRun.h"

#include <QDebug>
#include <QFile>
#include <QString>
#include <QStringList>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace zmp::test {

/// The columns of an exported session, by name.
struct Csv {
    QStringList header;
    std::vector<QStringList> rows;
    int column(const QString& name) const { return header.indexOf(name); }
};

/// `session` exported by `zmpctl` (its path) into DIR/export.csv and read back.
inline Csv exportSession(const QString& zmpctl, const QString& session, const QString& dir) {
    const QString out = dir + "/export.csv";
    QFile::remove(out);
    ProgramOptions options;
    options.timeout_ms = 60000;
    const ProgramRun r =
        runProgram(zmpctl, {"session", "export", session, "--output", out}, options);
    Csv csv;
    if (r.exitCode != 0) {
        qWarning() << r.err;
        return csv;
    }
    QFile f(out);
    if (!f.open(QIODevice::ReadOnly)) {
        return csv;
    }
    csv.header = QString::fromUtf8(f.readLine()).trimmed().split(',');
    while (!f.atEnd()) {
        csv.rows.push_back(QString::fromUtf8(f.readLine()).trimmed().split(','));
    }
    return csv;
}

/// The robot's side of an exported session, as text: every column but those of the console's
/// wall clock (t_s, arrival_ns, latency_s, which no two runs share) and sensor_sequence (the
/// robot's frame counter also counts its replies to the console's heartbeats, which a
/// wall-clock timer sends). Two runs of the same lock-step walk give the same bytes.
inline QByteArray robotSide(const Csv& csv) {
    const QStringList wallClock{"t_s", "arrival_ns", "latency_s", "sensor_sequence"};
    std::vector<bool> keep;
    for (const QString& name : csv.header) {
        keep.push_back(!wallClock.contains(name));
    }
    QByteArray out;
    const auto append = [&](const QStringList& row) {
        QStringList kept;
        for (qsizetype i = 0; i < row.size(); ++i) {
            if (i >= static_cast<qsizetype>(keep.size()) || keep[static_cast<std::size_t>(i)]) {
                kept << row[i];
            }
        }
        out += kept.join(',').toUtf8() + '\n';
    };
    append(csv.header);
    for (const QStringList& row : csv.rows) {
        append(row);
    }
    return out;
}

inline bool walkingState(const QString& s) {
    return s == "3" || s == "4"; // walking, stopping (session-format.md)
}

/// Eqs. 9-10 from the swing (single support, phase 0) rows of the walking steps.
inline std::pair<double, double> alphaH(const Csv& csv, double xs) {
    std::map<int, std::pair<double, double>> range; // step: min, max (normalised)
    const int state = csv.column("state"), step = csv.column("step"), phase = csv.column("phase"),
              x = csv.column("x_zmp_m");
    for (const auto& row : csv.rows) {
        if (!walkingState(row[state]) || row[phase] != "0") {
            continue;
        }
        const double v = row[x].toDouble() / xs;
        auto [it, fresh] = range.try_emplace(row[step].toInt(), v, v);
        it->second.first = std::min(it->second.first, v);
        it->second.second = std::max(it->second.second, v);
    }
    double sum = 0, span = 0;
    for (const auto& [k, mm] : range) {
        sum += mm.second + mm.first;
        span += mm.second - mm.first;
    }
    return {sum / (2 * span), span / static_cast<double>(range.size()) / 2};
}

/// Eq. 12 and 13 from the walking rows, each step's RMS then the mean over steps.
inline std::pair<double, double> indexes(const Csv& csv, double xs) {
    std::map<int, std::vector<double>> e2, t2;
    const int state = csv.column("state"), step = csv.column("step"), x = csv.column("x_zmp_m"),
              ref = csv.column("x_zmp_ref_m"), torso = csv.column("theta_torso_deg");
    for (const auto& row : csv.rows) {
        if (!walkingState(row[state])) {
            continue;
        }
        const double e = row[x].toDouble() - row[ref].toDouble();
        e2[row[step].toInt()].push_back(e * e);
        t2[row[step].toInt()].push_back(std::pow(row[torso].toDouble(), 2));
    }
    double xn = 0, nm = 0;
    for (const auto& [k, v] : e2) {
        double s = 0;
        for (double d : v)
            s += d;
        xn += std::sqrt(s / v.size()) / xs;
        double t = 0;
        for (double d : t2[k])
            t += d;
        nm += std::sqrt(t / t2[k].size());
    }
    return {xn / e2.size(), nm / t2.size()};
}

} // namespace zmp::test
