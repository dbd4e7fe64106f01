// File ▸ Export plots as an operator does it (issue 13): the File menu opened from the menu
// bar, its Export plots entry clicked, the file dialog that comes up found and filled, and the
// PNG written behind it: the plots of the walk the simulated robot stood, not a blank picture.
#include "ConsoleSession.h"
#include "MainWindow.h"
#include "tst_ImageInk.h"

#include "robot/DescriptionLoader.h"
#include "tst_ConsoleWindow.h"
#include "tst_Patience.h"

#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QImage>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QSet>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

using namespace zmp;

namespace {

QFileDialog* visibleFileDialog() {
    for (QWidget* w : QApplication::topLevelWidgets()) {
        if (auto* d = qobject_cast<QFileDialog*>(w); d && d->isVisible())
            return d;
    }
    return nullptr;
}

} // namespace

class TestExportPlotsDialog : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void fileExportPlotsWritesThePlotsThroughItsDialog() {
        app::ConsoleSession session(robot::paperRobot(), test::simulated(false));
        app::MainWindow window(session);
        window.resize(1366, 768);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        session.connectLink();
        QTRY_VERIFY_WITH_TIMEOUT(test::button(window, "standButton")->isEnabled(),
                                 test::kPatienceMs);
        QTest::mouseClick(test::button(window, "standButton"), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(session.history().size() > 300, test::kPatienceMs);

        // The File menu from the menu bar, then its entry, by the mouse.
        QMenuBar* bar = window.menuBar();
        QAction* fileAction = bar->actions().value(0);
        QVERIFY(fileAction && fileAction->menu());
        QMenu* file = fileAction->menu();
        QTest::mouseClick(bar, Qt::LeftButton, {}, bar->actionGeometry(fileAction).center());
        QTRY_VERIFY(file->isVisible());
        auto* exportAction = window.findChild<QAction*>(QStringLiteral("actionExportPlots"));
        QVERIFY(exportAction);
        QVERIFY(file->actions().contains(exportAction));
        QTest::mouseClick(file, Qt::LeftButton, {}, file->actionGeometry(exportAction).center());

        QFileDialog* dialog = nullptr;
        QTRY_VERIFY((dialog = visibleFileDialog()));
        QCOMPARE(dialog->acceptMode(), QFileDialog::AcceptSave);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("bench-plots.png"));
        // Filled and accepted as its OK button does (the file name field's completer may take
        // a typed Return for itself).
        auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
        QVERIFY2(name, "the dialog's file name field");
        dialog->selectFile(path);
        QCOMPARE(name->text(), QFileInfo(path).fileName());
        QVERIFY(QMetaObject::invokeMethod(dialog, "accept"));

        QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(path), test::kPatienceMs);
        QTRY_VERIFY(!visibleFileDialog());
        QImage image(path);
        QVERIFY2(!image.isNull(), qPrintable(path));
        QCOMPARE(image.size(), QSize(1600, 1200));
        const zmp::test::Ink ink = zmp::test::inkOf(image, qRgb(0, 90, 200)); // X_ZMP's pen
        QVERIFY2(ink.colours > 20, qPrintable(QString::number(ink.colours)));
        QVERIFY2(ink.pen > 100, qPrintable(QString::number(ink.pen)));
        QVERIFY(window.statusBar()->currentMessage().contains(path));
    }
};

QTEST_MAIN(TestExportPlotsDialog)
#include "tst_ExportPlotsDialog.moc"
