// Choosing the gait in the console's window (issue 8), on the real built-in simulator
// (lock-step), offscreen: the sample gait file taken while standing is shown as the gait in use
// and recorded as an event; a malformed file and a change mid-walk are refused, in the event log
// and the status bar, and the gait in use stays.
#include "ConsoleSession.h"
#include "MainWindow.h"

#include "robot/DescriptionLoader.h"
#include "tst_ConsoleWindow.h"
#include "tst_GaitFileSamples.h"

#include <QFile>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

using namespace zmp;
using test::simulated;
using test::stateText;

namespace {

QString gaitShown(QWidget& w) {
    return w.findChild<QLabel*>(QStringLiteral("gaitLabel"))->text();
}
QString eventLog(QWidget& w) {
    return w.findChild<QPlainTextEdit*>(QStringLiteral("eventLog"))->toPlainText();
}

} // namespace

class TestConsoleGait : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void sampleFileIsTakenAndShown() {
        app::ConsoleSession session(robot::paperRobot(), simulated());
        app::MainWindow window(session);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCOMPARE(gaitShown(window), QStringLiteral("designed"));

        session.chooseGait(test::kGaitSample);
        QTRY_COMPARE_WITH_TIMEOUT(gaitShown(window),
                                  QStringLiteral("recorded gait from ") + test::kGaitSample, 5000);
        QTRY_VERIFY_WITH_TIMEOUT(
            eventLog(window).contains(QStringLiteral("gait: recorded, from ") + test::kGaitSample),
            5000);
        QCOMPARE(session.gaitDescription(), gaitShown(window));

        // Back to the designed gait with the window's own button.
        QTest::mouseClick(window.findChild<QPushButton*>(QStringLiteral("designedGaitButton")),
                          Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(gaitShown(window), QStringLiteral("designed"), 5000);
    }

    void malformedFileIsRefusedWithItsLine() {
        QTemporaryDir dir;
        const QString path = zmp::test::malformedGaitFile(dir);

        app::ConsoleSession session(robot::paperRobot(), simulated());
        app::MainWindow window(session);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        session.chooseGait(path);
        const QString message = path + test::kMalformedGaitMessage;
        QTRY_VERIFY_WITH_TIMEOUT(eventLog(window).contains(message), 5000);
        QVERIFY2(window.statusBar()->currentMessage().contains(message),
                 qPrintable(window.statusBar()->currentMessage()));
        QCOMPARE(gaitShown(window), QStringLiteral("designed"));
        QCOMPARE(session.gaitDescription(), QStringLiteral("designed"));
    }

    void changeMidWalkIsRefusedAndTheGaitStays() {
        app::ConsoleSession session(robot::paperRobot(), simulated());
        app::MainWindow window(session);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        session.connectLink();
        QTRY_COMPARE_WITH_TIMEOUT(stateText(window), QStringLiteral("Connected"), 5000);
        session.stand();
        QTRY_COMPARE_WITH_TIMEOUT(stateText(window), QStringLiteral("Standing"), 5000);
        session.walk(0); // until stopped: it begins once the standing posture is reached
        QTRY_COMPARE_WITH_TIMEOUT(stateText(window), QStringLiteral("Walking"), 10000);
        QVERIFY(!window.findChild<QPushButton*>(QStringLiteral("gaitFileButton"))->isEnabled());

        session.chooseGait(test::kGaitSample);
        QTRY_VERIFY_WITH_TIMEOUT(window.statusBar()->currentMessage().contains(
                                     QStringLiteral("a gait is changed only between walks")),
                                 5000);
        QVERIFY(eventLog(window).contains(QStringLiteral("a gait is changed only between walks")));
        QCOMPARE(gaitShown(window), QStringLiteral("designed"));
        QCOMPARE(session.gaitDescription(), QStringLiteral("designed"));
        session.emergencyStop();
        QTRY_COMPARE_WITH_TIMEOUT(stateText(window), QStringLiteral("Holding"), 5000);
    }
};

QTEST_MAIN(TestConsoleGait)
#include "tst_ConsoleGait.moc"
