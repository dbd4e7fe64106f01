// What the connection panel connects with (issue 13): the link's key file from the window, read
// as --key reads it, against the real zmp-robot-sim --key (a bad key file refused, saying why,
// with nothing connected; the link panel says whether the link is authenticated), and the last
// connection remembered (QSettings, in QStandardPaths' test mode): preselected when the
// command line names no target, the command line's winning when it does.
#include "ConnectionDocks.h"
#include "ConsoleSession.h"
#include "MainWindow.h"

#include "link/KeyFile.h"
#include "robot/DescriptionLoader.h"
#include "tst_ConsoleWindow.h"
#include "tst_KeyFile.h"
#include "tst_Patience.h"
#include "tst_RobotSimProcess.h"
#include "widgets/LinkStatusPanel.h"
#include "widgets/SettingsStore.h"

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QtTest>

using namespace zmp;

using test::simulated;
using widgets::ConnectionChoice;
using widgets::ConnectionPanel;

namespace {

const link::LinkKey kKey{0x10, 0x21, 0x32, 0x43, 0x54, 0x65, 0x76, 0x87,
                         0x98, 0xA9, 0xBA, 0xCB, 0xDC, 0xED, 0xFE, 0x0F};

using test::linkPanel;
ConnectionPanel& panelOf(QWidget& window) {
    return test::connectionPanel(window);
}

/// The TCP address and the key file typed into the panel, then Connect clicked.
void connectByTyping(ConnectionPanel& panel, quint16 port, const QString& keyFile) {
    auto* kind = panel.findChild<QComboBox*>(QStringLiteral("targetKind"));
    kind->setCurrentIndex(kind->findData(int(ConnectionChoice::Kind::Tcp)));
    auto* host = panel.findChild<QLineEdit*>(QStringLiteral("tcpHost"));
    host->clear();
    QTest::keyClicks(host, QStringLiteral("127.0.0.1"));
    panel.findChild<QSpinBox*>(QStringLiteral("tcpPort"))->setValue(port);
    auto* key = panel.findChild<QLineEdit*>(QStringLiteral("keyFile"));
    key->clear();
    QTest::keyClicks(key, keyFile);
    QTest::mouseClick(panel.findChild<QPushButton*>(QStringLiteral("connectTargetButton")),
                      Qt::LeftButton);
}

quint16 tcpPortOf(test::RobotSimProcess& sim) {
    const QString address = sim.line(QStringLiteral("tcp"));
    return address.mid(address.lastIndexOf(QLatin1Char(':')) + 1).toUShort();
}

/// zmp-robot-sim --key on a TCP port of its own, and the console's window, not connected.
struct KeyedBench {
    QTemporaryDir dir;
    QString keyFile = test::writeKeyFile(dir, QStringLiteral("bench.key"), kKey);
    test::RobotSimProcess sim{QStringLiteral(ZMP_ROBOT_SIM_PATH),
                              {"--tcp", "0", "--priority", "0", "--key", keyFile}};
    quint16 port = tcpPortOf(sim);
    app::ConsoleSession session{robot::paperRobot(), simulated(false)};
    app::MainWindow window{session};
    KeyedBench() { window.show(); }
};

} // namespace

class TestConnectionChoice : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init() { widgets::SettingsStore::setSection(QStringLiteral("connection"), {}); }

    void aKeyFileTypedInTheWindowAuthenticatesTheLink() {
        KeyedBench bench;
        QVERIFY2(bench.port != 0, bench.sim.err.constData());
        auto& [dir, keyFile, sim, port, session, window] = bench;
        ConnectionPanel& panel = panelOf(window);
        connectByTyping(panel, port, keyFile);
        QTRY_COMPARE_WITH_TIMEOUT(panel.stateText(), QStringLiteral("Connected"),
                                  test::kPatienceMs);
        QVERIFY(sim.waitForError(QStringLiteral("link authenticated")));
        QVERIFY(session.target().key == std::optional<link::LinkKey>(kKey));
        widgets::LinkStatusPanel& link = linkPanel(window);
        QTRY_COMPARE_WITH_TIMEOUT(link.value(QStringLiteral("auth")),
                                  QStringLiteral("authenticated (key)"), test::kPatienceMs);
        const QString description =
            window.findChild<QLabel*>(QStringLiteral("linkDescription"))->text();
        QVERIFY2(description.contains(link::fingerprint(kKey)), qPrintable(description));
        QVERIFY2(description.contains(keyFile), qPrintable(description));
        QCOMPARE(panel.choiceErrorText(), QString());
    }

    void withoutTheKeyTheKeyedRobotRefusesAndThePanelSaysNotAuthenticated() {
        KeyedBench bench;
        QVERIFY2(bench.port != 0, bench.sim.err.constData());
        auto& [dir, keyFile, sim, port, session, window] = bench;
        connectByTyping(panelOf(window), port, QString());
        QVERIFY(sim.waitForError(QStringLiteral("the console has no key"), test::kPatienceMs));
        QVERIFY(!session.target().key);
        const QString description =
            window.findChild<QLabel*>(QStringLiteral("linkDescription"))->text();
        QVERIFY2(description.contains(QStringLiteral("not authenticated")),
                 qPrintable(description));
        QVERIFY(!panelOf(window).stateText().startsWith(QStringLiteral("Connected")));
    }

    void aBadKeyFileIsRefusedWithWhyAndNothingConnects() {
        QTemporaryDir dir;
        const QString open = test::writeKeyFile(dir, QStringLiteral("open.key"), kKey,
                                                QFileDevice::ReadOwner | QFileDevice::WriteOwner |
                                                    QFileDevice::ReadOther);
        QFile malformed(dir.filePath(QStringLiteral("malformed.key")));
        QVERIFY(malformed.open(QIODevice::WriteOnly));
        malformed.write("zmp-link-key-v1 not-hex\n");
        malformed.close();
        malformed.setPermissions(QFileDevice::ReadOwner | QFileDevice::WriteOwner);
        const QString missing = dir.filePath(QStringLiteral("missing.key"));

        app::ConsoleSession session(robot::paperRobot(), simulated(false));
        app::MainWindow window(session);
        window.show();
        ConnectionPanel& panel = panelOf(window);
        QSignalSpy asked(&panel, &ConnectionPanel::connectRequested);
        for (const QString& bad : {open, malformed.fileName(), missing}) {
            connectByTyping(panel, 5555, bad);
            const QString why = panel.choiceErrorText();
            QVERIFY2(why.startsWith(QStringLiteral("Key file: ")), qPrintable(why));
            QVERIFY2(why.contains(QFileInfo(bad).fileName()), qPrintable(why)); // names it
        }
        QVERIFY(panel.choiceErrorText().contains(QStringLiteral("missing.key")));
        QCOMPARE(asked.count(), 0);
        QCOMPARE(session.target().kind, app::ConnectionTarget::Kind::Simulator); // unchanged
        QVERIFY(panel.stateText().startsWith(QStringLiteral("Disconnected")));
        // Nothing was kept as the last connection either.
        QVERIFY(widgets::SettingsStore::section(QStringLiteral("connection")).isEmpty());
    }

    void theKeyFileCanBeChosenInItsDialog() {
        QTemporaryDir dir;
        const QString keyFile = test::writeKeyFile(dir, QStringLiteral("chosen.key"), kKey);
        app::ConsoleSession session(robot::paperRobot(), simulated(false));
        app::MainWindow window(session);
        window.show();
        ConnectionPanel& panel = panelOf(window);
        QTest::mouseClick(panel.findChild<QPushButton*>(QStringLiteral("chooseKeyFile")),
                          Qt::LeftButton);
        auto* dialog = panel.findChild<QFileDialog*>(QStringLiteral("keyFileDialog"));
        QVERIFY(dialog);
        QTRY_VERIFY(dialog->isVisible());
        QCOMPARE(dialog->windowModality(), Qt::NonModal); // the window stays live under it
        // Filled and accepted as its OK button does (the file name field's completer may take
        // a typed Return for itself).
        auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
        QVERIFY2(name, "the dialog's file name field");
        dialog->selectFile(keyFile);
        QCOMPARE(name->text(), QFileInfo(keyFile).fileName());
        QVERIFY(QMetaObject::invokeMethod(dialog, "accept"));
        QTRY_VERIFY(!dialog->isVisible());
        QCOMPARE(panel.findChild<QLineEdit*>(QStringLiteral("keyFile"))->text(), keyFile);
        QCOMPARE(panel.choice().keyFile, keyFile);
    }

    void theLastConnectionIsPreselectedUnlessTheCommandLineNamesOne() {
        QTemporaryDir dir;
        const QString keyFile = test::writeKeyFile(dir, QStringLiteral("last.key"), kKey);
        {
            // Connecting from the window keeps the choice, the key file's path but not the key.
            app::ConsoleSession session(robot::paperRobot(), simulated(false));
            app::MainWindow window(session);
            window.show();
            connectByTyping(panelOf(window), 40123, keyFile);
            const QVariantMap kept = widgets::SettingsStore::section(QStringLiteral("connection"));
            QCOMPARE(kept.value(QStringLiteral("kind")).toString(), QStringLiteral("tcp"));
            QCOMPARE(kept.value(QStringLiteral("host")).toString(), QStringLiteral("127.0.0.1"));
            QCOMPARE(kept.value(QStringLiteral("tcp_port")).toInt(), 40123);
            QCOMPARE(kept.value(QStringLiteral("key_file")).toString(), keyFile);
            for (const QVariant& v : kept) {
                QVERIFY(!v.toString().contains(QStringLiteral("102132")));
            }
        }
        {
            // No target on the command line: the last one, key and all.
            app::ConsoleOptions options = simulated(false);
            options.connectAtStart = true;
            app::takeRememberedTarget(options);
            QCOMPARE(options.target.kind, app::ConnectionTarget::Kind::Tcp);
            QCOMPARE(options.target.host, QStringLiteral("127.0.0.1"));
            QCOMPARE(options.target.tcpPort, quint16{40123});
            QVERIFY(options.target.key == std::optional<link::LinkKey>(kKey));
            QVERIFY(options.connectAtStart);
            app::ConsoleSession session(robot::paperRobot(), options);
            app::MainWindow window(session);
            window.show();
            const ConnectionChoice c = panelOf(window).choice();
            QCOMPARE(c.kind, ConnectionChoice::Kind::Tcp);
            QCOMPARE(c.host, QStringLiteral("127.0.0.1"));
            QCOMPARE(c.tcpPort, quint16{40123});
            QCOMPARE(c.keyFile, keyFile);
        }
        {
            // --port on the command line wins; so does --key over the remembered key file.
            app::ConsoleOptions options = simulated(false);
            options.targetGiven = true;
            options.target.kind = app::ConnectionTarget::Kind::Serial;
            options.target.port = QStringLiteral("/dev/ttyZMPCLI");
            app::takeRememberedTarget(options);
            QCOMPARE(options.target.kind, app::ConnectionTarget::Kind::Serial);
            QCOMPARE(options.target.port, QStringLiteral("/dev/ttyZMPCLI"));
            app::ConsoleOptions keyed = simulated(false);
            keyed.target.keyFile = QStringLiteral("/given/on/the/line.key");
            app::takeRememberedTarget(keyed);
            QCOMPARE(keyed.target.kind, app::ConnectionTarget::Kind::Tcp);
            QCOMPARE(keyed.target.keyFile, QStringLiteral("/given/on/the/line.key"));
            // A scripted walk never takes a remembered target.
            app::ConsoleOptions walk = simulated(false);
            walk.walkSteps = 2;
            app::takeRememberedTarget(walk);
            QCOMPARE(walk.target.kind, app::ConnectionTarget::Kind::Simulator);
        }
        {
            // The remembered key file is gone: the choice stays, nothing connects at start, and
            // the panel says why.
            QVERIFY(QFile::remove(keyFile));
            app::ConsoleOptions options = simulated(false);
            options.connectAtStart = true;
            app::takeRememberedTarget(options);
            QCOMPARE(options.target.kind, app::ConnectionTarget::Kind::Tcp);
            QVERIFY(!options.target.key);
            QVERIFY(!options.connectAtStart);
            app::ConsoleSession session(robot::paperRobot(), options);
            app::MainWindow window(session);
            window.show();
            const QString why = panelOf(window).choiceErrorText();
            QVERIFY2(why.startsWith(QStringLiteral("Key file: ")) &&
                         why.contains(QStringLiteral("last.key")),
                     qPrintable(why));
        }
    }

    void theSimulatorOnceConnectedIsTheLastConnection() {
        app::ConsoleSession session(robot::paperRobot(), simulated(false));
        app::MainWindow window(session);
        window.show();
        session.connectLink(); // as at start, from the command line's target
        QTRY_COMPARE_WITH_TIMEOUT(panelOf(window).stateText(), QStringLiteral("Connected"),
                                  test::kPatienceMs);
        QCOMPARE(widgets::SettingsStore::section(QStringLiteral("connection"))
                     .value(QStringLiteral("kind"))
                     .toString(),
                 QStringLiteral("simulator"));
    }
};

QTEST_MAIN(TestConnectionChoice)
#include "tst_ConnectionChoice.moc"
