// The connection panel (widgets/ConnectionPanel): a typed pseudo-terminal's path is what it
// asks to connect to; ports come and go in its list without touching what was typed; a choice
// that cannot be right is refused where it was typed; the state shows the link's reason and
// counts down to the next attempt.
#include "link/MonotonicClock.h"
#include "widgets/ConnectionPanel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QSpinBox>
#include <QtTest>

#include <pty.h>
#include <unistd.h>

using namespace zmp;
using widgets::ConnectionChoice;
using widgets::ConnectionPanel;

namespace {

template <class T> T* child(QWidget& w, const char* name) {
    auto* c = w.findChild<T*>(QString::fromLatin1(name));
    if (!c)
        qFatal("no %s", name);
    return c;
}

void pickKind(ConnectionPanel& panel, ConnectionChoice::Kind kind) {
    auto* kindBox = child<QComboBox>(panel, "targetKind");
    kindBox->setCurrentIndex(kindBox->findData(int(kind)));
}

/// A real pseudo-terminal for the length of a test.
struct Pty {
    int master = -1;
    int slave = -1;
    QString path;
    Pty() {
        char name[128] = {};
        if (::openpty(&master, &slave, name, nullptr, nullptr) != 0)
            qFatal("openpty failed");
        path = QString::fromLocal8Bit(name);
    }
    ~Pty() {
        ::close(slave);
        ::close(master);
    }
};

} // namespace

class TestConnectionPanel : public QObject {
    Q_OBJECT
private slots:
    void aTypedPtyPathIsWhatItConnectsTo() {
        Pty pty;
        ConnectionPanel panel(
            nullptr, [] { return QList<QSerialPortInfo>{}; }, 0);
        panel.show();
        pickKind(panel, ConnectionChoice::Kind::Serial);
        auto* port = child<QComboBox>(panel, "serialPort");
        port->setFocus();
        QTest::keyClicks(port->lineEdit(), pty.path);
        auto* baud = child<QComboBox>(panel, "baudRate");
        baud->lineEdit()->clear();
        QTest::keyClicks(baud->lineEdit(), QStringLiteral("230400"));
        QSignalSpy asked(&panel, &ConnectionPanel::connectRequested);
        QTest::mouseClick(child<QPushButton>(panel, "connectTargetButton"), Qt::LeftButton);
        QCOMPARE(asked.count(), 1);
        const auto c = asked.at(0).at(0).value<ConnectionChoice>();
        QCOMPARE(c.kind, ConnectionChoice::Kind::Serial);
        QCOMPARE(c.port, pty.path);
        QCOMPARE(c.baud, 230400);
        QVERIFY(child<QLabel>(panel, "portDetails")->text().contains(QStringLiteral("typed")));
    }

    void aBadChoiceIsRefusedWhereItWasTyped() {
        ConnectionPanel panel(
            nullptr, [] { return QList<QSerialPortInfo>{}; }, 0);
        panel.show();
        QSignalSpy asked(&panel, &ConnectionPanel::connectRequested);
        pickKind(panel, ConnectionChoice::Kind::Serial);
        child<QComboBox>(panel, "serialPort")->setCurrentText(QString());
        QTest::mouseClick(child<QPushButton>(panel, "connectTargetButton"), Qt::LeftButton);
        QCOMPARE(asked.count(), 0);
        auto* error = child<QLabel>(panel, "choiceError");
        QVERIFY(error->isVisible());
        QVERIFY(error->text().startsWith(QStringLiteral("Port:")));

        child<QComboBox>(panel, "serialPort")->setCurrentText(QStringLiteral("/dev/ttyUSB0"));
        child<QComboBox>(panel, "baudRate")->setCurrentText(QStringLiteral("12"));
        QTest::mouseClick(child<QPushButton>(panel, "connectTargetButton"), Qt::LeftButton);
        QCOMPARE(asked.count(), 0);
        QVERIFY2(error->text().contains(QStringLiteral("'12' is not a whole number from 50")),
                 qPrintable(error->text()));
        QCOMPARE(child<QComboBox>(panel, "baudRate")->currentText(), QStringLiteral("12"));

        pickKind(panel, ConnectionChoice::Kind::Tcp);
        QTest::mouseClick(child<QPushButton>(panel, "connectTargetButton"), Qt::LeftButton);
        QCOMPARE(asked.count(), 0);
        QVERIFY(error->text().startsWith(QStringLiteral("TCP:")));
        child<QLineEdit>(panel, "tcpHost")->setText(QStringLiteral("bridge.local"));
        child<QSpinBox>(panel, "tcpPort")->setValue(4001);
        QTest::mouseClick(child<QPushButton>(panel, "connectTargetButton"), Qt::LeftButton);
        QCOMPARE(asked.count(), 1);
        const auto c = asked.at(0).at(0).value<ConnectionChoice>();
        QCOMPARE(c.host, QStringLiteral("bridge.local"));
        QCOMPARE(c.tcpPort, quint16(4001));
    }

    void portsComeAndGoWithoutTouchingTheTypedPath() {
        QList<QSerialPortInfo> present;
        int asked = 0;
        ConnectionPanel panel(
            nullptr,
            [&] {
                ++asked;
                return present;
            },
            20);
        panel.show();
        pickKind(panel, ConnectionChoice::Kind::Serial);
        auto* port = child<QComboBox>(panel, "serialPort");
        port->setCurrentText(QStringLiteral("/tmp/my-pty-link"));
        QCOMPARE(port->count(), 0);
        // A device appears (its name: QSerialPortInfo of a name the system does not list).
        present = {QSerialPortInfo(QStringLiteral("ttyZMP7"))};
        QTRY_COMPARE(port->count(), 1);
        QCOMPARE(port->itemText(0), present.first().systemLocation());
        QCOMPARE(port->currentText(), QStringLiteral("/tmp/my-pty-link"));
        present.clear(); // and goes again
        QTRY_COMPARE(port->count(), 0);
        QCOMPARE(port->currentText(), QStringLiteral("/tmp/my-pty-link"));
        QVERIFY(asked >= 3);
    }

    void theCommandLinePreselects() {
        ConnectionPanel panel(
            nullptr, [] { return QList<QSerialPortInfo>{}; }, 0);
        ConnectionChoice c;
        c.kind = ConnectionChoice::Kind::Tcp;
        c.host = QStringLiteral("10.0.0.7");
        c.tcpPort = 23;
        panel.setChoice(c);
        QCOMPARE(panel.choice().kind, ConnectionChoice::Kind::Tcp);
        QCOMPARE(panel.choice().host, c.host);
        QCOMPARE(panel.choice().tcpPort, c.tcpPort);
        QVERIFY(child<QLineEdit>(panel, "tcpHost")->isEnabled());
        QVERIFY(!child<QComboBox>(panel, "serialPort")->isEnabled());
        c = {};
        c.kind = ConnectionChoice::Kind::Serial;
        c.port = QStringLiteral("/dev/ttyACM3");
        c.baud = 57600;
        panel.setChoice(c);
        QCOMPARE(panel.choice().port, c.port);
        QCOMPARE(panel.choice().baud, 57600);
    }

    // The place for a further option of the connection (the link's key, issue 16).
    void anOptionRowGoesAboveTheButtons() {
        ConnectionPanel panel(
            nullptr, [] { return QList<QSerialPortInfo>{}; }, 0);
        auto* key = new QLineEdit;
        panel.addOptionRow(QStringLiteral("Key"), key);
        auto* form = qobject_cast<QFormLayout*>(panel.layout());
        QVERIFY(form);
        const auto rowOf = [form](QWidget* w) {
            int row = -1;
            QFormLayout::ItemRole role{};
            form->getWidgetPosition(w, &row, &role);
            return row;
        };
        const int keyRow = rowOf(key);
        QVERIFY(keyRow > rowOf(child<QComboBox>(panel, "baudRate")));
        QVERIFY(keyRow < rowOf(child<QLabel>(panel, "choiceError")));
        QCOMPARE(key->parentWidget(), &panel);
    }

    void theStateShowsTheReasonAndTheNextAttempt() {
        ConnectionPanel panel(
            nullptr, [] { return QList<QSerialPortInfo>{}; }, 0);
        QVERIFY(panel.stateText().startsWith(QStringLiteral("Disconnected")));
        QVERIFY(!child<QPushButton>(panel, "disconnectTargetButton")->isEnabled());
        link::ConnectionState s;
        s.phase = link::ConnectionState::Phase::Connecting;
        s.reason = QStringLiteral("cannot open ttyUSB0: no such device");
        s.fault = link::OpenFault::NotFound;
        s.failedAttempts = 3;
        s.nextAttemptNs = link::monotonicNs() + 900'000'000;
        panel.showState(s);
        QVERIFY2(panel.stateText().startsWith(QStringLiteral("Connecting — 3 attempts failed, "
                                                             "next in 0.")),
                 qPrintable(panel.stateText()));
        QCOMPARE(panel.reasonText(), s.reason);
        QVERIFY(child<QPushButton>(panel, "disconnectTargetButton")->isEnabled());
        QTRY_VERIFY(panel.stateText().endsWith(QStringLiteral("next in 0.0 s"))); // counts down
        s = {};
        s.phase = link::ConnectionState::Phase::Connected;
        s.reason = QStringLiteral("robot 1 answered");
        panel.showState(s);
        QCOMPARE(panel.stateText(), QStringLiteral("Connected"));
    }
};

QTEST_MAIN(TestConnectionPanel)
#include "tst_ConnectionPanel.moc"
