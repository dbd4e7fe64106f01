// zmpctl session rerun (issue 14) on a walk recorded by the real simulator (`zmpctl walk
// --simulate --record`): with the recorded parameters both walks' indexes are the same and every
// sample is reproduced; another reference changes the re-run's indexes and says "open loop";
// --record writes the re-run as a session naming its source, which `session metrics` reads back
// to the re-run's indexes; bad input (the source as the output, an existing output, options
// that exclude each other, values out of range, a file that is not a session) is refused with
// its exit code and the source is left as it was.
#include "tst_ProgramRun.h"
#include "tst_TestFiles.h"

#include <QCryptographicHash>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

namespace {

using Run = zmp::test::ProgramRun;
using zmp::test::zmpctl;

QJsonObject json(const Run& r) {
    return QJsonDocument::fromJson(r.out).object();
}

QByteArray digest(const QString& path) {
    return QCryptographicHash::hash(zmp::test::readTestFile(path), QCryptographicHash::Sha256);
}

} // namespace

class TestSessionRerunCli : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    QString walk_;

    Run rerun(QStringList arguments) {
        arguments.prepend(walk_);
        arguments.prepend(QStringLiteral("rerun"));
        arguments.prepend(QStringLiteral("session"));
        return zmpctl(arguments);
    }

private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        walk_ = dir_.filePath(QStringLiteral("walk.db"));
        const Run r = zmpctl({"walk", "--simulate", "--steps", "2", "--reference", "proposed",
                              "--controller", "pd", "--record", walk_, "--json"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    }

    void theRecordedParametersReproduceTheWalk() {
        const Run r = rerun({"--json"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QJsonObject o = json(r);
        QCOMPARE(o["open_loop"].toBool(), true);
        QVERIFY(o["source"].toString().endsWith(QLatin1String("walk.db")));
        QCOMPARE(o["ended"].toString(), QStringLiteral("walked"));
        QVERIFY(o["samples"].toInteger() > 300);
        QCOMPARE(o["identical_samples"].toInteger(), o["samples"].toInteger());
        QCOMPARE(o["steps_done"].toInt(), 2);
        const QJsonObject recorded = o["recorded"].toObject();
        QCOMPARE(o["xn_rms"].toDouble(), recorded["xn_rms"].toDouble());
        QCOMPARE(o["nm_rms"].toDouble(), recorded["nm_rms"].toDouble());
        QCOMPARE(o["period_source"].toString(), QStringLiteral("the robot's HELLO"));
        // The same as the recording's own metrics.
        const Run metrics = zmpctl({"session", "metrics", walk_, "--json"});
        QCOMPARE(metrics.exitCode, 0);
        QCOMPARE(json(metrics)["xn_rms"].toDouble(), recorded["xn_rms"].toDouble());
        // A walk summary's top-level keys (docs/cli.md), plus source and open_loop.
        for (const char* key : {"ended", "steps_done", "xn_rms", "nm_rms", "per_step", "link",
                                "latency_us", "source", "open_loop"})
            QVERIFY2(o.contains(QLatin1String(key)), key);
    }

    void anotherReferenceIsOpenLoop() {
        const Run base = rerun({"--json"});
        const Run r = rerun({"--reference", "fixed", "--controller", "none", "--json"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QJsonObject o = json(r);
        QCOMPARE(o["parameters"].toObject()["reference"].toString(), QStringLiteral("fixed"));
        QCOMPARE(o["recorded_parameters"].toObject()["reference"].toString(),
                 QStringLiteral("proposed"));
        QVERIFY(o["xn_rms"].toDouble() != json(base)["xn_rms"].toDouble());
        QVERIFY(o["identical_samples"].toInteger() < o["samples"].toInteger());
        const Run text = rerun({"--reference", "kurt"});
        QCOMPARE(text.exitCode, 0);
        QVERIFY(text.outText().startsWith(QLatin1String("open loop:")));
        QVERIFY(text.outText().contains(QLatin1String("XN_RMS")));
        QVERIFY(text.outText().contains(QLatin1String("\"reference\":\"kurt\"")));
        // The H law's slope and intercept go together.
        const Run law = rerun({"--h-slope", "-0.1", "--h-intercept", "0.6", "--json"});
        QVERIFY2(law.exitCode == 0, qPrintable(law.err));
        QCOMPARE(json(law)["parameters"].toObject()["h-mode"].toString(), QStringLiteral("law"));
        QCOMPARE(json(law)["parameters"].toObject()["h-slope"].toDouble(), -0.1);
        const Run constant = rerun({"--h", "0.4", "--json"});
        QVERIFY2(constant.exitCode == 0, qPrintable(constant.err));
        QCOMPARE(json(constant)["parameters"].toObject()["h-mode"].toString(),
                 QStringLiteral("constant"));
    }

    // The CoM-state PD through the same pipeline: its walk re-runs bit for bit, and the PD's
    // walk re-runs open loop with it.
    void theCoMStateControllerReruns() {
        const QString com = dir_.filePath(QStringLiteral("com.db"));
        const Run walked = zmpctl({"walk", "--simulate", "--steps", "2", "--controller", "com",
                                   "--kc", "3.5", "--record", com, "--json"});
        QVERIFY2(walked.exitCode == 0, qPrintable(walked.err));
        const Run same = zmpctl({"session", "rerun", com, "--json"});
        QVERIFY2(same.exitCode == 0, qPrintable(same.err));
        QCOMPARE(json(same)["parameters"].toObject()["controller"].toString(),
                 QStringLiteral("com"));
        QCOMPARE(json(same)["parameters"].toObject()["kc"].toDouble(), 3.5);
        QCOMPARE(json(same)["identical_samples"].toInteger(), json(same)["samples"].toInteger());
        const Run other = rerun({"--controller", "com", "--json"});
        QVERIFY2(other.exitCode == 0, qPrintable(other.err));
        QCOMPARE(json(other)["parameters"].toObject()["controller"].toString(),
                 QStringLiteral("com"));
        QCOMPARE(json(other)["recorded_parameters"].toObject()["controller"].toString(),
                 QStringLiteral("pd"));
        QVERIFY(json(other)["identical_samples"].toInteger() < json(other)["samples"].toInteger());
    }

    void recordsTheRerunAsASessionNamingItsSource() {
        const QString out = dir_.filePath(QStringLiteral("rerun-fixed.db"));
        const QByteArray before = digest(walk_);
        const Run r = rerun({"--reference", "fixed", "--record", out, "--json"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QCOMPARE(digest(walk_), before);
        const Run info = zmpctl({"session", "info", out, "--json"});
        QVERIFY2(info.exitCode == 0, qPrintable(info.err));
        const QJsonObject meta = json(info)["metadata"].toObject();
        QVERIFY(meta["rerun_of"].toString().endsWith(QLatin1String("walk.db")));
        QCOMPARE(meta["open_loop"].toString(), QStringLiteral("true"));
        QCOMPARE(json(info)["samples"].toInteger(), json(r)["samples"].toInteger());
        const Run metrics = zmpctl({"session", "metrics", out, "--json"});
        QCOMPARE(metrics.exitCode, 0);
        QCOMPARE(json(metrics)["xn_rms"].toDouble(), json(r)["xn_rms"].toDouble());
        // Re-running the re-run with its own parameters reproduces it.
        const Run again = zmpctl({"session", "rerun", out, "--json"});
        QVERIFY2(again.exitCode == 0, qPrintable(again.err));
        QCOMPARE(json(again)["identical_samples"].toInteger(), json(again)["samples"].toInteger());

        // Never over an existing session (exit 5), never over the source (exit 2).
        const QByteArray recorded = digest(out);
        QCOMPARE(rerun({"--record", out}).exitCode, 5);
        QCOMPARE(digest(out), recorded);
        const Run self = rerun({"--record", walk_});
        QCOMPARE(self.exitCode, 2);
        QVERIFY(self.err.contains(QLatin1String("never writes over its source")));
        QVERIFY(QFile::link(walk_, dir_.filePath(QStringLiteral("link.db"))));
        QCOMPARE(rerun({"--record", dir_.filePath(QStringLiteral("link.db"))}).exitCode, 2);
        QCOMPARE(rerun({"--record", walk_ + QStringLiteral("-wal")}).exitCode, 2);
        QCOMPARE(digest(walk_), before);
    }

    void badInputIsRefused() {
        const Run both = rerun({"--h", "0.5", "--h-slope", "-0.1"});
        QCOMPARE(both.exitCode, 2);
        QVERIFY(both.err.contains(QLatin1String("exclude each other")));
        const Run alpha = rerun({"--alpha", "7"});
        QCOMPARE(alpha.exitCode, 2);
        QVERIFY(alpha.err.contains(QLatin1String("--alpha")));
        const Run kind = rerun({"--reference", "sideways"});
        QCOMPARE(kind.exitCode, 2);
        QVERIFY(kind.err.contains(QLatin1String("sideways")));
        QCOMPARE(rerun({"--controller", "svr", "--model", dir_.filePath("none.model")}).exitCode,
                 5);
        QCOMPARE(rerun({"--scaling", "x.scale"}).exitCode, 2);
        const QString text =
            zmp::test::writeTestFile(dir_, QStringLiteral("text.db"), "not a session\n");
        const Run notSession = zmpctl({"session", "rerun", text});
        QCOMPARE(notSession.exitCode, 2);
        QVERIFY(notSession.err.contains(QLatin1String("text.db")));
        QCOMPARE(zmpctl({"session", "rerun", dir_.filePath(QStringLiteral("missing.db"))}).exitCode,
                 5);
        QCOMPARE(zmpctl({"session", "rerun"}).exitCode, 2);
    }
};

QTEST_GUILESS_MAIN(TestSessionRerunCli)
#include "tst_SessionRerunCli.moc"
