#pragma once
// Eqs. 9-10 and the H law's least-squares line by hand, for tests that check the estimate and
// the fit (zmpctl session estimate, hlaw, the console's estimate dialog and H-law editor)
// against something that is not the code under test.
#include <QByteArray>
#include <QList>

#include <algorithm>
#include <map>
#include <utility>
#include <vector>

namespace zmp::test {

/// Per step the extremes of the single-support X_ZMP / X_S; alpha_e = sum(max+min) /
/// (2 sum(max-min)), H_e = sum(max-min) / n / 2.
struct Extremes {
    std::map<std::pair<int, long long>, std::pair<double, double>> byStep; // (file, step)
    void add(int file, long long step, double x) {
        auto [it, added] = byStep.try_emplace({file, step}, x, x);
        it->second.first = std::min(it->second.first, x);
        it->second.second = std::max(it->second.second, x);
    }
    double alphaE() const {
        double sums = 0, ranges = 0;
        for (const auto& [k, mm] : byStep) {
            sums += mm.first + mm.second;
            ranges += mm.second - mm.first;
        }
        return sums / (2 * ranges);
    }
    double hE() const {
        double ranges = 0;
        for (const auto& [k, mm] : byStep)
            ranges += mm.second - mm.first;
        return ranges / static_cast<double>(byStep.size()) / 2;
    }
};

/// The single-support rows of `zmpctl session export`'s CSV into `e`, normalised by xs; the
/// number of rows taken.
inline int addExport(const QByteArray& csv, int file, double xs, Extremes& e) {
    const QList<QByteArray> lines = csv.split('\n');
    const QList<QByteArray> header = lines.value(0).split(',');
    const auto step = header.indexOf("step");
    const auto phase = header.indexOf("phase");
    const auto x = header.indexOf("x_zmp_m");
    int rows = 0;
    for (qsizetype i = 1; i < lines.size(); ++i) {
        const QList<QByteArray> cells = lines[i].split(',');
        if (cells.size() != header.size() || cells[phase] != "0")
            continue;
        e.add(file, cells[step].toLongLong(), cells[x].toDouble() / xs);
        ++rows;
    }
    return rows;
}

/// The least-squares line through (t, h) points in closed form (about the means).
struct Line {
    double slope = 0;
    double intercept = 0;
};
inline Line leastSquares(const std::vector<std::pair<double, double>>& points) {
    double tm = 0, hm = 0;
    for (const auto& [t, h] : points) {
        tm += t / static_cast<double>(points.size());
        hm += h / static_cast<double>(points.size());
    }
    double stt = 0, sth = 0;
    for (const auto& [t, h] : points) {
        stt += (t - tm) * (t - tm);
        sth += (t - tm) * (h - hm);
    }
    const double slope = sth / stt;
    return {slope, hm - slope * tm};
}

} // namespace zmp::test
