// Letting go of a commanded robot, on the real built-in simulator (lock-step), offscreen:
// closing the window, Quit and Disconnect while the robot stands or walks ask first; going
// ahead, the robot is put on hold and the link closes only once the simulator reports that it
// holds (HOLD_ACTIVE in its sensor frames), never left to its command watchdog.
#include "tst_StandingConsole.h"

#include "link/Messages.h"
#include "widgets/SampleHistory.h"

#include <QAction>
#include <QMessageBox>
#include <QPointer>
#include <QPushButton>
#include <QStandardPaths>
#include <QtTest>

using namespace zmp;
using test::button;
using test::stateText;

namespace {

QPushButton* questionButton(QWidget& window, const char* name) {
    QPushButton* b = nullptr;
    const bool found = QTest::qWaitFor(
        [&] { return (b = window.findChild<QPushButton*>(QString::fromLatin1(name))); }, 5000);
    return found ? b : nullptr;
}

bool has(const session::LoopSample& s, link::StatusBit bit) {
    return (s.robotStatus & static_cast<std::uint16_t>(bit)) != 0;
}

/// The simulator's last word before the link closed says it holds, by the console's hold and
/// not by its watchdog, and its watchdog never fired.
void checkTheRobotWasLeftHolding(test::StandingConsole& c) {
    QTRY_COMPARE_WITH_TIMEOUT(c.loopState(), session::LoopState::Disconnected, 10000);
    const auto& history = c.session.history();
    QTRY_VERIFY_WITH_TIMEOUT(
        !history.empty() && has(history.at(history.size() - 1), link::StatusBit::HoldActive), 5000);
    for (std::size_t i = 0; i < history.size(); ++i) {
        QVERIFY2(!has(history.at(i), link::StatusBit::CommandTimeout),
                 "the robot's command watchdog fired");
    }
}

} // namespace

class TestLetGo : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void closingWhileStandingAsksThenLeavesTheRobotHolding() {
        test::StandingConsole c;
        QVERIFY(c.stand());
        QVERIFY(!c.window.close()); // asked first
        QPushButton* confirm = questionButton(c.window, "letGoConfirm");
        QVERIFY(confirm);
        QCOMPARE(c.loopState(), session::LoopState::Standing);
        QTest::mouseClick(confirm, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!c.window.isVisible(), 10000);
        checkTheRobotWasLeftHolding(c);
    }

    void cancellingKeepsTheRobotStandingAndTheWindowOpen() {
        test::StandingConsole c;
        QVERIFY(c.stand());
        QVERIFY(!c.window.close());
        QPushButton* cancel = questionButton(c.window, "letGoCancel");
        QVERIFY(cancel);
        QTest::mouseClick(cancel, Qt::LeftButton);
        QTRY_VERIFY(c.window.findChild<QMessageBox*>() == nullptr);
        QVERIFY(c.window.isVisible());
        QCOMPARE(c.loopState(), session::LoopState::Standing);
    }

    // The question is not modal: the emergency stop stays within reach while it is open.
    void theQuestionLeavesTheEmergencyStopWithinReach() {
        test::StandingConsole c;
        QVERIFY(c.stand());
        c.window.findChild<QAction*>(QStringLiteral("actionQuit"))->trigger();
        QVERIFY(questionButton(c.window, "letGoConfirm"));
        QCOMPARE(QApplication::activeModalWidget(), nullptr);
        QTest::mouseClick(button(c.window, "emergencyButton"), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(stateText(c.window), QStringLiteral("Holding"), 10000);
    }

    // Esc while the question is open: the question says the robot holds now, and what going
    // ahead does in that state (it said "The robot is standing ... puts it on hold first").
    void theQuestionFollowsTheRobotOnHold() {
        test::StandingConsole c;
        QVERIFY(c.stand());
        QVERIFY(!c.window.close());
        QPushButton* confirm = questionButton(c.window, "letGoConfirm");
        QVERIFY(confirm);
        auto* question = c.window.findChild<QMessageBox*>(QStringLiteral("letGoQuestion"));
        QVERIFY(question);
        QVERIFY2(question->text().contains(QStringLiteral("standing")),
                 qPrintable(question->text()));
        QTest::mouseClick(button(c.window, "emergencyButton"), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(stateText(c.window), QStringLiteral("Holding"), 10000);
        QTRY_VERIFY2(question->text().contains(QStringLiteral("holding now")),
                     qPrintable(question->text()));
        QVERIFY2(!question->text().contains(QStringLiteral("standing")) &&
                     !question->text().contains(QStringLiteral("walking")) &&
                     !question->text().contains(QStringLiteral("on hold first")),
                 qPrintable(question->text()));
        QCOMPARE(confirm->text(), QStringLiteral("Quit"));
        QTest::mouseClick(confirm, Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!c.window.isVisible(), 10000);
        checkTheRobotWasLeftHolding(c);
    }

    // The link closed while the question is open: nothing is commanded or held, it goes.
    void theQuestionGoesWithTheLink() {
        test::StandingConsole c;
        QVERIFY(c.stand());
        QVERIFY(!c.window.close());
        QVERIFY(questionButton(c.window, "letGoConfirm"));
        QPointer<QMessageBox> question =
            c.window.findChild<QMessageBox*>(QStringLiteral("letGoQuestion"));
        QVERIFY(question);
        c.session.disconnectLink(); // holds first, then closes (as the Robot menu's would)
        QTRY_COMPARE_WITH_TIMEOUT(c.loopState(), session::LoopState::Disconnected, 10000);
        QTRY_VERIFY(question.isNull() || !question->isVisible());
        QVERIFY(c.window.isVisible()); // not quit: the operator did not confirm
    }

    void disconnectingWhileWalkingAsksThenLeavesTheRobotHolding() {
        test::StandingConsole c;
        QVERIFY(c.walkingLong());
        QTest::mouseClick(button(c.window, "disconnectButton"), Qt::LeftButton);
        QPushButton* confirm = questionButton(c.window, "letGoConfirm");
        QVERIFY(confirm);
        QCOMPARE(c.loopState(), session::LoopState::Walking);
        QTest::mouseClick(confirm, Qt::LeftButton);
        checkTheRobotWasLeftHolding(c);
        QVERIFY(c.window.isVisible()); // disconnected, not quit
    }

    void nothingIsAskedWithNoRobotCommanded() {
        test::StandingConsole c;
        c.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&c.window));
        QVERIFY(c.window.close());
    }
};

QTEST_MAIN(TestLetGo)
#include "tst_LetGo.moc"
