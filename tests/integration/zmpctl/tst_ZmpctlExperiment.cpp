// zmpctl experiment table1 and table2, short versions (1-2 steps) against the real simulator, as
// real processes: the tables' structure, and their numbers against independent oracles: eqs.
// 9-10 and 12 recomputed here from each recorded session's CSV (zmpctl session export), the H
// law's line through the two points by hand; one session per walk, never written over; a
// progress line per walk; SIGINT stops the batch with the walk's session closed.
#include "tst_ProgramRun.h"
#include "tst_SessionCsv.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <csignal>
#include <map>
#include <vector>

namespace {

using Run = zmp::test::ProgramRun;
using namespace zmp::test;

} // namespace

class TestZmpctlExperiment : public QObject {
    Q_OBJECT
private slots:
    void table1MatchesItsSessions() {
        QTemporaryDir dir;
        const QString out = dir.path() + "/t1";
        const Run r = zmpctl({"experiment", "table1", "--steps", "2", "--controller", "none",
                              "--gait", "human", "--output", out, "--json"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o["experiment"].toString(), QStringLiteral("table1"));
        QCOMPARE(o["gait"].toString(), QStringLiteral("human"));
        QCOMPARE(o["seeds"].toArray(), QJsonArray{1});
        QVERIFY(!o["software_version"].toString().isEmpty());
        QCOMPARE(o["paper"].toObject()["alpha_e"].toDouble(), 0.125);
        const QJsonArray rows = o["rows"].toArray();
        QCOMPARE(rows.size(), 2);
        // One progress line per walk on stderr.
        QCOMPARE(r.err.count(QStringLiteral("zmpctl experiment table1: [")), 2);
        std::vector<std::pair<double, double>> points;
        for (const auto& value : rows) {
            const QJsonObject row = value.toObject();
            const QJsonObject walk = row["per_walk"].toArray().at(0).toObject();
            QCOMPARE(walk["ended"].toString(), QStringLiteral("walked"));
            const QString session = walk["session"].toString();
            QVERIFY2(QFile::exists(session), qPrintable(session));
            const auto [alpha, h] = alphaH(exportSession(ZMPCTL_PATH, session, dir.path()), 0.047);
            QVERIFY(std::abs(walk["alpha_e"].toDouble() - alpha) < 1e-9);
            QVERIFY(std::abs(walk["h_e"].toDouble() - h) < 1e-9);
            QVERIFY2(h > 0 && h <= 1, qPrintable(QString::number(h))); // the CoP is on the sole
            QCOMPARE(row["h_e"].toObject()["mean"].toDouble(), walk["h_e"].toDouble());
            points.emplace_back(row["swing_time_s"].toDouble(), h);
        }
        QCOMPARE(points[0].first, 1.8);
        QCOMPARE(points[1].first, 2.4);
        // Eq. 11's line through the two points.
        const double slope = (points[1].second - points[0].second) / (2.4 - 1.8);
        const QJsonObject law = o["h_law"].toObject();
        QVERIFY(std::abs(law["slope_per_s"].toDouble() - slope) < 1e-9);
        QVERIFY(std::abs(law["intercept"].toDouble() - (points[0].second - slope * 1.8)) < 1e-9);
        QCOMPARE(QDir(out).entryList({"*.db"}).size(), 2);

        // Run again into the same folder: refused, the sessions kept as they were.
        const QString first =
            rows.at(0).toObject()["per_walk"].toArray().at(0).toObject()["session"].toString();
        const QByteArray before = [&] {
            QFile f(first);
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        }();
        const Run again = zmpctl(
            {"experiment", "table1", "--steps", "2", "--controller", "none", "--output", out});
        QCOMPARE(again.exitCode, 5);
        QVERIFY2(again.err.contains(first), qPrintable(again.err));
        QFile f(first);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), before);
    }

    void table2MatchesItsSessions() {
        QTemporaryDir dir;
        const QString out = dir.path() + "/t2";
        const Run r = zmpctl({"experiment", "table2", "--steps", "1", "--controllers", "svr,none",
                              "--output", out, "--json"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QJsonObject o = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(o["experiment"].toString(), QStringLiteral("table2"));
        const QJsonArray rows = o["rows"].toArray();
        QCOMPARE(rows.size(), 2 * 2 * 3); // gaits × controllers × references
        QCOMPARE(r.err.count(QStringLiteral("zmpctl experiment table2: [")), 12);
        QCOMPARE(QDir(out).entryList({"*.db"}).size(), 12);
        int paperCells = 0;
        for (const auto& value : rows) {
            const QJsonObject row = value.toObject();
            const QJsonObject walk = row["per_walk"].toArray().at(0).toObject();
            // The paper's values stand beside the SVR's cells only (its Table 2 is the SVR's).
            if (row["controller"].toString() == "svr") {
                QVERIFY(row["paper"].isObject());
                ++paperCells;
            } else {
                QVERIFY(row["paper"].isNull());
            }
            if (walk["ended"].toString() != "walked") {
                QCOMPARE(row["walked"].toInt(), 0); // not in the means
                continue;
            }
            const auto [xn, nm] =
                indexes(exportSession(ZMPCTL_PATH, walk["session"].toString(), dir.path()), 0.047);
            QVERIFY2(
                std::abs(row["xn_rms"].toObject()["mean"].toDouble() - xn) < 1e-9,
                qPrintable(
                    QString("%1 vs %2").arg(row["xn_rms"].toObject()["mean"].toDouble()).arg(xn)));
            QVERIFY(std::abs(row["nm_rms_deg"].toObject()["mean"].toDouble() - nm) < 1e-9);
        }
        QCOMPARE(paperCells, 6);
        QCOMPARE(o["order"].toArray().size(), 4);
    }

    void badCommandLinesExit2NamingWhat_data() {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("message");
        QTest::newRow("gait") << QStringList{"walk", "--simulate", "--gait", "robotic"}
                              << "--gait: 'robotic' is neither designed nor human";
        QTest::newRow("experiment gait")
            << QStringList{"experiment", "table1", "--gait", "robotic"} << "--gait: 'robotic'";
        QTest::newRow("controllers")
            << QStringList{"experiment", "table2", "--controllers", "svr,lqr"}
            << "--controllers: 'lqr' is none of svr, pd, none, com";
        QTest::newRow("controllers twice")
            << QStringList{"experiment", "table2", "--controllers", "pd,pd"}
            << "--controllers: name each of svr, pd, none, com at most once";
        QTest::newRow("swing times")
            << QStringList{"experiment", "table1", "--swing-times", "1.8,x"}
            << "--swing-times: 'x' is not a swing time";
        QTest::newRow("subcommand")
            << QStringList{"experiment", "table3"} << "unknown subcommand 'table3'";
        QTest::newRow("no subcommand") << QStringList{"experiment"}
                                       << "missing the subcommand (table1, table2, sweep, figures)";
    }
    void badCommandLinesExit2NamingWhat() {
        QFETCH(QStringList, arguments);
        QFETCH(QString, message);
        const Run r = zmpctl(arguments, 60000);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
    }

    void sigintStopsTheBatch() {
        QTemporaryDir dir;
        const QString out = dir.path() + "/int";
        QProcess p;
        p.start(QStringLiteral(ZMPCTL_PATH),
                {"experiment", "table2", "--steps", "1", "--controllers", "none", "--output", out});
        QVERIFY(p.waitForStarted());
        // After the first walk's progress line, Ctrl-C: the walk under way is interrupted.
        QString err;
        QTRY_VERIFY_WITH_TIMEOUT(
            (err += QString::fromUtf8(p.readAllStandardError()), err.contains("[1/6]")), 300000);
        ::kill(static_cast<pid_t>(p.processId()), SIGINT);
        QVERIFY(p.waitForFinished(120000));
        err += QString::fromUtf8(p.readAllStandardError());
        QCOMPARE(p.exitCode(), 130);
        QVERIFY2(!err.contains("[6/6]"), qPrintable(err));
        // Every session it started is closed and readable.
        const QStringList sessions = QDir(out).entryList({"*.db"});
        QVERIFY(sessions.size() >= 1 && sessions.size() < 6);
        for (const QString& s : sessions) {
            const Run info = zmpctl({"session", "info", out + "/" + s}, 60000);
            QVERIFY2(info.exitCode == 0, qPrintable(info.err));
        }
    }
};

QTEST_GUILESS_MAIN(TestZmpctlExperiment)
#include "tst_ZmpctlExperiment.moc"
