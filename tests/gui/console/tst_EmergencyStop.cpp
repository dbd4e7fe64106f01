// The emergency stop from anywhere, on the real built-in simulator (lock-step), offscreen:
// Esc with a dialog open, in a field, in an open drop-down, in a file dialog; Space where it is
// not typed text; never delayed by work queued to the loop before it; the button's looks.
#include "tst_Patience.h"
#include "tst_StandingConsole.h"

#include "widgets/AboutDialog.h"
#include "widgets/ParameterPanel.h"
#include "widgets/WalkControls.h"

#include <QAbstractItemView>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QFileDialog>
#include <QImage>
#include <QSemaphore>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>
#include <QtTest>

#include <atomic>
#include <optional>

using namespace zmp;
using test::button;
using test::stateText;

namespace {

/// A key pressed as the window system delivers it: to the window that has it, through the
/// shortcut map and any modal blocking.
void press(QWidget* w, Qt::Key key) {
    QWindow* window = w->window()->windowHandle();
    QVERIFY(window);
    QTest::keyClick(window, key);
}

bool holds(test::StandingConsole& c) {
    return QTest::qWaitFor([&] { return stateText(c.window) == QStringLiteral("Holding"); }, 10000);
}

/// Whether the button's middle is red (the enabled emergency stop's colour).
bool looksRed(QPushButton* b) {
    const QImage image = b->grab().toImage();
    const QColor c = image.pixelColor(image.width() / 2, image.height() - 4);
    return c.red() > 150 && c.green() < 100 && c.blue() < 100;
}

} // namespace

class TestEmergencyStop : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    // The About box is not modal: nothing blocks the window's emergency stop button, and Esc
    // in the box stops the robot (and does not close it).
    void escWithTheAboutBoxOpen() {
        test::StandingConsole c;
        QVERIFY(c.stand());
        c.window.findChild<QAction*>(QStringLiteral("actionAbout"))->trigger();
        QDialog* about = nullptr;
        QTRY_VERIFY((about = c.window.findChild<widgets::AboutDialog*>()) && about->isVisible());
        QVERIFY(QTest::qWaitForWindowExposed(about));
        QCOMPARE(QApplication::activeModalWidget(), nullptr);
        press(about, Qt::Key_Escape);
        QVERIFY(holds(c));
        QVERIFY(about->isVisible());
    }

    void escAndSpaceWithTheFocusInAField() {
        test::StandingConsole c;
        QVERIFY(c.stand());
        auto* steps = c.window.findChild<QSpinBox*>(QStringLiteral("stepsBox"));
        steps->setFocus();
        QTRY_VERIFY(steps->hasFocus());
        press(steps, Qt::Key_Space); // typed text there: not a stop
        QCOMPARE(c.loopState(), session::LoopState::Standing);
        press(steps, Qt::Key_Escape);
        QVERIFY(holds(c));
    }

    // Space on a focused button stops the robot, and does not press the button.
    void spaceOnAFocusedButtonIsTheStopNotAClick() {
        test::StandingConsole c;
        QVERIFY(c.stand());
        QPushButton* walk = button(c.window, "walkButton");
        walk->setFocus();
        QTRY_VERIFY(walk->hasFocus());
        QSignalSpy walked(&c.session, &app::ConsoleSession::walkStarted);
        press(walk, Qt::Key_Space);
        QVERIFY(holds(c));
        QCOMPARE(walked.count(), 0);
    }

    void escWithADropDownOpen() {
        test::StandingConsole c;
        QVERIFY(c.stand());
        auto* reference = qobject_cast<QComboBox*>(
            c.window.findChild<widgets::ParameterPanel*>()->editor("reference"));
        QVERIFY(reference);
        reference->showPopup();
        QWidget* popup = reference->view()->window();
        QTRY_VERIFY(popup->isVisible());
        press(reference->view(), Qt::Key_Escape);
        QVERIFY(holds(c));
    }

    void escWithAFileDialogUp() {
        test::StandingConsole c;
        QVERIFY(c.stand());
        QFileDialog dialog(&c.window, QStringLiteral("Open"));
        dialog.setOption(QFileDialog::DontUseNativeDialog);
        dialog.open(); // modal to the window
        QVERIFY(QTest::qWaitForWindowExposed(&dialog));
        press(&dialog, Qt::Key_Escape);
        QVERIFY(holds(c));
        QVERIFY(dialog.isVisible());
    }

    // The console's file choosers leave the window live: a static QFileDialog function is
    // application-modal and open() window-modal, and either kept the emergency stop's button out
    // of reach (Esc still stopped the robot). The probe looks while the chooser is up, whether
    // trigger() returns at once or runs the dialog's own event loop, and then closes it.
    void theFileChoosersLeaveTheStopButtonWithinReach_data() {
        QTest::addColumn<QString>("action");
        for (const char* name :
             {"actionOpenSession", "actionRerunSession", "actionHLaw", "actionEstimateAlphaH"}) {
            QTest::newRow(name) << QString::fromLatin1(name);
        }
    }
    void theFileChoosersLeaveTheStopButtonWithinReach() {
        QFETCH(QString, action);
        test::StandingConsole c;
        QVERIFY(c.stand());
        auto* a = c.window.findChild<QAction*>(action);
        QVERIFY(a);
        std::optional<bool> blocked;
        QTimer probe;
        probe.setInterval(20);
        connect(&probe, &QTimer::timeout, [&] {
            for (QWidget* w : QApplication::topLevelWidgets()) {
                auto* d = qobject_cast<QFileDialog*>(w);
                if (d && d->isVisible() && !blocked) {
                    blocked = QApplication::activeModalWidget() != nullptr;
                    d->reject();
                }
            }
        });
        probe.start();
        a->trigger();
        QTRY_VERIFY_WITH_TIMEOUT(blocked.has_value(), test::kPatienceMs);
        QCOMPARE(*blocked, false);
        QVERIFY(button(c.window, "emergencyButton")->isEnabled());
    }

    // The stop overtakes work queued to the loop before it, and asking for it never waits on
    // the loop's thread: here that thread is blocked while Esc is pressed. The calls are queued
    // while an earlier one holds the thread, so that the stop is asked in the middle of the
    // batch of events that holds them: Qt posts an event asked then behind the whole batch,
    // whatever its priority (it failed so, on a loaded machine, before each call took a
    // pending stop first).
    void theStopOvertakesQueuedWorkAndNeverWaits() {
        test::StandingConsole c;
        QVERIFY(c.stand());
        QSemaphore first, gate, entered;
        std::atomic<bool> probed{false};
        std::optional<session::LoopState> seen;
        auto& thread = c.session.loopThread();
        thread.invoke([&first](loop::BalanceLoop&) { first.acquire(); });
        thread.invoke([&](loop::BalanceLoop&) {
            entered.release();
            gate.acquire();
        });
        thread.invoke([&](loop::BalanceLoop& l) {
            seen = l.state(); // queued before the stop
            probed = true;
        });
        first.release();
        QVERIFY(entered.tryAcquire(1, test::kPatienceMs)); // the thread is held by the gate
        press(&c.window, Qt::Key_Escape); // returns while the loop's thread is blocked
        QVERIFY(!probed);
        gate.release();
        QTRY_VERIFY_WITH_TIMEOUT(probed.load(), test::kPatienceMs);
        QCOMPARE(*seen, session::LoopState::Holding);
        QVERIFY(holds(c));
    }

    // The status bar says whose hold it is, and stops saying it once the hold is over (it kept
    // "Holding: emergency stop" while the robot walked again; found by a tester).
    void theHoldMessageGoesWhenTheHoldEnds() {
        test::StandingConsole c;
        QVERIFY(c.stand());
        press(&c.window, Qt::Key_Escape);
        QVERIFY(holds(c));
        QTRY_VERIFY(c.window.statusBar()->currentMessage().startsWith(QStringLiteral("Holding: ")));
        QTest::mouseClick(button(c.window, "resumeButton"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(stateText(c.window) != QStringLiteral("Holding"),
                                 test::kPatienceMs);
        QVERIFY2(!c.window.statusBar()->currentMessage().startsWith(QStringLiteral("Holding")),
                 qPrintable(c.window.statusBar()->currentMessage()));
    }

    // Grey when it cannot act, red when it can.
    void aDisabledEmergencyStopLooksDisabled() {
        test::StandingConsole c;
        c.window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&c.window));
        QPushButton* stop = button(c.window, "emergencyButton");
        QVERIFY(!stop->isEnabled()); // not connected
        QVERIFY(!looksRed(stop));
        QVERIFY(c.stand());
        QVERIFY(stop->isEnabled());
        QVERIFY(looksRed(stop));
    }

    // No button moves when the state or its reason changes, however long the reason.
    void noButtonMovesWhenTheStateTextChanges() {
        // As in a dock's scroll area: the controls as tall as they ask to be, at a fixed width.
        widgets::WalkControls controls;
        controls.setFixedWidth(320);
        controls.adjustSize();
        controls.show();
        QVERIFY(QTest::qWaitForWindowExposed(&controls));
        auto geometries = [&] {
            QList<QRect> g;
            for (auto* b : controls.findChildren<QPushButton*>())
                g << b->geometry();
            return g;
        };
        const auto before = geometries();
        controls.setState(session::LoopState::Stopping,
                          QStringLiteral("the robot holds by itself: its watchdog saw no command "
                                         "in time (HOLD_ACTIVE + COMMAND_TIMEOUT); it ignores "
                                         "commands until resumed, and more words besides"));
        QApplication::processEvents();
        controls.adjustSize();
        QCOMPARE(geometries(), before);
        controls.setState(session::LoopState::Holding, QString());
        QApplication::processEvents();
        controls.adjustSize();
        QCOMPARE(geometries(), before);
    }
};

QTEST_MAIN(TestEmergencyStop)
#include "tst_EmergencyStop.moc"
