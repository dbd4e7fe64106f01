// zmpctl svr train --from-session on walks recorded by the real simulator under the PD
// teacher (`zmpctl walk --simulate --controller pd --record`): the rows are the recorded e, Δe
// and correction of every walking sample, in the sessions' order (oracle: `zmpctl session
// export`'s CSV, read here); training on them gives the very model `--input` gives on the same
// rows; the sidecar holds the rows' SHA-256 and the sessions relative to the model; a walk
// without the teacher, a file that is no session and an output over a session are refused.
#include "tst_ProgramRun.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

namespace {

using Run = zmp::test::ProgramRun;
using zmp::test::zmpctl;

QByteArray bytes(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

QMap<QString, QString> sidecar(const QString& path) {
    QMap<QString, QString> keys;
    for (const QByteArray& line : bytes(path).split('\n')) {
        const qsizetype eq = line.indexOf('=');
        if (eq > 0) {
            keys.insert(QString::fromUtf8(line.left(eq)), QString::fromUtf8(line.mid(eq + 1)));
        }
    }
    return keys;
}

// The walking rows of session export's CSV (state 3 walking or 4 stopping): e, Δe, and the
// correction in radians (exported in degrees).
QList<QList<double>> exportedRows(const QByteArray& csv) {
    const QList<QByteArray> lines = csv.split('\n');
    const QList<QByteArray> header = lines.value(0).split(',');
    const auto state = header.indexOf("state");
    const QList<qsizetype> wanted{header.indexOf("error_m"), header.indexOf("delta_error_m"),
                                  header.indexOf("correction_deg")};
    QList<QList<double>> rows;
    for (qsizetype i = 1; i < lines.size(); ++i) {
        const QList<QByteArray> cells = lines[i].split(',');
        if (cells.size() != header.size()) {
            continue;
        }
        const QByteArray s = cells[state];
        if (s != "walking" && s != "stopping" && s != "3" && s != "4") {
            continue;
        }
        QList<double> row;
        for (const qsizetype c : wanted) {
            row << cells[c].toDouble();
        }
        row[2] *= M_PI / 180.0; // the export writes degrees
        rows << row;
    }
    return rows;
}

QList<QList<double>> csvRows(const QByteArray& csv) {
    QList<QList<double>> rows;
    const QList<QByteArray> lines = csv.split('\n');
    for (qsizetype i = 1; i < lines.size(); ++i) {
        if (lines[i].isEmpty()) {
            continue;
        }
        QList<double> row;
        for (const QByteArray& cell : lines[i].split(',')) {
            row << cell.toDouble();
        }
        rows << row;
    }
    return rows;
}

} // namespace

class TestSvrFromSession : public QObject {
    Q_OBJECT

    QTemporaryDir dir_;
    QStringList walks_;
    QString none_;

    QString path(const QString& name) const { return dir_.filePath(name); }

private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        QDir(dir_.path()).mkpath("walks");
        QDir(dir_.path()).mkpath("models");
        for (const QString& swing : {QStringLiteral("1.6"), QStringLiteral("2.0")}) {
            const QString db = path("walks/pd-" + swing + ".db");
            const Run r = zmpctl({"walk", "--simulate", "--steps", "2", "--swing-time", swing,
                                  "--controller", "pd", "--record", db, "--json"});
            QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.outText()));
            walks_ << db;
        }
        none_ = path("walks/none.db");
        const Run r = zmpctl({"walk", "--simulate", "--steps", "1", "--controller", "none",
                              "--record", none_, "--json"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.outText()));
    }

    void rowsAreTheRecordedTeacherAndTrainAsInput() {
        const QString model = path("models/from-sessions.svr");
        const QString rows = path("models/rows.csv");
        const Run r = zmpctl({"svr", "train", "--from-session", walks_[0], walks_[1], "--output",
                              model, "--save-rows", rows, "--json"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));

        QList<QList<double>> expected;
        QList<int> perSession;
        for (const QString& walk : walks_) {
            const Run exported = zmpctl({"session", "export", walk});
            QCOMPARE(exported.exitCode, 0);
            const auto these = exportedRows(exported.out);
            QVERIFY(these.size() > 100);
            perSession << static_cast<int>(these.size());
            expected += these;
        }
        const QByteArray saved = bytes(rows);
        QVERIFY(saved.startsWith("e_m,de_m,correction_rad\n"));
        const auto got = csvRows(saved);
        QCOMPARE(got.size(), expected.size());
        for (qsizetype i = 0; i < got.size(); ++i) {
            for (int k = 0; k < 3; ++k) {
                QVERIFY2(qAbs(got[i][k] - expected[i][k]) <=
                             1e-15 * qMax(1.0, qAbs(expected[i][k])),
                         qPrintable(QStringLiteral("row %1 column %2").arg(i).arg(k)));
            }
        }
        QCOMPARE(QJsonDocument::fromJson(r.out).object()["rows"].toInt(),
                 static_cast<int>(expected.size()));

        const auto meta = sidecar(model + ".meta");
        QCOMPARE(meta["training.sha256"],
                 QString::fromLatin1(
                     QCryptographicHash::hash(saved, QCryptographicHash::Sha256).toHex()));
        QCOMPARE(meta["training.source"], QStringLiteral("sessions"));
        QCOMPARE(meta["training.file.1"], QStringLiteral("../walks/pd-1.6.db"));
        QCOMPARE(meta["training.file.2"], QStringLiteral("../walks/pd-2.0.db"));
        QCOMPARE(meta["training.file.1.rows"], QString::number(perSession[0]));
        QCOMPARE(meta["training.file.2.rows"], QString::number(perSession[1]));
        QCOMPARE(meta["training.rows"], QString::number(expected.size()));

        // The same rows through --input: the same model, to the byte.
        const QString again = path("models/from-csv.svr");
        const Run csv = zmpctl({"svr", "train", "--input", rows, "--output", again, "--quiet"});
        QVERIFY2(csv.exitCode == 0, qPrintable(csv.err));
        QCOMPARE(bytes(again), bytes(model));
        QCOMPARE(bytes(again + ".scale"), bytes(model + ".scale"));
        QCOMPARE(sidecar(again + ".meta")["training.sha256"], meta["training.sha256"]);
    }

    void refusesAWalkWithoutTheTeacher() {
        const Run r = zmpctl({"svr", "train", "--from-session", walks_[0], none_, "--output",
                              path("models/mixed.svr")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("none.db") && r.err.contains("no walk under the PD teacher") &&
                     r.err.contains("controller none"),
                 qPrintable(r.err));
        QVERIFY(!QFile::exists(path("models/mixed.svr")));
    }

    void refusesWhatIsNoSession() {
        const QString text = path("walks/notes.txt");
        QFile f(text);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("not a session\n");
        f.close();
        const Run r =
            zmpctl({"svr", "train", "--from-session", text, "--output", path("models/x.svr")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("notes.txt"), qPrintable(r.err));
        const Run missing = zmpctl({"svr", "train", "--from-session", path("walks/gone.db"),
                                    "--output", path("models/x.svr")});
        QVERIFY2(missing.exitCode == 2 || missing.exitCode == 5, qPrintable(missing.err));
    }

    void neverWritesOverASession() {
        const QByteArray before = bytes(walks_[0]);
        const Run r = zmpctl({"svr", "train", "--from-session", walks_[0], "--output", walks_[0]});
        QCOMPARE(r.exitCode, 2);
        QCOMPARE(bytes(walks_[0]), before);
        const Run rows = zmpctl({"svr", "train", "--from-session", walks_[0], "--output",
                                 path("models/y.svr"), "--save-rows", walks_[0]});
        QCOMPARE(rows.exitCode, 2);
        QCOMPARE(bytes(walks_[0]), before);
    }

    void refusesMixedInputs() {
        const Run both = zmpctl({"svr", "train", "--input", "a.csv", "--from-session", walks_[0],
                                 "--output", path("models/z.svr")});
        QCOMPARE(both.exitCode, 2);
        const Run stray = zmpctl(
            {"svr", "train", "--input", "a.csv", walks_[0], "--output", path("models/z.svr")});
        QCOMPARE(stray.exitCode, 2);
        QVERIFY2(stray.err.contains("after --from-session"), qPrintable(stray.err));
        const Run neither = zmpctl({"svr", "train", "--output", path("models/z.svr")});
        QCOMPARE(neither.exitCode, 2);
        QVERIFY2(neither.err.contains("--from-session"), qPrintable(neither.err));
    }
};

QTEST_MAIN(TestSvrFromSession)
#include "tst_SvrFromSession.moc"
