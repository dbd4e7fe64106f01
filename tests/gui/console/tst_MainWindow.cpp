// The console's window on the real built-in simulator (lock-step), offscreen: it opens, shows
// what it is, and its controls drive the balance loop through connect, stand and emergency stop.
#include "ConsoleSession.h"
#include "MainWindow.h"
#include "ScriptedWalk.h"

#include "core/Version.h"
#include "robot/DescriptionLoader.h"
#include "tst_ConsoleWindow.h"
#include "widgets/AboutDialog.h"
#include "widgets/LinkStatusPanel.h"
#include "widgets/LivePlots.h"
#include "widgets/ParameterPanel.h"

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QStandardPaths>
#include <QStatusBar>
#include <QtTest>

using namespace zmp;

using test::button;
using test::simulated;
using test::stateText;

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void titleNamesTheApplicationVersionAndRobot() {
        app::ConsoleSession session(robot::paperRobot(), simulated(false));
        app::MainWindow window(session);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.windowTitle().contains(QStringLiteral("ZMP Console")));
        QVERIFY(window.windowTitle().contains(QString::fromUtf8(kVersion)));
        QVERIFY(window.windowTitle().contains(QStringLiteral("simulated robot")));
        QCOMPARE(stateText(window), QStringLiteral("Disconnected"));
        QVERIFY(!button(window, "walkButton")->isEnabled());
    }

    void aboutBoxShowsTheVersion() {
        app::ConsoleSession session(robot::paperRobot(), simulated(false));
        app::MainWindow window(session);
        window.show();
        auto* about = window.findChild<QAction*>(QStringLiteral("actionAbout"));
        QVERIFY(about);
        about->trigger();
        QDialog* dialog = nullptr;
        QTRY_VERIFY((dialog = window.findChild<widgets::AboutDialog*>()) != nullptr &&
                    dialog->isVisible());
        auto* text = dialog->findChild<QLabel*>(QStringLiteral("aboutText"));
        QVERIFY(text && text->text().contains(QString::fromUtf8(kVersion)));
        QVERIFY(text->text().contains(QStringLiteral("Qwt 6.")));
        dialog->reject();
        QTRY_VERIFY(window.findChild<widgets::AboutDialog*>() == nullptr);
    }

    // --walk N without --exit-after-walk: the scripted walk may end before the session (the
    // window closed mid-walk); the session then drains on without it (the asan preset checks
    // that nothing of it is touched after it is gone). The walk is far longer than the test, on
    // any machine: 1000 steps of 2 s (robot time) cannot end while 20 samples are taken.
    void aScriptedWalkWalksAndMayGoBeforeItsSession() {
        app::ConsoleSession session(robot::paperRobot(), simulated(false));
        {
            app::ScriptedWalk walk(session, 1000, false); // it connects by itself
            QTRY_VERIFY_WITH_TIMEOUT(walk.report().latencySamples() > 20, 20000);
            QVERIFY(!walk.run().isFinished()); // still walking
        }
        const auto before = session.history().size();
        QTRY_VERIFY_WITH_TIMEOUT(session.history().size() > before + 20, 5000);
    }

    void aRecordingThatCannotStartIsSaidInTheWindow() {
        app::ConsoleOptions options = simulated(true);
        options.recordPath = QStringLiteral("/nonexistent-folder/x.db");
        app::ConsoleSession session(robot::paperRobot(), options);
        QVERIFY(session.recordingPath().isEmpty());
        QVERIFY(session.recordingError().contains(QStringLiteral("/nonexistent-folder/x.db")));
        app::MainWindow window(session);
        window.show();
        QVERIFY(window.statusBar()->currentMessage().startsWith(QStringLiteral("NOT RECORDING")));
        auto* log = window.findChild<QPlainTextEdit*>(QStringLiteral("eventLog"));
        QVERIFY(log->toPlainText().contains(QStringLiteral("NOT RECORDING")));
    }

    void controlsDriveTheLoopOnTheSimulator() {
        app::ConsoleSession session(robot::paperRobot(), simulated(true));
        QVERIFY(!session.recordingPath().isEmpty()); // every session is recorded
        app::MainWindow window(session);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));

        QTest::mouseClick(button(window, "connectButton"), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(stateText(window), QStringLiteral("Connected"), 5000);
        QTRY_VERIFY(button(window, "standButton")->isEnabled());
        QTest::mouseClick(button(window, "standButton"), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(stateText(window), QStringLiteral("Standing"), 5000);

        // Samples reach the plots, and the link panel counts frames.
        auto* plots = window.findChild<widgets::LivePlots*>();
        QTRY_VERIFY_WITH_TIMEOUT(session.history().size() > 50, 5000);
        QTRY_VERIFY_WITH_TIMEOUT(plots->replots() > 0, 5000);
        auto* link = window.findChild<widgets::LinkStatusPanel*>();
        QTRY_VERIFY_WITH_TIMEOUT(link->value(QStringLiteral("framesIn")) != QStringLiteral("–"),
                                 5000);
        QCOMPARE(link->value(QStringLiteral("crc")), QStringLiteral("0"));

        // A parameter edit is applied and logged.
        auto* reference = qobject_cast<QComboBox*>(
            window.findChild<widgets::ParameterPanel*>()->editor("reference"));
        reference->setCurrentIndex(1); // kurt: pending until applied
        QTest::mouseClick(button(window, "applyButton"), Qt::LeftButton);
        auto* log = window.findChild<QPlainTextEdit*>(QStringLiteral("eventLog"));
        QTRY_VERIFY_WITH_TIMEOUT(log->toPlainText().contains(QStringLiteral("reference = kurt")),
                                 5000);

        // The emergency stop holds.
        QTest::mouseClick(button(window, "emergencyButton"), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(stateText(window), QStringLiteral("Holding"), 5000);
        QVERIFY(button(window, "resumeButton")->isEnabled());
        QVERIFY(log->toPlainText().contains(QStringLiteral("emergency stop")));
    }
};

QTEST_MAIN(TestMainWindow)
#include "tst_MainWindow.moc"
