// The session commands chained as a script chains them, on walks recorded by the real
// simulator (`zmpctl walk --simulate --record`): session export's CSV is estimate's input as it
// is; session estimate gives eqs. 9-10 per session and over all; hlaw --session fits the H law
// through the recorded walks; an H outside [0, 1] is explained, not refused silently. Oracles:
// eqs. 9-10 and the least-squares line computed here from the exported CSV, by hand.
#include "tst_ProgramRun.h"
#include "tst_RecordedWalks.h"
#include "tst_SwingOracle.h"
#include "tst_SwingSession.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace {

using Run = zmp::test::ProgramRun;
using zmp::test::zmpctl;

QJsonObject json(const Run& r) {
    return QJsonDocument::fromJson(r.out).object();
}

using zmp::test::addExport;
using zmp::test::Extremes;

bool close(double a, double b) {
    return std::fabs(a - b) <= 1e-12 * std::max(1.0, std::fabs(b));
}

} // namespace

class TestSessionChain : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    QStringList walks_;                             // recorded walks
    const QList<double> swingTimes_{1.6, 2.0, 2.4}; // one a walk

private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        for (double ts : swingTimes_) {
            const QString db = dir_.filePath(QStringLiteral("walk-%1.db").arg(ts));
            const QString failed =
                zmp::test::recordSimulatedWalk(QStringLiteral(ZMPCTL_PATH), db, ts);
            QVERIFY2(failed.isEmpty(), qPrintable(failed));
            walks_ << db;
        }
    }

    void estimateReadsSessionExportAsItIs() {
        const Run exported = zmpctl({"session", "export", walks_[1]});
        QCOMPARE(exported.exitCode, 0);
        const QString csv = dir_.filePath("walk.csv");
        QFile f(csv);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(exported.out);
        f.close();
        const Run r = zmpctl({"estimate", "--input", csv, "--json"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        Extremes oracle;
        QVERIFY(addExport(exported.out, 0, 0.047, oracle) > 0);
        const QJsonObject o = json(r);
        QVERIFY2(close(o["alpha_e"].toDouble(), oracle.alphaE()), r.out.constData());
        QVERIFY2(close(o["h_e"].toDouble(), oracle.hE()), r.out.constData());
        QCOMPARE(o["steps"].toInt(), static_cast<int>(oracle.byStep.size()));
    }

    void estimateSaysWhichPhaseEncodingsItReads() {
        const QString csv = dir_.filePath("bad-phase.csv");
        QFile f(csv);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("step,phase,x_zmp_m\n1,0,0.01\n1,swing,0.02\n");
        f.close();
        const Run r = zmpctl({"estimate", "--input", csv});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(csv + ":3:") && r.err.contains("'swing'") && r.err.contains("0, 1"),
                 qPrintable(r.err));
    }

    void sessionEstimatePerSessionAndOverAll() {
        Extremes all;
        QList<Extremes> each;
        for (int i = 0; i < walks_.size(); ++i) {
            const Run exported = zmpctl({"session", "export", walks_[i]});
            QCOMPARE(exported.exitCode, 0);
            each.append(Extremes{});
            addExport(exported.out, i, 0.047, all);
            addExport(exported.out, i, 0.047, each.last());
        }
        const Run r =
            zmpctl(QStringList{"session", "estimate", "--sensor-x", "0.047", "--json"} + walks_);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QJsonObject o = json(r);
        QVERIFY2(close(o["alpha_e"].toDouble(), all.alphaE()), r.out.constData());
        QVERIFY2(close(o["h_e"].toDouble(), all.hE()), r.out.constData());
        QCOMPARE(o["steps"].toInt(), static_cast<int>(all.byStep.size()));
        const QJsonArray sessions = o["sessions"].toArray();
        QCOMPARE(sessions.size(), walks_.size());
        for (int i = 0; i < walks_.size(); ++i) {
            const QJsonObject s = sessions[i].toObject();
            QCOMPARE(s["file"].toString(), walks_[i]);
            QVERIFY(close(s["alpha_e"].toDouble(), each[i].alphaE()));
            QVERIFY(close(s["h_e"].toDouble(), each[i].hE()));
            QVERIFY(close(s["swing_time_s"].toDouble(), swingTimes_[i]));
        }
        // The CSV form: a row per session and one over all.
        const Run csv = zmpctl(QStringList{"session", "estimate", "--sensor-x", "0.047"} + walks_);
        QCOMPARE(csv.exitCode, 0);
        const QStringList lines = csv.outText().trimmed().split('\n');
        QCOMPARE(lines.size(), walks_.size() + 2);
        QCOMPARE(lines[0], QStringLiteral("session,alpha_e,h_e,steps,xs_m,swing_time_s"));
        QVERIFY(lines.last().startsWith(QStringLiteral("all,")));
    }

    void hlawFitsTheLineThroughRecordedWalks() {
        // The points by hand: (T_s, H_e) of each walk, H_e from its export.
        std::vector<std::pair<double, double>> points;
        for (int i = 0; i < walks_.size(); ++i) {
            Extremes e;
            addExport(zmpctl({"session", "export", walks_[i]}).out, 0, 0.047, e);
            points.emplace_back(swingTimes_[i], e.hE());
        }
        const zmp::test::Line line = zmp::test::leastSquares(points);
        const double slope = line.slope;
        const double intercept = line.intercept;

        const Run r = zmpctl(QStringList{"hlaw", "--json", "--session"} + walks_);
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QJsonObject o = json(r);
        QVERIFY2(std::fabs(o["slope_per_s"].toDouble() - slope) < 1e-9, r.out.constData());
        QVERIFY2(std::fabs(o["intercept"].toDouble() - intercept) < 1e-9, r.out.constData());
        QCOMPARE(o["points"].toInt(), 3);
        QCOMPARE(o["sessions"].toArray().size(), 3);
        QCOMPARE(o["excluded"].toArray().size(), 0);
    }

    void hlawExplainsAnHOutsideZeroOne() {
        // A point given by hand: refused, saying why.
        const Run given = zmpctl({"hlaw", "--point", "1.8,0.48", "--point", "2.2,1.3"});
        QCOMPARE(given.exitCode, 2);
        QVERIFY2(given.err.contains("point 2") && given.err.contains("left the foot"),
                 qPrintable(given.err));

        // A recorded walk whose ZMP swung beyond +-X_S (H_e = 1.5): left out with the reason,
        // and the line fitted through the others.
        const QString wild = dir_.filePath("wild.db");
        zmp::test::writeSwingSession(wild, 2.2, 1.5); // range 3 X_S: H_e = 1.5
        const Run r = zmpctl({"hlaw", "--json", "--session", walks_[0], walks_[2], wild});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains(wild) && r.err.contains("left out") &&
                     r.err.contains("left the foot"),
                 qPrintable(r.err));
        const QJsonObject o = json(r);
        QCOMPARE(o["points"].toInt(), 2);
        const QJsonArray excluded = o["excluded"].toArray();
        QCOMPARE(excluded.size(), 1);
        QCOMPARE(excluded[0].toObject()["file"].toString(), wild);
        QCOMPARE(excluded[0].toObject()["h_e"].toDouble(), 1.5);

        // With only it and one walk, there is nothing to fit: said, exit 2.
        const Run alone = zmpctl({"hlaw", "--session", walks_[0], wild});
        QCOMPARE(alone.exitCode, 2);
        QVERIFY2(alone.err.contains("fewer than two points"), qPrintable(alone.err));
    }
};

QTEST_GUILESS_MAIN(TestSessionChain)
#include "tst_SessionChain.moc"
