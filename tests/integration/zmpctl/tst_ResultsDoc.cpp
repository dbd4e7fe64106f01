// docs/results.md's section "Short runs, checked by a test" (issue 15's "Done when"): every
// `zmpctl experiment` line there is run as the doc writes it (its --output folder a temporary
// one) and what it prints on standard output is compared with the fenced block under it, line
// by line: the text equal (runs of spaces counted as one, since a column's width follows its
// widest cell), decimals within one unit of their last printed place (a build type's last-bit
// difference cannot flip them), whole numbers equal (they are counts and parameters). Then: the
// exit code 0 (every walk walked), every session in the folder opens with SessionReader and
// closed, and every file the block names is there, not empty (PNGs drawn, SVGs well-formed).
// Each command's output is written to <build>/tests/integration/tst_ResultsDoc/<experiment>.txt
// and the whole doc with every block replaced by what its command printed to results.md there:
// the doc's one-step update after a change that moves the numbers on purpose.
#include "tst_FigureFiles.h"
#include "tst_ProgramRun.h"

#include "session/SessionError.h"
#include "session/SessionReader.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <map>
#include <optional>
#include <vector>

namespace {

using namespace zmp::test;

const QString kSection = QStringLiteral("## Short runs, checked by a test");
const QString kCommandStart = QStringLiteral("    zmpctl experiment ");
const QString kFolder = QStringLiteral("DIR"); // how the doc writes the --output folder

/// One command line of the section and the block of output under it (line numbers from 1).
struct DocRun {
    int line = 0;        ///< the command's (first) line
    QString commandLine; ///< as the doc writes it, continuation lines joined
    QString experiment;  ///< table2, table1, sweep, figures
    QStringList arguments;
    int lastCommandLine = 0; ///< where a missing block would go (after this line)
    bool hasBlock = false;
    int blockFirst = 0; ///< the block's first line of output
    int blockLast = 0;  ///< the block's last line of output (blockFirst - 1 when empty)
    QStringList expected;
};

QStringList readLines(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text)) {
        return {};
    }
    QStringList lines = QString::fromUtf8(f.readAll()).split(QLatin1Char('\n'));
    if (!lines.isEmpty() && lines.last().isEmpty()) {
        lines.removeLast();
    }
    return lines;
}

/// The section's command lines and blocks; an error message names what is wrong where.
std::vector<DocRun> parseSection(const QStringList& lines, QString& error) {
    const auto start = lines.indexOf(kSection);
    if (start < 0) {
        error = QStringLiteral("no line \"%1\"").arg(kSection);
        return {};
    }
    qsizetype end = start + 1;
    while (end < lines.size() && !lines[end].startsWith(QLatin1String("## "))) {
        ++end;
    }
    std::vector<DocRun> runs;
    for (qsizetype i = start + 1; i < end; ++i) {
        if (!lines[i].startsWith(kCommandStart)) {
            continue;
        }
        DocRun run;
        run.line = static_cast<int>(i + 1);
        QString command = lines[i].trimmed();
        while (command.endsWith(QLatin1Char('\\')) && i + 1 < end) {
            command.chop(1);
            command += QLatin1Char(' ') + lines[++i].trimmed();
        }
        run.commandLine = command.simplified();
        run.lastCommandLine = static_cast<int>(i + 1);
        run.arguments = run.commandLine.split(QLatin1Char(' '), Qt::SkipEmptyParts).mid(1);
        run.experiment = run.arguments.value(1);
        // Its block: the first fence after it, before the next command line.
        qsizetype j = i + 1;
        while (j < end && !lines[j].startsWith(QLatin1String("```")) &&
               !lines[j].startsWith(kCommandStart)) {
            ++j;
        }
        if (j < end && lines[j].startsWith(QLatin1String("```"))) {
            qsizetype k = j + 1;
            while (k < end && !lines[k].startsWith(QLatin1String("```"))) {
                run.expected << lines[k];
                ++k;
            }
            if (k == end) {
                error = QStringLiteral("line %1: the block under `%2` is not closed (```)")
                            .arg(j + 1)
                            .arg(run.commandLine);
                return {};
            }
            run.hasBlock = true;
            run.blockFirst = static_cast<int>(j + 2);
            run.blockLast = static_cast<int>(k);
            i = k;
        }
        runs.push_back(run);
    }
    if (runs.empty()) {
        error = QStringLiteral("no line starting \"%1\" in \"%2\"").arg(kCommandStart, kSection);
    }
    return runs;
}

/// The arguments with the --output folder replaced by `folder` (added when the doc has none).
QStringList withFolder(QStringList arguments, const QString& folder) {
    const auto at = arguments.indexOf(QStringLiteral("--output"));
    if (at >= 0 && at + 1 < arguments.size()) {
        arguments[at + 1] = folder;
    } else {
        arguments << QStringLiteral("--output") << folder;
    }
    return arguments;
}

const QRegularExpression& numberPattern() {
    static const QRegularExpression pattern(QStringLiteral("[-\u2212]?\\d+(?:\\.\\d+)?"));
    return pattern;
}

struct Token {
    QString text; ///< the text before the number (spaces folded), or after the last one
    std::optional<QString> number;
};

std::vector<Token> tokens(const QString& line) {
    std::vector<Token> out;
    qsizetype from = 0;
    auto matches = numberPattern().globalMatch(line);
    while (matches.hasNext()) {
        const auto m = matches.next();
        out.push_back({line.mid(from, m.capturedStart() - from).simplified(), m.captured()});
        from = m.capturedEnd();
    }
    out.push_back({line.mid(from).simplified(), std::nullopt});
    return out;
}

double valueOf(QString number) {
    number.replace(QChar(0x2212), QLatin1Char('-'));
    return number.toDouble();
}

/// Whole numbers equal; decimals within one unit of the doc's last printed decimal place.
bool numbersAgree(const QString& doc, const QString& actual) {
    const auto point = doc.indexOf(QLatin1Char('.'));
    if (point < 0) {
        return valueOf(doc) == valueOf(actual) && !actual.contains(QLatin1Char('.'));
    }
    const double unit = std::pow(10.0, -static_cast<double>(doc.size() - point - 1));
    // The slack is for the decimal's binary representation, not a tolerance of its own.
    return std::abs(valueOf(doc) - valueOf(actual)) <= unit * (1 + 1e-9);
}

bool linesAgree(const QString& doc, const QString& actual) {
    const auto a = tokens(doc);
    const auto b = tokens(actual);
    if (a.size() != b.size()) {
        return false;
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].text != b[i].text || a[i].number.has_value() != b[i].number.has_value()) {
            return false;
        }
        if (a[i].number && !numbersAgree(*a[i].number, *b[i].number)) {
            return false;
        }
    }
    return true;
}

/// The files a block names: `DIR/name.ext` (the sweep's heat map) and a figure's
/// `name.png .svg .csv` (the figures' list).
QStringList filesNamed(const QStringList& block) {
    static const QRegularExpression inFolder(QStringLiteral("\\bDIR/([\\w.-]+\\.(?:png|svg|csv))"));
    static const QRegularExpression figure(
        QStringLiteral("(?:^|\\s)([\\w.-]+)\\.png((?: \\.(?:svg|csv))*)"));
    QStringList files;
    for (const QString& line : block) {
        for (auto m = inFolder.globalMatch(line); m.hasNext();) {
            files << m.next().captured(1);
        }
        for (auto m = figure.globalMatch(line); m.hasNext();) {
            const auto match = m.next();
            if (match.captured(1).startsWith(QLatin1String("DIR/"))) {
                continue;
            }
            files << match.captured(1) + QStringLiteral(".png");
            for (const QString& ext :
                 match.captured(2).split(QLatin1Char(' '), Qt::SkipEmptyParts)) {
                files << match.captured(1) + ext;
            }
        }
    }
    return files;
}

QString quoted(const QStringList& lines, int from, int count) {
    QString out;
    for (int i = from; i < from + count && i < lines.size(); ++i) {
        out += QStringLiteral("\n    | ") + lines[i];
    }
    return out.isEmpty() ? QStringLiteral("\n    (nothing)") : out;
}

bool writeText(const QString& path, const QStringList& lines) {
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate | QIODevice::Text)) {
        return false;
    }
    const QByteArray text = (lines.join(QLatin1Char('\n')) + QLatin1Char('\n')).toUtf8();
    return f.write(text) == text.size();
}

} // namespace

class TestResultsDoc : public QObject {
    Q_OBJECT
private:
    QStringList doc_;
    std::vector<DocRun> runs_;
    std::map<std::size_t, QStringList> printed_; ///< by run: what its command printed
    const QString actualDir_ = QStringLiteral(ZMP_RESULTS_DOC_ACTUAL);

    QString actualFile(const DocRun& run) const {
        return actualDir_ + QLatin1Char('/') + run.experiment + QStringLiteral(".txt");
    }

private slots:
    void initTestCase() {
        doc_ = readLines(QStringLiteral(ZMP_RESULTS_DOC));
        QVERIFY2(!doc_.isEmpty(), "cannot read " ZMP_RESULTS_DOC);
        QString error;
        runs_ = parseSection(doc_, error);
        QVERIFY2(error.isEmpty(), qPrintable(QStringLiteral(ZMP_RESULTS_DOC ": ") + error));
        QVERIFY2(QDir().mkpath(actualDir_), qPrintable(actualDir_));
    }

    void theSectionHoldsTheFourExperiments() {
        QStringList experiments;
        for (const DocRun& run : runs_) {
            QVERIFY2(!experiments.contains(run.experiment),
                     qPrintable(QStringLiteral(ZMP_RESULTS_DOC ":%1: a second `%2`")
                                    .arg(run.line)
                                    .arg(run.experiment)));
            experiments << run.experiment;
        }
        for (const char* wanted : {"table2", "table1", "sweep", "figures"}) {
            const QString missing =
                QStringLiteral(ZMP_RESULTS_DOC ": no `zmpctl experiment %1` in");
            QVERIFY2(experiments.contains(QLatin1String(wanted)),
                     qPrintable(missing.arg(QLatin1String(wanted)) + QLatin1Char(' ') + kSection));
        }
        QCOMPARE(experiments.size(), 4);
    }

    void shortRun_data() {
        QTest::addColumn<int>("index");
        for (std::size_t i = 0; i < runs_.size(); ++i) {
            QTest::newRow(qPrintable(runs_[i].experiment)) << static_cast<int>(i);
        }
    }

    void shortRun() {
        QFETCH(int, index);
        const DocRun& run = runs_[static_cast<std::size_t>(index)];
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString folder = dir.path() + QStringLiteral("/out");
        QElapsedTimer clock;
        clock.start();
        const ProgramRun r = zmpctl(withFolder(run.arguments, folder));
        qInfo("%s: %.1f s", qPrintable(run.commandLine),
              static_cast<double>(clock.elapsed()) / 1e3);
        QString text = r.outText();
        text.replace(folder, kFolder);
        QStringList printed = text.split(QLatin1Char('\n'));
        if (!printed.isEmpty() && printed.last().isEmpty()) {
            printed.removeLast();
        }
        printed_[static_cast<std::size_t>(index)] = printed;
        const QString written = actualFile(run);
        QVERIFY2(writeText(written, printed), qPrintable(written));
        const QString where = QStringLiteral(ZMP_RESULTS_DOC ":%1").arg(run.line);
        QVERIFY2(r.exitCode == 0, qPrintable(QStringLiteral("%1: `%2` exited %3, not 0:\n%4")
                                                 .arg(where, run.commandLine)
                                                 .arg(r.exitCode)
                                                 .arg(r.err.right(2000))));
        QVERIFY2(run.hasBlock,
                 qPrintable(QStringLiteral("%1: no block of output under `%2`; what it printed "
                                           "is in %3 (and the doc with it in %4/results.md)")
                                .arg(where, run.commandLine, written, actualDir_)));

        // The text, line by line.
        const auto n = std::max(run.expected.size(), printed.size());
        for (qsizetype i = 0; i < n; ++i) {
            const bool same = i < run.expected.size() && i < printed.size() &&
                              linesAgree(run.expected[i], printed[i]);
            if (!same) {
                QFAIL(qPrintable(
                    QStringLiteral("`%1`: %2:%3 says%4\nbut the command printed%5\n(its whole "
                                   "output is in %6; the doc with every block as printed in "
                                   "%7/results.md)")
                        .arg(run.commandLine, QStringLiteral(ZMP_RESULTS_DOC))
                        .arg(run.blockFirst + i)
                        .arg(quoted(run.expected, static_cast<int>(i), 1),
                             quoted(printed, static_cast<int>(i), 1), written, actualDir_)));
            }
        }

        // The sessions it recorded open, closed, with samples.
        const QStringList sessions = QDir(folder).entryList({QStringLiteral("*.db")}, QDir::Files);
        QVERIFY2(!sessions.isEmpty(), qPrintable(run.commandLine + ": no session in the folder"));
        for (const QString& name : sessions) {
            const QString path = folder + QLatin1Char('/') + name;
            try {
                zmp::session::SessionReader reader(path.toStdString());
                QVERIFY2(reader.closed(), qPrintable(path));
                QVERIFY2(reader.summary().samples > 0, qPrintable(path));
            } catch (const zmp::session::SessionError& e) {
                QFAIL(qPrintable(QStringLiteral("%1: %2").arg(path, QString::fromUtf8(e.what()))));
            }
        }

        // The files the block names.
        const QStringList files = filesNamed(run.expected);
        if (run.experiment == QLatin1String("figures")) {
            QVERIFY2(files.size() >= 3, qPrintable(where + ": the block names no figure's files"));
        }
        qInfo("%lld sessions opened, %lld files checked", static_cast<long long>(sessions.size()),
              static_cast<long long>(files.size()));
        for (const QString& name : files) {
            const QString path = folder + QLatin1Char('/') + name;
            QVERIFY2(QFileInfo(path).size() > 0, qPrintable(path + ": missing or empty"));
            if (name.endsWith(QLatin1String(".png"))) {
                QVERIFY2(notBlank(path), qPrintable(path + ": blank or not a PNG"));
            } else if (name.endsWith(QLatin1String(".svg"))) {
                QVERIFY2(wellFormedSvg(path), qPrintable(path + ": not a well-formed SVG"));
            }
        }
    }

    /// The doc with every block replaced by what its command printed (inserted where missing).
    void cleanupTestCase() {
        if (runs_.empty()) {
            return;
        }
        QStringList out;
        int next = 1; // the doc's next line to copy
        const auto copyUpTo = [&](int last) {
            for (; next <= last; ++next) {
                out << doc_[next - 1];
            }
        };
        for (std::size_t i = 0; i < runs_.size(); ++i) {
            const DocRun& run = runs_[i];
            const auto printed = printed_.find(i);
            if (printed == printed_.end()) {
                continue; // not run (a test function chosen on the command line)
            }
            if (run.hasBlock) {
                copyUpTo(run.blockFirst - 1);
                out << printed->second;
                next = run.blockLast + 1;
            } else {
                copyUpTo(run.lastCommandLine);
                out << QString() << QStringLiteral("```text") << printed->second
                    << QStringLiteral("```");
            }
        }
        copyUpTo(static_cast<int>(doc_.size()));
        const QString path = actualDir_ + QStringLiteral("/results.md");
        if (writeText(path, out)) {
            qInfo("docs/results.md with the blocks as printed: %s", qPrintable(path));
        } else {
            qWarning("cannot write %s", qPrintable(path));
        }
    }
};

QTEST_GUILESS_MAIN(TestResultsDoc)
#include "tst_ResultsDoc.moc"
