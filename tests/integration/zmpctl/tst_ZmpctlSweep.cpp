// zmpctl experiment sweep and figures, short versions against the real simulator, as real
// processes: the sweep's cells the same with one worker or two (each walk is its own, with its
// seed; to the bit, their sessions' samples too); every cell's indexes recomputed from its
// session's CSV (eqs. 12-13); the best cell found again by the stated rule; the heat map's PNG not
// blank and its SVG well-formed; Ctrl-C stops a sweep with what finished kept and said. The
// figures: every file there, PNGs not blank, SVGs well-formed, and Fig. 3's Kurt curve against an
// oracle of eq. 2 that shares no code with core/gait (tst_ReferenceOracle.h).
#include "tst_FigureFiles.h"
#include "tst_ProgramRun.h"
#include "tst_ReferenceOracle.h"
#include "tst_SessionCsv.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <csignal>

namespace {

using namespace zmp::test;

/// The cells without their session paths (they differ between folders).
QJsonArray cellsOf(const QJsonObject& o) {
    QJsonArray out;
    for (const auto& v : o["cells"].toArray()) {
        QJsonObject c = v.toObject();
        QJsonArray walks;
        for (const auto& w : c["per_walk"].toArray()) {
            QJsonObject walk = w.toObject();
            walk.remove("session");
            walks.append(walk);
        }
        c["per_walk"] = walks;
        out.append(c);
    }
    return out;
}

const QStringList kSweep{"experiment", "sweep",   "--alpha", "0:0.2:2",      "--h",
                         "0.3:0.6:2",  "--steps", "1",       "--controller", "none"};

} // namespace

class TestZmpctlSweep : public QObject {
    Q_OBJECT
private slots:
    void sweepIsTheSameWithOneOrTwoWorkers() {
        QTemporaryDir dir;
        const ProgramRun one =
            zmpctl(kSweep + QStringList{"--workers", "1", "--json", "--output", dir.path() + "/1"});
        QVERIFY2(one.exitCode == 0, qPrintable(one.err));
        const ProgramRun two =
            zmpctl(kSweep + QStringList{"--workers", "2", "--json", "--output", dir.path() + "/2"});
        QVERIFY2(two.exitCode == 0, qPrintable(two.err));
        const QJsonObject a = QJsonDocument::fromJson(one.out).object();
        const QJsonObject b = QJsonDocument::fromJson(two.out).object();
        QCOMPARE(a["experiment"].toString(), QStringLiteral("sweep"));
        QCOMPARE(a["seeds"].toArray(), QJsonArray{1});
        QCOMPARE(a["cells"].toArray().size(), 4);
        // The same cells whatever the number of workers, to the bit: the same states and walks,
        // the same indexes, and each cell's session the same samples (the robot's side of
        // them: all but the console's wall clock). A lock-step walk stands at the connection's
        // first robot period, so nothing in it depends on the machine's load (the 0.0016 of
        // XN_RMS two runs once differed by).
        const QJsonArray ca = cellsOf(a), cb = cellsOf(b);
        QCOMPARE(ca.size(), cb.size());
        for (qsizetype i = 0; i < ca.size(); ++i) {
            const QJsonObject x = ca[i].toObject(), y = cb[i].toObject();
            QCOMPARE(x["alpha"], y["alpha"]);
            QCOMPARE(x["h"], y["h"]);
            QCOMPARE(x["state"], y["state"]);
            QCOMPARE(x["walked"], y["walked"]);
            QCOMPARE(x["xn_rms"], y["xn_rms"]);
            QCOMPARE(x["nm_rms_deg"], y["nm_rms_deg"]);
            const QString sa = a["cells"][i]["per_walk"][0]["session"].toString();
            const QString sb = b["cells"][i]["per_walk"][0]["session"].toString();
            const QByteArray csvA = robotSide(exportSession(ZMPCTL_PATH, sa, dir.path()));
            const QByteArray csvB = robotSide(exportSession(ZMPCTL_PATH, sb, dir.path()));
            QVERIFY2(csvA.count('\n') > 100, qPrintable(sa));
            QVERIFY2(csvA == csvB, qPrintable(sa + " and " + sb + " differ"));
        }
        QCOMPARE(one.err.count(QStringLiteral("zmpctl experiment sweep: [")), 4);
        QCOMPARE(two.err.count(QStringLiteral("zmpctl experiment sweep: [")), 4);

        // Each cell's XN_RMS and NM_RMS from its session's own samples (eqs. 12-13).
        double bestXn = INFINITY;
        QJsonObject best;
        for (const auto& v : a["cells"].toArray()) {
            const QJsonObject c = v.toObject();
            const QJsonObject walk = c["per_walk"].toArray().at(0).toObject();
            if (c["state"].toString() != "walked") {
                QVERIFY(!c["best"].toBool());
                continue;
            }
            const auto [xn, nm] =
                indexes(exportSession(ZMPCTL_PATH, walk["session"].toString(), dir.path()), 0.047);
            QVERIFY(std::abs(c["xn_rms"].toObject()["mean"].toDouble() - xn) < 1e-9);
            QVERIFY(std::abs(c["nm_rms_deg"].toObject()["mean"].toDouble() - nm) < 1e-9);
            if (xn < bestXn) {
                bestXn = xn;
                best = c;
            }
        }
        // The best cell by the rule it states: the lowest XN_RMS of the cells that walked.
        QVERIFY(a["best_rule"].toString().startsWith("lowest mean XN_RMS"));
        QVERIFY(!best.isEmpty());
        QCOMPARE(a["best"].toObject()["alpha"].toDouble(), best["alpha"].toDouble());
        QCOMPARE(a["best"].toObject()["h"].toDouble(), best["h"].toDouble());
        QVERIFY(best["best"].toBool());

        // The heat map, drawn and well-formed.
        const QJsonArray files = a["heat_map"].toArray();
        QCOMPARE(files.size(), 2);
        QVERIFY2(notBlank(files[0].toString()), qPrintable(files[0].toString()));
        QVERIFY2(wellFormedSvg(files[1].toString()), qPrintable(files[1].toString()));
    }

    void sweepRefusesABadGrid_data() {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("message");
        QTest::newRow("missing h") << QStringList{"--alpha", "0:1:2"}
                                   << "--alpha FROM:TO:N and --h FROM:TO:N are both needed";
        QTest::newRow("shape") << QStringList{"--alpha", "0:1", "--h", "0:1:2"}
                               << "--alpha: '0:1' is not FROM:TO:N";
        QTest::newRow("range") << QStringList{"--alpha", "0:0.2:2", "--h", "0:2:2"}
                               << "--h: '0:2:2' leaves [0, 1]";
    }
    void sweepRefusesABadGrid() {
        QFETCH(QStringList, arguments);
        QFETCH(QString, message);
        const ProgramRun r = zmpctl(QStringList{"experiment", "sweep"} + arguments, 60000);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
    }

    void sigintStopsASweepKeepingWhatFinished() {
        QTemporaryDir dir;
        const QString out = dir.path() + "/int";
        QProcess p;
        p.start(QStringLiteral(ZMPCTL_PATH),
                {"experiment", "sweep", "--alpha", "0:0.3:4", "--h", "0.2:0.5:4", "--steps", "1",
                 "--controller", "none", "--workers", "2", "--output", out});
        QVERIFY(p.waitForStarted());
        QString err;
        QTRY_VERIFY_WITH_TIMEOUT(
            (err += QString::fromUtf8(p.readAllStandardError()), err.contains("[1/16]")), 300000);
        ::kill(static_cast<pid_t>(p.processId()), SIGINT);
        QVERIFY(p.waitForFinished(120000));
        err += QString::fromUtf8(p.readAllStandardError());
        const QString text = QString::fromUtf8(p.readAllStandardOutput());
        QCOMPARE(p.exitCode(), 130);
        QVERIFY2(!err.contains("[16/16]"), qPrintable(err));
        // What finished is in the table; the rest is said to be cancelled, never best.
        QVERIFY2(text.contains("cancelled"), qPrintable(text));
        QVERIFY2(text.contains("interrupted: the walks above are those that ended"),
                 qPrintable(text));
        const QStringList sessions = QDir(out).entryList({"*.db"});
        QVERIFY(sessions.size() >= 1 && sessions.size() < 16);
        for (const QString& s : sessions) {
            const ProgramRun info = zmpctl({"session", "info", out + "/" + s}, 60000);
            QVERIFY2(info.exitCode == 0, qPrintable(info.err));
        }
    }

    void figuresAreDrawnAndFig3FollowsEq2() {
        QTemporaryDir dir;
        const QString out = dir.path() + "/fig";
        const ProgramRun r =
            zmpctl({"experiment", "figures", "--steps", "1", "--output", out, "--json"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        const QJsonArray figures = o["figures"].toArray();
        QCOMPARE(figures.size(), 2 + 2 * 4); // Figs. 3 and 6, four of each walk
        for (const auto& v : figures) {
            const QJsonObject f = v.toObject();
            QVERIFY2(notBlank(f["png"].toString()), qPrintable(f["png"].toString()));
            QVERIFY2(wellFormedSvg(f["svg"].toString()), qPrintable(f["svg"].toString()));
            QVERIFY(QFile::exists(f["csv"].toString()));
        }
        QCOMPARE(o["walks"].toArray().size(), 2);

        // Fig. 3's Kurt curve (eq. 2 at the paper's values) against the oracle.
        QFile csv(out + "/fig3-references.csv");
        QVERIFY(csv.open(QIODevice::ReadOnly));
        const QStringList header = QString::fromUtf8(csv.readLine()).trimmed().split(',');
        const int t = header.indexOf("t (s)"), kurt = header.indexOf("X_ZMP Kurt eq. 2 (m)"),
                  com = header.indexOf("X_CoM Kurt eq. 2 (m)");
        QVERIFY(t == 0 && kurt > 0 && com > 0);
        const ReferenceOracle oracle(0.07L, 1.0L, 6.02L, 20.0L, 0.0L, 0.055L);
        int rows = 0;
        while (!csv.atEnd()) {
            const QStringList row = QString::fromUtf8(csv.readLine()).trimmed().split(',');
            const double time = row[t].toDouble();
            QVERIFY2(std::abs(row[kurt].toDouble() - static_cast<double>(oracle.zmp(time))) < 1e-9,
                     qPrintable(QString("t %1: %2").arg(time).arg(row[kurt])));
            QVERIFY(std::abs(row[com].toDouble() - static_cast<double>(oracle.com(time))) < 1e-9);
            ++rows;
        }
        QCOMPARE(rows, 601); // 0 to 3 s every 5 ms
    }
};

QTEST_GUILESS_MAIN(TestZmpctlSweep)
#include "tst_ZmpctlSweep.moc"
