// zmpctl svr train --from-session on walks recorded by the real simulator under the PD
// teacher (`zmpctl walk --simulate --controller pd --record`): the rows are the recorded e, Δe
// and correction of every walking sample, in the sessions' order (oracle: `zmpctl session
// export`'s CSV, read here); training on them gives the very model `--input` gives on the same
// rows; the sidecar holds the rows' SHA-256 and the sessions relative to the model; a walk
// without the teacher, a file that is no session and an output over a session are refused; the
// CoM-state teacher's walks give rows of the CoM's error.
#include "tst_ProgramRun.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <sqlite3.h>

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

// The walking rows of session export's CSV (state 3 walking or 4 stopping): the error and its
// change (the ZMP's: error_m, delta_error_m; or the CoM's) and the correction in radians
// (exported in degrees).
QList<QList<double>> exportedRows(const QByteArray& csv, const QByteArray& error = "error_m",
                                  const QByteArray& change = "delta_error_m") {
    const QList<QByteArray> lines = csv.split('\n');
    const QList<QByteArray> header = lines.value(0).split(',');
    const auto state = header.indexOf("state");
    const QList<qsizetype> wanted{header.indexOf(error), header.indexOf(change),
                                  header.indexOf("correction_deg")};
    if (wanted.contains(-1)) {
        return {};
    }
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

// "" when the rows agree to 1e-15 (relative above 1), else where they do not.
QString sameRows(const QList<QList<double>>& got, const QList<QList<double>>& expected) {
    if (got.size() != expected.size()) {
        return QStringLiteral("%1 rows, expected %2").arg(got.size()).arg(expected.size());
    }
    for (qsizetype i = 0; i < got.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
            if (!(qAbs(got[i][k] - expected[i][k]) <= 1e-15 * qMax(1.0, qAbs(expected[i][k])))) {
                return QStringLiteral("row %1 column %2").arg(i).arg(k);
            }
        }
    }
    return {};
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
        QVERIFY2(sameRows(got, expected).isEmpty(), qPrintable(sameRows(got, expected)));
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
        QVERIFY2(r.err.contains("none.db") &&
                     r.err.contains("no walk under a teacher (pd or com)") &&
                     r.err.contains("controller none"),
                 qPrintable(r.err));
        QVERIFY(!QFile::exists(path("models/mixed.svr")));
    }

    // The CoM-state teacher (--controller com): its rows are the recorded CoM error and its
    // change (schema 3's com_error_m, delta_com_error_m) -> the correction; the model says so in
    // its sidecar and `svr predict` reads the CoM's columns with it and refuses the ZMP's. The
    // recorded change is the error's difference over consecutive periods through a first-order
    // low-pass of 45 ms (an identity checked here), and training on the PD's and the com
    // teacher's walks at once is refused.
    void comTeacherRowsAreTheRecordedCoMError() {
        const QString walk = path("walks/com.db");
        const Run r = zmpctl({"walk", "--simulate", "--steps", "2", "--controller", "com",
                              "--record", walk, "--json"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err + r.outText()));
        const Run exported = zmpctl({"session", "export", walk});
        QCOMPARE(exported.exitCode, 0);
        const auto expected = exportedRows(exported.out, "com_error_m", "delta_com_error_m");
        QVERIFY(expected.size() > 100);
        // The recorded change is the error's difference over consecutive periods (the walking
        // rows are), low-passed: f_i = a f_(i-1) + (1 - a)(x_i - x_(i-1)), a = exp(-10 ms / 45 ms).
        const double a = std::exp(-0.01 / 0.045);
        double moved = 0;
        double changed = 0;
        for (qsizetype i = 1; i < expected.size(); ++i) {
            const double filtered =
                a * expected[i - 1][1] + (1 - a) * (expected[i][0] - expected[i - 1][0]);
            QVERIFY2(qAbs(expected[i][1] - filtered) <= 1e-12,
                     qPrintable(QStringLiteral("row %1: %2, not %3")
                                    .arg(i)
                                    .arg(expected[i][1], 0, 'g', 17)
                                    .arg(filtered, 0, 'g', 17)));
            moved = qMax(moved, qAbs(expected[i][0]));
            changed = qMax(changed, qAbs(expected[i][1]));
        }
        QVERIFY(moved > 1e-4 && changed > 1e-6); // recorded, not zeros

        const QString model = path("models/com.svr");
        const QString rows = path("models/com-rows.csv");
        const Run train = zmpctl({"svr", "train", "--from-session", walk, "--output", model,
                                  "--save-rows", rows, "--quiet"});
        QVERIFY2(train.exitCode == 0, qPrintable(train.err));
        const QByteArray saved = bytes(rows);
        QVERIFY(saved.startsWith("com_e_m,com_de_m,correction_rad\n"));
        const auto got = csvRows(saved);
        QVERIFY2(sameRows(got, expected).isEmpty(), qPrintable(sameRows(got, expected)));
        const auto meta = sidecar(model + ".meta");
        QCOMPARE(meta["feature.1"], QStringLiteral("com_e_m"));
        QCOMPARE(meta["feature.2"], QStringLiteral("com_de_m"));

        const Run predicted = zmpctl({"svr", "predict", "--model", model, "--input", rows});
        QVERIFY2(predicted.exitCode == 0, qPrintable(predicted.err));
        QVERIFY(predicted.out.startsWith("com_e_m,com_de_m,correction_rad\n"));
        QCOMPARE(csvRows(predicted.out).size(), got.size());
        const QString zmpRows = path("models/zmp-rows.csv");
        QVERIFY(zmpctl({"svr", "train", "--from-session", walks_[0], "--output",
                        path("models/pd-only.svr"), "--save-rows", zmpRows, "--quiet"})
                    .exitCode == 0);
        const Run wrong = zmpctl({"svr", "predict", "--model", model, "--input", zmpRows});
        QCOMPARE(wrong.exitCode, 2);
        QVERIFY2(wrong.err.contains("com_e_m") && wrong.err.contains("e_m, de_m"),
                 qPrintable(wrong.err));

        const Run mixed = zmpctl({"svr", "train", "--from-session", walks_[0], walk, "--output",
                                  path("models/both.svr")});
        QCOMPARE(mixed.exitCode, 2);
        QVERIFY2(mixed.err.contains("com.db") && mixed.err.contains("one teacher"),
                 qPrintable(mixed.err));
        QVERIFY(!QFile::exists(path("models/both.svr")));

        // The same walk as a file of schema 2, which kept no CoM error: refused, saying so,
        // rather than trained on zeros.
        const QString old = path("walks/com-schema2.db");
        QVERIFY(QFile::copy(walk, old));
        sqlite3* db = nullptr;
        QCOMPARE(sqlite3_open(old.toUtf8().constData(), &db), SQLITE_OK);
        const int dropped = sqlite3_exec(db,
                                         "ALTER TABLE samples DROP COLUMN com_error_m; "
                                         "ALTER TABLE samples DROP COLUMN delta_com_error_m; "
                                         "PRAGMA user_version = 2",
                                         nullptr, nullptr, nullptr);
        sqlite3_close(db);
        QCOMPARE(dropped, SQLITE_OK);
        const Run refused =
            zmpctl({"svr", "train", "--from-session", old, "--output", path("models/schema2.svr")});
        QCOMPARE(refused.exitCode, 2);
        QVERIFY2(refused.err.contains("com-schema2.db") && refused.err.contains("schema 2") &&
                     refused.err.contains("no CoM error"),
                 qPrintable(refused.err));
        QVERIFY(!QFile::exists(path("models/schema2.svr")));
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
