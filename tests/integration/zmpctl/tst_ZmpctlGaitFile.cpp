// zmpctl walk --gait-file against the real simulator, as a real process: the sample cycle walks
// the paper's 0.07 m / 2 s and 0.12 m / 2.9 s gaits for 4 steps; a malformed file exits 2 naming
// its line and column; a missing one exits 5.
#include "tst_GaitFileSamples.h"

#include "tst_ProgramRun.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

namespace {

using Run = zmp::test::ProgramRun;
using zmp::test::zmpctl;

using zmp::test::kGaitSample;

} // namespace

class TestZmpctlGaitFile : public QObject {
    Q_OBJECT
private slots:
    void sampleWalksFourSteps_data() {
        QTest::addColumn<QString>("stepLength");
        QTest::addColumn<QString>("swingTime");
        // The paper's two gaits (Table 1).
        QTest::newRow("0.07 m, 2 s") << QStringLiteral("0.07") << QStringLiteral("2");
        QTest::newRow("0.12 m, 2.9 s") << QStringLiteral("0.12") << QStringLiteral("2.9");
    }
    void sampleWalksFourSteps() {
        QFETCH(QString, stepLength);
        QFETCH(QString, swingTime);
        const Run r = zmpctl({"walk", "--simulate", "--steps", "4", "--step-length", stepLength,
                              "--swing-time", swingTime, "--gait-file", kGaitSample, "--json"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QJsonObject summary = QJsonDocument::fromJson(r.out).object();
        QCOMPARE(summary["ended"].toString(), QStringLiteral("walked"));
        QCOMPARE(summary["steps_done"].toInt(), 4);
        QCOMPARE(summary["gait"].toString(), kGaitSample);
    }

    void badFileExits2WithLineAndColumn() {
        QTemporaryDir dir;
        const QString path = zmp::test::malformedGaitFile(dir);
        const Run r = zmpctl({"walk", "--simulate", "--gait-file", path});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(path + zmp::test::kMalformedGaitMessage), qPrintable(r.err));
    }

    void missingFileExits5() {
        const Run r = zmpctl({"walk", "--simulate", "--gait-file", "/nonexistent/gait.csv"});
        QCOMPARE(r.exitCode, 5);
        QVERIFY(r.err.contains("/nonexistent/gait.csv"));
    }
};

QTEST_GUILESS_MAIN(TestZmpctlGaitFile)
#include "tst_ZmpctlGaitFile.moc"
