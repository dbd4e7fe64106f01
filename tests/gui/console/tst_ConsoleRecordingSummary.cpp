// A console session's recording says how it ended and what gait it walked, as zmpctl walk's
// recordings do (finding 15: the session browser listed every console recording Ended
// "unknown", Gait "–"). On the real built-in simulator (lock-step): a session that takes the
// sample gait file, walks one step and is then finished as quitting finishes it (main.cpp: the
// event loop ends, ConsoleSession::finish) is listed by session::listSessions (what the browser
// and `zmpctl session list` read) as walked, with the gait file and its SHA-256, one step or
// more, and its reference; a session that never walked is listed no_walk, gait designed. The
// oracle: the gait file's SHA-256 computed here, the walk's outcome from walkFinished.
#include "ConsoleSession.h"

#include "loop/WalkOutcome.h"
#include "robot/DescriptionLoader.h"
#include "session/SessionCatalog.h"
#include "tst_ConsoleWindow.h"
#include "tst_GaitFileSamples.h"
#include "tst_StandingConsole.h"

#include <QCryptographicHash>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace zmp;

namespace {

app::ConsoleOptions recordedInto(const QString& path) {
    app::ConsoleOptions o = test::simulated(true);
    o.recordPath = path;
    return o;
}

session::CatalogEntry entryOf(const QTemporaryDir& dir, const QString& name) {
    for (auto& e : session::listSessions(dir.path().toStdString())) {
        if (QString::fromStdString(e.file).endsWith(QLatin1Char('/') + name)) {
            return e;
        }
    }
    return {};
}

QString sha256Of(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        return {};
    }
    return QString::fromLatin1(
        QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256).toHex());
}

} // namespace

class TestConsoleRecordingSummary : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aWalkOfAGaitFileIsListedWalkedWithItsGait() {
        QTemporaryDir dir;
        const QString path = dir.filePath("console.db");
        {
            app::ConsoleSession session(robot::paperRobot(), recordedInto(path));
            QCOMPARE(session.recordingPath(), path);
            QSignalSpy gait(session.loop(), &loop::BalanceLoop::gaitChanged);
            session.chooseGait(test::kGaitSample);
            QTRY_VERIFY_WITH_TIMEOUT(!gait.isEmpty(),
                                     test::kStepTimeout_ms); // on the loop's thread
            QString outcome;
            QObject::connect(&session, &app::ConsoleSession::walkFinished,
                             [&outcome](const loop::WalkResult& r) {
                                 outcome =
                                     QString::fromLatin1(loop::machineName(r.ended().outcome));
                             });
            loop::WalkRunSettings settings;
            settings.steps = 1;
            QVERIFY(session.startWalk(settings) != nullptr); // connects, stands, walks
            QTRY_VERIFY_WITH_TIMEOUT(!outcome.isEmpty(), 4 * test::kStepTimeout_ms);
            QCOMPARE(outcome, QStringLiteral("walked"));
            QString error;
            QVERIFY2(session.finish(&error), qPrintable(error)); // as quitting does
        }
        const session::CatalogEntry e = entryOf(dir, "console.db");
        QVERIFY2(e.readable(), e.problem.c_str());
        QVERIFY(e.closed);
        QVERIFY(e.summary.has_value());
        QCOMPARE(session::endingOf(e), std::string("walked"));
        QCOMPARE(
            QString::fromStdString(e.summary->gait),
            QStringLiteral("%1 (sha256 %2)").arg(test::kGaitSample, sha256Of(test::kGaitSample)));
        QVERIFY2(e.summary->steps >= 1, std::to_string(e.summary->steps).c_str());
        QCOMPARE(QString::fromStdString(e.summary->reference), QStringLiteral("proposed"));
    }

    void aSessionThatNeverWalkedIsListedSo() {
        QTemporaryDir dir;
        const QString path = dir.filePath("idle.db");
        {
            app::ConsoleSession session(robot::paperRobot(), recordedInto(path));
            QString error;
            QVERIFY2(session.finish(&error), qPrintable(error));
        }
        const session::CatalogEntry e = entryOf(dir, "idle.db");
        QVERIFY2(e.readable(), e.problem.c_str());
        QVERIFY(e.summary.has_value());
        QCOMPARE(session::endingOf(e), std::string("no_walk"));
        QCOMPARE(e.summary->gait, std::string("designed"));
        QCOMPARE(e.summary->steps, std::uint64_t{0});
    }
};

QTEST_MAIN(TestConsoleRecordingSummary)
#include "tst_ConsoleRecordingSummary.moc"
