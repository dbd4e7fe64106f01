// `zmpctl session info | export | metrics` on session files written by the recorder's writer:
// the figures against analytic values, the CSV's shape, and the exit codes for bad files.
#include "session/SessionReader.h"
#include "session/SessionSchema.h"
#include "session/SessionWriter.h"

#include "tst_ProgramRun.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <numbers>
#include <sqlite3.h>

using namespace zmp::session;

namespace {

constexpr double kPi = std::numbers::pi;
// Four steps of 100 samples; step i's ZMP error is constant, its torso angle a cosine of
// amplitude kTheta_deg[i] over whole periods (RMS = amplitude / sqrt 2).
constexpr double kError_m[] = {0.0047, -0.0094, 0.00235, 0.0141};
constexpr double kTheta_deg[] = {2.0, 4.0, 6.0, 8.0};
constexpr int kPerStep = 100;
constexpr int kStanding = 30; // before the walk; they must not count
constexpr int kEvents = 3;

LoopSample sampleAt(std::uint64_t period, LoopState state, int step, double error,
                    double theta_rad) {
    LoopSample s;
    s.period = period;
    s.arrival_ns = 5'000'000'000 + static_cast<std::int64_t>(period) * 10'000'000;
    s.state = state;
    s.step = step;
    s.xZmpRef_m = 0.01;
    s.xZmp_m = 0.01 + error;
    s.thetaTorso_rad = theta_rad;
    return s;
}

void writeWalk(const QString& path, const std::map<std::string, std::string>& values = {},
               const std::string& ended = {}) {
    SessionMetadata m;
    m.robotId = "sim-1";
    m.values = values;
    SessionWriter writer(path.toStdString(), m);
    std::vector<LoopSample> samples;
    std::uint64_t period = 0;
    for (int j = 0; j < kStanding; ++j) {
        samples.push_back(sampleAt(period++, LoopState::Standing, 0, 0.03, 0.5));
    }
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < kPerStep; ++j) {
            const double theta = kTheta_deg[i] * kPi / 180 * std::cos(2 * kPi * j / kPerStep);
            samples.push_back(sampleAt(period++, LoopState::Walking, i + 1, kError_m[i], theta));
        }
    }
    samples.push_back(sampleAt(period++, LoopState::Holding, 4, 0.04, 0.2));
    std::vector<SessionEvent> events(kEvents);
    for (int k = 0; k < kEvents; ++k) {
        events[static_cast<std::size_t>(k)].time_ns = 5'000'000'000 + k;
        events[static_cast<std::size_t>(k)].text = "state change " + std::to_string(k);
    }
    writer.write(samples, events);
    writer.close(ended);
}

constexpr int kSampleRows = kStanding + 4 * kPerStep + 1;

void writeBytes(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    if (f.open(QIODevice::WriteOnly)) {
        f.write(bytes);
    }
}

using Run = zmp::test::ProgramRun;

Run zmpctlSession(const QStringList& arguments) {
    return zmp::test::runProgram(QStringLiteral(ZMPCTL_PATH),
                                 QStringList{QStringLiteral("session")} + arguments);
}

QJsonObject json(const Run& r) {
    return QJsonDocument::fromJson(r.out).object();
}

bool near(double a, double b) {
    return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
}

#define QVERIFY_EXIT(run, expectedCode, text)                                                      \
    do {                                                                                           \
        const Run r_ = (run);                                                                      \
        QVERIFY2(r_.exitCode == (expectedCode),                                                    \
                 qPrintable(QString::number(r_.exitCode) + ": " + r_.err));                        \
        QVERIFY2(r_.err.contains(QStringLiteral(text)), qPrintable(r_.err));                       \
    } while (false)

} // namespace

class TestSessionRecorderCli : public QObject {
    Q_OBJECT
private:
    QTemporaryDir dir_;
    QString walk_;
    QString path(const char* name) const { return dir_.filePath(QString::fromLatin1(name)); }

private slots:
    void initTestCase() {
        walk_ = path("walk.db");
        writeWalk(walk_);
    }

    void metricsMatchTheAnalyticIndexes() {
        const Run r = zmpctlSession({"metrics", walk_, "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = json(r);
        const QJsonArray steps = o.value("per_step").toArray();
        QCOMPARE(steps.size(), 4);
        double xn = 0;
        double nm = 0;
        for (int i = 0; i < 4; ++i) {
            const QJsonObject step = steps[i].toObject();
            QCOMPARE(step.value("step").toInt(), i + 1);
            QCOMPARE(step.value("samples").toInt(), kPerStep);
            QVERIFY(near(step.value("xn_rms").toDouble(), std::abs(kError_m[i]) / 0.047));
            QVERIFY(near(step.value("nm_rms").toDouble(), kTheta_deg[i] / std::sqrt(2.0)));
            xn += std::abs(kError_m[i]) / 0.047 / 4;
            nm += kTheta_deg[i] / std::sqrt(2.0) / 4;
        }
        QVERIFY(near(o.value("xn_rms").toDouble(), xn)); // (0.1 + 0.2 + 0.05 + 0.3) / 4
        QVERIFY(near(o.value("nm_rms").toDouble(), nm));
        QCOMPARE(o.value("sensor_x_m").toDouble(), 0.047);
    }

    void metricsTableHasAHeaderAStepARowAndTheWalk() {
        const Run r = zmpctlSession({"metrics", walk_});
        QCOMPARE(r.exitCode, 0);
        const QList<QByteArray> lines = r.out.trimmed().split('\n');
        QCOMPARE(lines.size(), 6);
        QCOMPARE(lines[0], QByteArray("step,samples,xn_rms,nm_rms_deg"));
        QVERIFY(lines[1].startsWith("1,100,"));
        QVERIFY(lines[5].startsWith("walk,400,"));
        QVERIFY(near(lines[5].split(',')[2].toDouble(), (0.1 + 0.2 + 0.05 + 0.3) / 4));
    }

    void metricsTakeXsFromTheSessionOrTheCommandLine() {
        const QString file = path("xs.db");
        writeWalk(file, {{"sensor_x_m", "0.094"}});
        const QJsonObject fromFile = json(zmpctlSession({"metrics", file, "--json"}));
        QVERIFY(near(fromFile.value("xn_rms").toDouble(), (0.1 + 0.2 + 0.05 + 0.3) / 4 / 2));
        const QJsonObject fromOption =
            json(zmpctlSession({"metrics", file, "--json", "--sensor-x", "0.0235"}));
        QVERIFY(near(fromOption.value("xn_rms").toDouble(), (0.1 + 0.2 + 0.05 + 0.3) / 4 * 2));
        const QString bad = path("bad-xs.db");
        writeWalk(bad, {{"sensor_x_m", "wide"}});
        QVERIFY_EXIT(zmpctlSession({"metrics", bad}), 2, "sensor_x_m");
    }

    void metricsOverATimeRange() {
        // Step 2 spans periods 130..229, i.e. 1.3 s .. 2.29 s of session time.
        const QJsonObject o =
            json(zmpctlSession({"metrics", walk_, "--json", "--from", "1.3", "--to", "2.29"}));
        QCOMPARE(o.value("per_step").toArray().size(), 1);
        QVERIFY(near(o.value("xn_rms").toDouble(), 0.2));
    }

    void infoCountsTheSession() {
        const Run r = zmpctlSession({"info", walk_, "--json"});
        QCOMPARE(r.exitCode, 0);
        const QJsonObject o = json(r);
        QCOMPARE(o.value("samples").toInt(), kSampleRows);
        QCOMPARE(o.value("events").toInt(), kEvents);
        QCOMPARE(o.value("steps").toInt(), 4);
        QCOMPARE(o.value("schema_version").toInt(), kSchemaVersion); // as written here
        QCOMPARE(o.value("robot_id").toString(), QStringLiteral("sim-1"));
        QVERIFY(near(o.value("duration_s").toDouble(), (kSampleRows - 1) * 0.01));
        QVERIFY(o.value("metadata").toObject().contains("end_time_utc"));
        const Run text = zmpctlSession({"info", walk_});
        QCOMPARE(text.exitCode, 0);
        QVERIFY(text.out.contains("robot_id           sim-1"));
    }

    void exportWritesARowASample() {
        const Run r = zmpctlSession({"export", walk_});
        QCOMPARE(r.exitCode, 0);
        const QList<QByteArray> lines = r.out.trimmed().split('\n');
        QCOMPARE(lines.size(), kSampleRows + 1);
        QVERIFY(lines[0].startsWith("t_s,period,"));
        QVERIFY(lines[0].contains(",theta_torso_deg,"));
        const QString out = path("export.csv");
        QCOMPARE(zmpctlSession({"export", walk_, "--output", out}).exitCode, 0);
        QFile f(out);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), r.out);
        const Run range = zmpctlSession({"export", walk_, "--from", "0.1", "--to", "0.195"});
        QCOMPARE(range.out.trimmed().split('\n').size(), 1 + 10); // periods 10..19
        const Run events = zmpctlSession({"export", walk_, "--events"});
        QCOMPARE(events.exitCode, 0);
        QCOMPARE(events.out.trimmed().split('\n').size(), 1 + kEvents);
        QVERIFY(events.out.startsWith("t_s,time_ns,period,kind,text\n"));
    }

    void badFilesHaveTheirExitCodes() {
        QVERIFY_EXIT(zmpctlSession({"info", path("missing.db")}), 5, "no such file");
        const QString text = path("text.db");
        QFile f(text);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("not a database at all");
        f.close();
        QVERIFY_EXIT(zmpctlSession({"metrics", text}), 2, "not an SQLite database");
        const QString newer = path("newer.db");
        QVERIFY(QFile::copy(walk_, newer));
        sqlite3* db = nullptr;
        sqlite3_open(newer.toUtf8().constData(), &db);
        sqlite3_exec(db, "PRAGMA user_version = 7", nullptr, nullptr, nullptr);
        sqlite3_close(db);
        QVERIFY_EXIT(zmpctlSession({"info", newer}), 2, "schema version 7");
        const QString cut = path("cut.db");
        QVERIFY(QFile::copy(walk_, cut));
        QVERIFY(QFile::resize(cut, QFileInfo(cut).size() / 2));
        QVERIFY_EXIT(zmpctlSession({"export", cut}), 2, "truncated");
        QVERIFY_EXIT(zmpctlSession({"export", walk_, "--output", path("no-dir/out.csv")}), 5,
                     "no-dir/out.csv: No such file or directory");
    }

    // The summary written at close, listed from the metadata: the analytic indexes of the
    // walk, the parameters in force last, how it ended; the note and markers added after.
    void listShowsEachSessionsSummary() {
        QTemporaryDir folder;
        const QString walked = folder.filePath(QStringLiteral("b-walked.db"));
        writeWalk(walked,
                  {{"gait", "designed"},
                   {"parameters", "{\"reference\":\"kurt\",\"alpha\":0.2,\"h-mode\":\"constant\","
                                  "\"h\":0.5,\"controller\":\"pd\"}"}},
                  "fell");
        writeWalk(folder.filePath(QStringLiteral("a-plain.db")));
        writeBytes(folder.filePath(QStringLiteral("c-text.db")), "not a session");
        writeBytes(folder.filePath(QStringLiteral("notes.txt")), "not listed");
        SessionWriter open(folder.filePath(QStringLiteral("d-open.db")).toStdString(), {});
        QCOMPARE(zmpctlSession({"note", walked, "pushed at 1 s"}).exitCode, 0);
        QCOMPARE(zmpctlSession({"mark", walked, "1.5", "slipped"}).exitCode, 0);

        const Run r = zmpctlSession({"list", folder.path(), "--json"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        const QJsonArray sessions = json(r).value("sessions").toArray();
        QCOMPARE(sessions.size(), 4); // by name; notes.txt is no session file
        const QJsonObject plain = sessions[0].toObject();
        const QJsonObject fell = sessions[1].toObject();
        QCOMPARE(fell.value("file").toString(), walked);
        QCOMPARE(fell.value("ended").toString(), QStringLiteral("fell"));
        QCOMPARE(fell.value("steps").toInt(), 4);
        QVERIFY(near(fell.value("duration_s").toDouble(), (kSampleRows - 1) * 0.01));
        QVERIFY(near(fell.value("xn_rms").toDouble(), (0.1 + 0.2 + 0.05 + 0.3) / 4));
        QVERIFY(
            near(fell.value("nm_rms").toDouble(), (2.0 + 4.0 + 6.0 + 8.0) / 4 / std::sqrt(2.0)));
        QCOMPARE(fell.value("reference").toString(), QStringLiteral("kurt"));
        QCOMPARE(fell.value("alpha").toDouble(), 0.2);
        QCOMPARE(fell.value("h").toDouble(), 0.5);
        QCOMPARE(fell.value("controller").toString(), QStringLiteral("pd"));
        QCOMPARE(fell.value("gait").toString(), QStringLiteral("designed"));
        QCOMPARE(fell.value("robot").toString(), QStringLiteral("sim-1"));
        QCOMPARE(fell.value("note").toString(), QStringLiteral("pushed at 1 s"));
        QVERIFY(!fell.value("start_utc").toString().isEmpty());
        QCOMPARE(plain.value("ended").toString(), QStringLiteral("unknown")); // not told
        QVERIFY(plain.value("reference").isNull());
        const QJsonObject text = sessions[2].toObject();
        QCOMPARE(text.value("schema_version").toInt(), 0);
        QVERIFY(text.value("problem").toString().contains("not an SQLite database"));
        const QJsonObject stillOpen = sessions[3].toObject();
        QCOMPARE(stillOpen.value("ended").toString(), QStringLiteral("not_closed"));
        QVERIFY(stillOpen.value("steps").isNull());

        const Run table = zmpctlSession({"list", folder.path()});
        QCOMPARE(table.exitCode, 0);
        QVERIFY(table.out.startsWith("file "));
        QVERIFY(table.out.contains("b-walked.db"));
        QVERIFY(table.out.contains("pushed at 1 s"));
        QVERIFY_EXIT(zmpctlSession({"list", path("no-such-folder")}), 5, "not a folder");
    }

    // A recording copied without its -wal: read up to its last checkpoint, and said so.
    void aSessionWithoutItsLogIsReadWithAWarning() {
        const QString open = path("recording.db");
        const QString alone = path("recording-alone.db");
        SessionWriter writer(open.toStdString(), {});
        writer.write(std::vector{sampleAt(0, LoopState::Standing, 0, 0, 0)}, {});
        QVERIFY(QFile::copy(open, alone));
        const Run r = zmpctlSession({"info", alone, "--json"});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        QVERIFY2(r.err.contains("warning: ") && r.err.contains("recording-alone.db-wal is missing"),
                 qPrintable(r.err));
        QCOMPARE(json(r).value("samples").toInt(), 0); // the sample was only in the log
    }

    void notesAndMarksHaveTheirExitCodes() {
        const QString file = path("annotated.db");
        writeWalk(file);
        QCOMPARE(zmpctlSession({"mark", file, "0.5", "here"}).exitCode, 0);
        QVERIFY_EXIT(zmpctlSession({"mark", file, "99", "late"}), 2, "outside the session");
        QVERIFY_EXIT(zmpctlSession({"mark", file, "soon", "x"}), 2, "not a number");
        QVERIFY_EXIT(zmpctlSession({"mark", file, "1"}), 2, "missing TEXT");
        QVERIFY_EXIT(zmpctlSession({"note", path("none.db"), "x"}), 5, "no such file");
        QCOMPARE(SessionReader(file.toStdString()).markers().size(), std::size_t{1});
    }

    void usageErrorsExitTwo() {
        QVERIFY_EXIT(zmpctlSession({}), 2, "missing the subcommand");
        QVERIFY_EXIT(zmpctlSession({"replay", walk_}), 2, "unknown subcommand 'replay'");
        QVERIFY_EXIT(zmpctlSession({"info"}), 2, "missing the session FILE");
        QVERIFY_EXIT(zmpctlSession({"info", walk_, "extra"}), 2, "unexpected argument 'extra'");
        QVERIFY_EXIT(zmpctlSession({"export", walk_, "--from", "soon"}), 2, "--from");
        QVERIFY_EXIT(zmpctlSession({"export", walk_, "--from", "3", "--to", "1"}), 2, "--from");
        QVERIFY_EXIT(zmpctlSession({"export", walk_, "--events", "--to", "1"}), 2, "--events");
        const Run help = zmpctlSession({"metrics", "--help"});
        QCOMPARE(help.exitCode, 0);
        QVERIFY(help.out.contains("sensor-x"));
    }
};

QTEST_GUILESS_MAIN(TestSessionRecorderCli)
#include "tst_SessionRecorderCli.moc"
