#include "MainWindow.h"

#include "core/Version.h"
#include "widgets/AboutDialog.h"

#include <QAction>
#include <QLabel>
#include <QStandardPaths>
#include <QtTest>

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void titleNamesTheApplicationAndVersion() {
        zmp::app::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.windowTitle().contains(QStringLiteral("ZMP Console")));
        QVERIFY(window.windowTitle().contains(QString::fromUtf8(zmp::kVersion)));
    }

    void aboutBoxShowsTheVersion() {
        zmp::app::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto* about = window.findChild<QAction*>(QStringLiteral("actionAbout"));
        QVERIFY(about);
        about->trigger();
        QDialog* dialog = nullptr;
        QTRY_VERIFY((dialog = window.findChild<zmp::widgets::AboutDialog*>()) != nullptr &&
                    dialog->isVisible());
        auto* text = dialog->findChild<QLabel*>(QStringLiteral("aboutText"));
        QVERIFY(text);
        QVERIFY(text->text().contains(QString::fromUtf8(zmp::kVersion)));
        QVERIFY(text->text().contains(QStringLiteral("Qwt 6.")));
        dialog->reject();
        QTRY_VERIFY(window.findChild<zmp::widgets::AboutDialog*>() == nullptr);
    }

    void statusBarShowsTheLinkState() {
        zmp::app::MainWindow window;
        auto* label = window.findChild<QLabel*>(QStringLiteral("linkStateLabel"));
        QVERIFY(label);
        QCOMPARE(label->text(), QStringLiteral("Not connected"));
    }
};

QTEST_MAIN(TestMainWindow)
#include "tst_MainWindow.moc"
