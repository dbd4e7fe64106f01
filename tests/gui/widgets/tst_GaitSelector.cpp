// The gait chooser on its own, offscreen: it shows the gait in use it is told, asks for the
// designed gait when its button is pressed, and offers no choice while the robot walks.
#include "widgets/GaitSelector.h"

#include <QLabel>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QtTest>

using namespace zmp;

namespace {

QPushButton* button(QWidget& w, const char* name) {
    return w.findChild<QPushButton*>(QString::fromLatin1(name));
}

} // namespace

class TestGaitSelector : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void showsTheGaitInUse() {
        widgets::GaitSelector selector;
        selector.setGaitInUse(QStringLiteral("designed"));
        auto* label = selector.findChild<QLabel*>(QStringLiteral("gaitLabel"));
        QVERIFY(label);
        QCOMPARE(label->text(), QStringLiteral("designed"));
        selector.setGaitInUse(QStringLiteral("recorded gait from /data/walk.csv"));
        QCOMPARE(label->text(), QStringLiteral("recorded gait from /data/walk.csv"));
        QCOMPARE(selector.gaitInUse(), label->text());
    }

    void designedButtonAsksForTheDesignedGait() {
        widgets::GaitSelector selector;
        selector.show();
        QVERIFY(QTest::qWaitForWindowExposed(&selector));
        QSignalSpy designed(&selector, &widgets::GaitSelector::designedRequested);
        QSignalSpy file(&selector, &widgets::GaitSelector::fileRequested);
        QTest::mouseClick(button(selector, "designedGaitButton"), Qt::LeftButton);
        QCOMPARE(designed.count(), 1);
        QCOMPARE(file.count(), 0);
    }

    void noChoiceWhileWalking_data() {
        QTest::addColumn<int>("state"); // a session::LoopState
        QTest::addColumn<bool>("offered");
        QTest::newRow("disconnected") << int(session::LoopState::Disconnected) << true;
        QTest::newRow("connected") << int(session::LoopState::Connected) << true;
        QTest::newRow("standing") << int(session::LoopState::Standing) << true;
        QTest::newRow("walking") << int(session::LoopState::Walking) << false;
        QTest::newRow("stopping") << int(session::LoopState::Stopping) << false;
        QTest::newRow("holding") << int(session::LoopState::Holding) << true;
    }
    void noChoiceWhileWalking() {
        QFETCH(int, state);
        QFETCH(bool, offered);
        widgets::GaitSelector selector;
        selector.setState(session::LoopState::Walking);
        selector.setState(static_cast<session::LoopState>(state));
        QCOMPARE(button(selector, "designedGaitButton")->isEnabled(), offered);
        QCOMPARE(button(selector, "gaitFileButton")->isEnabled(), offered);
    }
};

QTEST_MAIN(TestGaitSelector)
#include "tst_GaitSelector.moc"
