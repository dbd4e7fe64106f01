// The console's window on the real built-in simulator (lock-step), offscreen: it opens, shows
// what it is, and its controls drive the balance loop through connect, stand and emergency stop.
#include "ApplicationSetup.h"
#include "ConsoleSession.h"
#include "MainWindow.h"
#include "ScriptedWalk.h"
#include "WindowMenus.h"

#include "core/Version.h"
#include "robot/DescriptionLoader.h"
#include "tst_ConsoleWindow.h"
#include "widgets/AboutDialog.h"
#include "widgets/LinkStatusPanel.h"
#include "widgets/LivePlots.h"
#include "widgets/ParameterPanel.h"
#include "widgets/SettingsStore.h"
#include "widgets/UserGuideDialog.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QMenu>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QtTest>

using namespace zmp;

using test::button;
using test::simulated;
using test::stateText;

// What each part of the window needs at least, for the message when it does not fit.
QString minimumSizes(QMainWindow& w) {
    QString out = QStringLiteral(" central %1x%2")
                      .arg(w.centralWidget()->minimumSizeHint().width())
                      .arg(w.centralWidget()->minimumSizeHint().height());
    for (auto* d : w.findChildren<QDockWidget*>())
        out += QStringLiteral(" %1:%2x%3")
                   .arg(d->objectName())
                   .arg(d->minimumSizeHint().width())
                   .arg(d->minimumSizeHint().height());
    return out;
}

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        app::setUpApplication(); // the console's names: its settings' place
        QSettings().clear();
    }
    void cleanup() { QSettings().clear(); }

    // The target once, and no display name for the platform to append a second time.
    void titleNamesTheApplicationVersionAndRobotOnce() {
        app::ConsoleSession session(robot::paperRobot(), simulated(false));
        app::MainWindow window(session);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCOMPARE(
            window.windowTitle(),
            QStringLiteral("ZMP Console %1 — simulated robot").arg(QString::fromUtf8(kVersion)));
        QCOMPARE(QGuiApplication::applicationDisplayName(), QCoreApplication::applicationName());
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
        QCOMPARE(QApplication::activeModalWidget(), nullptr); // the E-stop button stays usable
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

    // Usable at 1280x720: the smallest the window can be fits, and every dock scrolls, can be
    // closed and moved, and is brought back from View > Panels.
    void fitsTheSmallScreensAndEveryDockIsInView() {
        app::ConsoleSession session(robot::paperRobot(), simulated(false));
        app::MainWindow window(session);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        const QSize minimum = window.minimumSizeHint().expandedTo(window.minimumSize());
        QVERIFY2(minimum.width() <= 1280 && minimum.height() <= 720,
                 qPrintable(QStringLiteral("%1x%2").arg(minimum.width()).arg(minimum.height())));
        // On the screens the console is for (1280x720 and up; the offscreen platform's default
        // is 800x800, narrower than the docks' content): tst_console_layout fits it to them.
        if (const QRect screen = window.screen()->availableGeometry();
            screen.width() >= 1280 && screen.height() >= 720)
            QVERIFY2(screen.contains(window.geometry()),
                     qPrintable(QStringLiteral("window %1x%2%3%4 on a screen of %5x%6")
                                    .arg(window.width())
                                    .arg(window.height())
                                    .arg(window.x(), 0, 10)
                                    .arg(window.y(), 0, 10)
                                    .arg(window.screen()->availableGeometry().width())
                                    .arg(window.screen()->availableGeometry().height()) +
                                minimumSizes(window)));
        const auto* panels = window.findChild<QMenu*>(QStringLiteral("panelsMenu"));
        QVERIFY(panels);
        const auto docks = window.findChildren<QDockWidget*>();
        QVERIFY(docks.size() >= 4);
        for (auto* dock : docks) {
            QVERIFY2(panels->actions().contains(dock->toggleViewAction()),
                     qPrintable(dock->objectName()));
            QVERIFY(dock->features() & QDockWidget::DockWidgetClosable);
            QVERIFY(dock->features() & QDockWidget::DockWidgetMovable);
            QVERIFY(qobject_cast<QScrollArea*>(dock->widget()));
            QVERIFY(!dock->objectName().isEmpty()); // its place in the saved layout
        }
        QDockWidget* events = window.findChild<QDockWidget*>(QStringLiteral("eventLogDock"));
        QVERIFY(events && events->isVisible());
        events->toggleViewAction()->trigger();
        QTRY_VERIFY(!events->isVisible());
        events->toggleViewAction()->trigger();
        QTRY_VERIFY(events->isVisible());
    }

    // QSettings: the layout comes back in the next window; a panel's section round-trips.
    void theLayoutAndThePanelsSettingsAreRemembered() {
        app::ConsoleSession session(robot::paperRobot(), simulated(false));
        {
            app::MainWindow window(session);
            window.show();
            QVERIFY(QTest::qWaitForWindowExposed(&window));
            window.findChild<QDockWidget*>(QStringLiteral("linkStatusPanelDock"))->close();
            QVERIFY(window.close()); // nothing commanded: closes, and saves
        }
        app::MainWindow again(session);
        again.show();
        QVERIFY(QTest::qWaitForWindowExposed(&again));
        QVERIFY(!again.findChild<QDockWidget*>(QStringLiteral("linkStatusPanelDock"))->isVisible());
        QVERIFY(again.findChild<QDockWidget*>(QStringLiteral("eventLogDock"))->isVisible());

        const QVariantMap connection{{QStringLiteral("kind"), QStringLiteral("serial")},
                                     {QStringLiteral("port"), QStringLiteral("/dev/ttyUSB0")},
                                     {QStringLiteral("baud"), 115200}};
        widgets::SettingsStore::setSection(QStringLiteral("connection"), connection);
        QCOMPARE(widgets::SettingsStore::section(QStringLiteral("connection")), connection);
        widgets::SettingsStore::setSection(QStringLiteral("connection"),
                                           {{QStringLiteral("kind"), QStringLiteral("simulator")}});
        QCOMPARE(widgets::SettingsStore::section(QStringLiteral("connection")).size(), 1);
    }

    // Robot menu: each command with its key, the same key in its button's tooltip; the key
    // works (F5 stands the connected robot).
    void theCommandsKeysAreInTheRobotMenuAndTooltips() {
        app::ConsoleSession session(robot::paperRobot(), simulated(false));
        app::MainWindow window(session);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        const auto* robotMenu = window.findChild<QMenu*>(QStringLiteral("robotMenu"));
        QVERIFY(robotMenu);
        const std::pair<const char*, const char*> commands[] = {{"actionStand", "standButton"},
                                                                {"actionWalk", "walkButton"},
                                                                {"actionStop", "stopButton"},
                                                                {"actionResume", "resumeButton"}};
        for (const auto& [actionName, buttonName] : commands) {
            auto* action = window.findChild<QAction*>(QString::fromLatin1(actionName));
            QVERIFY2(action && robotMenu->actions().contains(action), actionName);
            QVERIFY(!action->shortcut().isEmpty());
            QVERIFY(!action->icon().isNull());
            QVERIFY(button(window, buttonName)
                        ->toolTip()
                        .contains(action->shortcut().toString(QKeySequence::NativeText)));
        }
        auto* emergency = window.findChild<QAction*>(QStringLiteral("actionEmergencyStop"));
        QVERIFY(emergency && robotMenu->actions().contains(emergency));
        QVERIFY(emergency->text().contains(QStringLiteral("Esc")));
        // SVG icons: as sharp at 96 px as at 24.
        const QIcon icon = button(window, "standButton")->icon();
        QCOMPARE(icon.pixmap(QSize(96, 96)).size(), QSize(96, 96));

        QTest::mouseClick(button(window, "connectButton"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(button(window, "standButton")->isEnabled(), 10000);
        QTest::keyClick(window.windowHandle(), Qt::Key_F5);
        QTRY_COMPARE_WITH_TIMEOUT(stateText(window), QStringLiteral("Standing"), 10000);
    }

    // View > Colours: dark and light palettes, the choice remembered.
    void theColourChoiceAppliesAndIsRemembered() {
        app::ConsoleSession session(robot::paperRobot(), simulated(false));
        app::MainWindow window(session);
        window.findChild<QAction*>(QStringLiteral("actionColours_dark"))->trigger();
        QVERIFY(QApplication::palette().color(QPalette::Window).lightness() < 100);
        QCOMPARE(widgets::SettingsStore::section(QStringLiteral("appearance"))
                     .value(QStringLiteral("scheme"))
                     .toString(),
                 QStringLiteral("dark"));
        window.findChild<QAction*>(QStringLiteral("actionColours_light"))->trigger();
        QVERIFY(QApplication::palette().color(QPalette::Window).lightness() > 180);
        window.findChild<QAction*>(QStringLiteral("actionColours_desktop"))->trigger();
    }

    // Help > User guide shows docs/user-guide.md in the console, not modal.
    void theUserGuideOpens() {
        app::ConsoleSession session(robot::paperRobot(), simulated(false));
        app::MainWindow window(session);
        window.show();
        window.findChild<QAction*>(QStringLiteral("actionUserGuide"))->trigger();
        widgets::UserGuideDialog* guide = nullptr;
        QTRY_VERIFY((guide = window.findChild<widgets::UserGuideDialog*>()) && guide->isVisible());
        QCOMPARE(QApplication::activeModalWidget(), nullptr);
        QVERIFY2(guide->text().contains(QStringLiteral("the emergency stop")),
                 qPrintable(guide->text()));
        QVERIFY(guide->text().contains(QStringLiteral("Esc")));
    }
};

QTEST_MAIN(TestMainWindow)
#include "tst_MainWindow.moc"
