// zmpctl estimate: alpha_e and H_e (eqs. 9-10) from the swing-phase ZMP of a walk in a CSV file.
#include "CliOptions.h"
#include "Command.h"
#include "NumericCsv.h"

#include "control/TextFile.h"

#include "estimation/EstimationError.h"
#include "estimation/SwingEstimate.h"
#include "session/SupportPhaseText.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>
#include <vector>

namespace zmp::cli {
namespace {

struct Columns {
    qsizetype step = -1;
    qsizetype x = -1;
    qsizetype phase = -1; ///< optional
    qsizetype count = 0;
};

QStringList cells(const QString& line) {
    QStringList parts = line.split(QLatin1Char(','));
    for (QString& p : parts) {
        p = p.trimmed();
    }
    return parts;
}

Columns columnsOf(const QString& header, const QString& file) {
    const QStringList names = cells(header);
    Columns c;
    c.count = names.size();
    c.step = names.indexOf(QStringLiteral("step"));
    c.x = names.indexOf(QStringLiteral("x_zmp_m"));
    c.phase = names.indexOf(QStringLiteral("phase"));
    if (c.step < 0 || c.x < 0) {
        throw UsageError(QStringLiteral("%1: the header needs the columns 'step' and 'x_zmp_m' "
                                        "(and optionally 'phase'); it has '%2'")
                             .arg(file, printable(header.trimmed(), kQuotedInputChars))
                             .toStdString());
    }
    return c;
}

// The single-support rows of the file (every row when there is no phase column).
std::vector<estimation::SwingSample> readSwing(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
        throw IoFailure(
            QStringLiteral("cannot read '%1': %2").arg(path, file.errorString()).toStdString());
    }
    LineInput in(file, path);
    QString line;
    if (!in.next(&line, 1)) {
        throw UsageError(QStringLiteral("%1: the file is empty").arg(path).toStdString());
    }
    const Columns c = columnsOf(line, path);
    std::vector<estimation::SwingSample> samples;
    for (int number = 2; in.next(&line, number); ++number) {
        if (line.trimmed().isEmpty()) {
            continue;
        }
        const QStringList row = cells(line);
        const auto bad = [&](const QString& what) {
            return UsageError(
                QStringLiteral("%1:%2: %3").arg(path).arg(number).arg(what).toStdString());
        };
        if (row.size() != c.count) {
            throw bad(
                QStringLiteral("%1 cells where the header has %2").arg(row.size()).arg(c.count));
        }
        if (c.phase >= 0) {
            const QString& cell = row.at(c.phase);
            const auto phase = session::supportPhaseFromText(cell.toStdString());
            if (!phase) {
                throw bad(QStringLiteral("phase '%1' is none of 'single', 'double' (names, as "
                                         "zmpctl reference writes) or 0, 1 (codes, as zmpctl "
                                         "session export writes)")
                              .arg(printable(cell, kQuotedInputChars)));
            }
            if (*phase == session::SupportPhase::Double) {
                continue;
            }
        }
        bool ok = false;
        const long long step = row.at(c.step).toLongLong(&ok);
        if (!ok) {
            throw bad(QStringLiteral("step '%1' is not a whole number")
                          .arg(printable(row.at(c.step), kQuotedInputChars)));
        }
        const double x = parseNumber(row.at(c.x), &ok);
        if (!ok) {
            throw bad(QStringLiteral("x_zmp_m '%1' is not a finite number")
                          .arg(printable(row.at(c.x), kQuotedInputChars)));
        }
        if (samples.size() >= control::bounds::kCsvRows) {
            throw bad(QStringLiteral("more than %1 rows").arg(control::bounds::kCsvRows));
        }
        samples.push_back({step, x});
    }
    if (samples.empty()) {
        throw UsageError(QStringLiteral("%1: no single-support samples to estimate from")
                             .arg(path)
                             .toStdString());
    }
    return samples;
}

} // namespace

int runEstimate(const QStringList& arguments) {
    CliParser parser(
        QStringLiteral("estimate"),
        QStringLiteral("alpha_e and H_e (eqs. 9-10) from the swing-phase ZMP of a "
                       "walk: a CSV with columns step, x_zmp_m (support foot frame) "
                       "and optionally phase (single/double or 0/1, as zmpctl session export "
                       "writes it; single rows count)."));
    parser.addOption({QStringLiteral("input"), QStringLiteral("The walk's CSV file (required)."),
                      QStringLiteral("file")});
    parser.addOption({QStringLiteral("xs"),
                      QStringLiteral("X_S, the largest possible X_ZMP, m (default 0.047)."),
                      QStringLiteral("m")});
    parser.addOption({QStringLiteral("json"), QStringLiteral("One JSON object.")});
    if (!parser.parse(arguments)) {
        return Ok;
    }
    if (!parser.isSet(QStringLiteral("input"))) {
        throw UsageError("--input FILE is required");
    }
    const auto& reach = estimation::kSensorReach;
    const double xs = parser.number(QStringLiteral("xs"), 0.047, reach.min, reach.max);
    const auto samples = readSwing(parser.value(QStringLiteral("input")));
    estimation::SwingEstimate e{};
    try {
        e = estimation::estimateSwing(samples, xs);
    } catch (const std::invalid_argument& error) { // EstimationError, gait::ParameterError
        throw UsageError(error.what());
    }
    if (e.beyondXs > 0) {
        std::fprintf(stderr, "zmpctl estimate: warning: %d samples lie beyond +-X_S = %g m\n",
                     e.beyondXs, xs);
    }
    if (!e.alphaE) {
        std::fprintf(stderr, "zmpctl estimate: warning: every swing range is zero: alpha_e "
                             "(eq. 9) is undefined\n");
    }
    if (parser.isSet(QStringLiteral("json"))) {
        QJsonObject o{{"h_e", e.hE}, {"steps", e.steps}, {"xs_m", xs}};
        o.insert(QStringLiteral("alpha_e"), e.alphaE ? QJsonValue(*e.alphaE) : QJsonValue());
        std::printf("%s\n", QJsonDocument(o).toJson(QJsonDocument::Compact).constData());
        return Ok;
    }
    std::printf("alpha_e,h_e,steps,xs_m\n");
    if (e.alphaE) {
        std::printf("%.10g", *e.alphaE);
    }
    std::printf(",%.10g,%d,%.10g\n", e.hE, e.steps, xs);
    return Ok;
}

} // namespace zmp::cli
