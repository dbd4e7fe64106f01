// Connecting from the window (issue 13): the command line preselects the connection panel; the
// panel connects to a new target without a restart and shows the state with the transport's
// reason; the link panel shows the loop's latency and the robot's own state and clears them on
// disconnect; a push from the disturbance panel reaches the built-in simulated robot (it falls,
// as its own status bits report), and the panel is disabled, with the reason, on a real robot.
#include "ConnectionDocks.h"
#include "ConsoleSession.h"
#include "MainWindow.h"

#include "robot/DescriptionLoader.h"
#include "tst_ConsoleWindow.h"
#include "widgets/DisturbancePanel.h"
#include "widgets/LinkStatusPanel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace zmp;

using test::button;
using test::simulated;
using test::stateText;
using widgets::ConnectionChoice;
using widgets::ConnectionPanel;

namespace {

ConnectionPanel& panelOf(QWidget& window) {
    return test::connectionPanel(window);
}

widgets::LinkStatusPanel& linkPanelOf(QWidget& window) {
    return test::linkPanel(window);
}

widgets::DisturbancePanel& disturbancesOf(QWidget& window) {
    return *window.findChild<widgets::DisturbancePanel*>(QStringLiteral("disturbancePanel"));
}

void choose(ConnectionPanel& panel, const ConnectionChoice& c) {
    panel.setChoice(c);
    QTest::mouseClick(panel.findChild<QPushButton*>(QStringLiteral("connectTargetButton")),
                      Qt::LeftButton);
}

ConnectionChoice simulator() {
    ConnectionChoice c;
    c.kind = ConnectionChoice::Kind::Simulator;
    return c;
}

} // namespace

class TestConnectionDocks : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void theCommandLinePreselectsAndARealRobotTakesNoDisturbance() {
        app::ConsoleOptions options = simulated(false);
        options.target.kind = app::ConnectionTarget::Kind::Serial;
        options.target.port = QStringLiteral("/dev/ttyZMPNONE");
        options.target.baud = 57600;
        app::ConsoleSession session(robot::paperRobot(), options);
        app::MainWindow window(session);
        window.show();
        const ConnectionChoice c = panelOf(window).choice();
        QCOMPARE(c.kind, ConnectionChoice::Kind::Serial);
        QCOMPARE(c.port, options.target.port);
        QCOMPARE(c.baud, 57600);
        QVERIFY(!disturbancesOf(window)
                     .findChild<QPushButton*>(QStringLiteral("pushButton"))
                     ->isEnabled());
        QVERIFY2(disturbancesOf(window).unavailableReason().contains(QStringLiteral("real robot")),
                 qPrintable(disturbancesOf(window).unavailableReason()));
    }

    void connectsToANewTargetAndSaysWhyNot() {
        QTemporaryDir dir;
        app::ConsoleSession session(robot::paperRobot(), simulated(false));
        app::MainWindow window(session);
        window.show();
        ConnectionPanel& panel = panelOf(window);
        ConnectionChoice missing;
        missing.kind = ConnectionChoice::Kind::Serial;
        missing.port = dir.filePath(QStringLiteral("ttyGONE"));
        choose(panel, missing);
        QTRY_VERIFY_WITH_TIMEOUT(panel.reasonText().contains(QStringLiteral("no such device")),
                                 10000);
        QVERIFY2(panel.stateText().startsWith(QStringLiteral("Connecting")),
                 qPrintable(panel.stateText()));
        QCOMPARE(session.target().kind, app::ConnectionTarget::Kind::Serial);
        QVERIFY(linkPanelOf(window)
                    .findChild<QLabel*>(QStringLiteral("linkDescription"))
                    ->text()
                    .contains(QStringLiteral("ttyGONE")));

        choose(panel, simulator()); // without a restart
        QTRY_COMPARE_WITH_TIMEOUT(panel.stateText(), QStringLiteral("Connected"), 10000);
        QTRY_COMPARE_WITH_TIMEOUT(stateText(window), QStringLiteral("Connected"), 5000);
        QCOMPARE(session.target().kind, app::ConnectionTarget::Kind::Simulator);
    }

    void latencyAndTheRobotsStateThenClearedOnDisconnect() {
        app::ConsoleSession session(robot::paperRobot(), simulated(false));
        app::MainWindow window(session);
        window.show();
        choose(panelOf(window), simulator());
        QTRY_VERIFY_WITH_TIMEOUT(button(window, "standButton")->isEnabled(), 10000);
        QTest::mouseClick(button(window, "standButton"), Qt::LeftButton);
        widgets::LinkStatusPanel& link = linkPanelOf(window);
        // Commands are written while it stands: p50 / p99 / max in µs over the last 10 s.
        QTRY_VERIFY_WITH_TIMEOUT(
            link.value(QStringLiteral("latency")).contains(QStringLiteral("µs")), 10000);
        QTRY_COMPARE_WITH_TIMEOUT(link.value(QStringLiteral("robot")),
                                  QStringLiteral("taking commands"), 5000);
        QVERIFY(link.value(QStringLiteral("framesIn")) != QStringLiteral("–"));

        QTest::mouseClick(
            panelOf(window).findChild<QPushButton*>(QStringLiteral("disconnectTargetButton")),
            Qt::LeftButton);
        // The robot stands: the panel's Disconnect asks first, as the Robot menu's does, and
        // holds the robot before the link closes.
        QPushButton* confirm = nullptr;
        QTRY_VERIFY((confirm = window.findChild<QPushButton*>(QStringLiteral("letGoConfirm"))));
        QVERIFY(!panelOf(window).stateText().startsWith(QStringLiteral("Disconnected")));
        QTest::mouseClick(confirm, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(
            panelOf(window).stateText().startsWith(QStringLiteral("Disconnected")), 10000);
        QTRY_COMPARE(link.value(QStringLiteral("latency")), QStringLiteral("–"));
        QCOMPARE(link.value(QStringLiteral("robot")), QStringLiteral("–"));
        QCOMPARE(link.value(QStringLiteral("framesIn")), QStringLiteral("–"));
    }

    void aPushFromThePanelFellsTheSimulatedRobot() {
        app::ConsoleSession session(robot::paperRobot(), simulated(false));
        app::MainWindow window(session);
        window.show();
        widgets::DisturbancePanel& disturbances = disturbancesOf(window);
        auto* push = disturbances.findChild<QPushButton*>(QStringLiteral("pushButton"));
        QVERIFY(!push->isEnabled()); // not connected yet
        QVERIFY(disturbances.unavailableReason().contains(QStringLiteral("not connected")));
        choose(panelOf(window), simulator());
        QTRY_VERIFY_WITH_TIMEOUT(button(window, "standButton")->isEnabled(), 10000);
        QTest::mouseClick(button(window, "standButton"), Qt::LeftButton);
        widgets::LinkStatusPanel& link = linkPanelOf(window);
        QTRY_COMPARE_WITH_TIMEOUT(link.value(QStringLiteral("robot")),
                                  QStringLiteral("taking commands"), 10000);
        QVERIFY(push->isEnabled());
        // 3 N·s forward at the torso of a 1.3 kg robot: more than it can take (docs/simulator.md).
        disturbances.findChild<QDoubleSpinBox*>(QStringLiteral("impulse"))->setValue(3.0);
        QTest::mouseClick(push, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(
            link.value(QStringLiteral("robot")).contains(QStringLiteral("FALLEN")), 10000);
        QTRY_COMPARE_WITH_TIMEOUT(stateText(window), QStringLiteral("Holding"), 5000);
    }
};

QTEST_MAIN(TestConnectionDocks)
#include "tst_ConnectionDocks.moc"
