// Experiments ▸ Sweep from the console's window, offscreen, on the real simulator: a 2x2 sweep
// of 1-step walks runs off the window's thread (the window stays live), its progress shown, then
// its table of four cells, the heat map and four sessions, one of which opens for replay; a
// second, larger sweep cancelled after its first walk ends interrupted with fewer sessions, its
// unfinished cells said to be cancelled. Oracle: the sessions on disk (a file per walk) and the
// number of cells of the grid asked for.
#include "ApplicationSetup.h"
#include "ConsoleSession.h"
#include "MainWindow.h"
#include "ReplayWindow.h"
#include "WindowMenus.h"

#include "robot/DescriptionLoader.h"
#include "tst_ConsoleWindow.h"
#include "widgets/ExperimentDialog.h"
#include "widgets/ExperimentWindow.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QtTest>

using namespace zmp;

namespace {

constexpr int kWalkTimeout_ms = 600000; // a failsafe on a loaded machine, not a measure

/// Opens Experiments ▸ Sweep, fills the dialog and runs it; the window it opened.
widgets::ExperimentWindow* runSweep(app::MainWindow& window, const QString& folder, int alphaN,
                                    int hN) {
    auto* action = window.findChild<QAction*>(QStringLiteral("actionExperimentSweep"));
    if (!action || !window.menus().experiments()->actions().contains(action)) {
        return nullptr;
    }
    const auto before = window.findChildren<widgets::ExperimentWindow*>();
    action->trigger();
    widgets::ExperimentDialog* dialog = nullptr;
    QTRY_VERIFY_WITH_TIMEOUT((dialog = window.findChild<widgets::ExperimentDialog*>()) != nullptr,
                             10000);
    if (!dialog) {
        return nullptr;
    }
    dialog->findChild<QDoubleSpinBox*>("sweepAlphaFrom")->setValue(0);
    dialog->findChild<QDoubleSpinBox*>("sweepAlphaTo")->setValue(0.2);
    dialog->findChild<QSpinBox*>("sweepAlphaCount")->setValue(alphaN);
    dialog->findChild<QDoubleSpinBox*>("sweepHFrom")->setValue(0.3);
    dialog->findChild<QDoubleSpinBox*>("sweepHTo")->setValue(0.6);
    dialog->findChild<QSpinBox*>("sweepHCount")->setValue(hN);
    dialog->findChild<QSpinBox*>("experimentSteps")->setValue(1);
    dialog->findChild<QComboBox*>("experimentController")->setCurrentText("none");
    dialog->findChild<QLineEdit*>("experimentFolder")->setText(folder);
    dialog->accept();
    widgets::ExperimentWindow* view = nullptr;
    for (auto* w : window.findChildren<widgets::ExperimentWindow*>()) {
        if (!before.contains(w)) {
            view = w;
        }
    }
    return view;
}

} // namespace

class TestExperimentsMenu : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        app::setUpApplication();
        QSettings().clear();
    }
    void cleanupTestCase() { QSettings().clear(); }

    void aSweepFromTheMenuThenACancelledOne() {
        QTemporaryDir dir;
        app::ConsoleSession session(robot::paperRobot(), test::simulated(false));
        app::MainWindow window(session);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));

        // A grid refused in the dialog is said there; what was typed stays as typed.
        {
            window.findChild<QAction*>(QStringLiteral("actionExperimentSweep"))->trigger();
            widgets::ExperimentDialog* d = nullptr;
            QTRY_VERIFY((d = window.findChild<widgets::ExperimentDialog*>()) != nullptr);
            d->findChild<QDoubleSpinBox*>("sweepAlphaFrom")->setValue(0.1);
            d->findChild<QDoubleSpinBox*>("sweepAlphaTo")->setValue(0.1);
            d->findChild<QSpinBox*>("sweepAlphaCount")->setValue(3);
            d->accept();
            QVERIFY(d->isVisible());
            QVERIFY2(d->findChild<QLabel*>("experimentProblem")->text().contains("several values"),
                     qPrintable(d->findChild<QLabel*>("experimentProblem")->text()));
            QCOMPARE(d->findChild<QSpinBox*>("sweepAlphaCount")->value(), 3);
            d->reject();
            QTRY_VERIFY(window.findChild<widgets::ExperimentDialog*>() == nullptr);
        }

        const QString first = dir.path() + "/first";
        widgets::ExperimentWindow* view = runSweep(window, first, 2, 2);
        QVERIFY(view);
        QVERIFY(view->isVisible());
        // The window stays live while the walks run elsewhere.
        QVERIFY(window.findChild<QAction*>(QStringLiteral("actionExperimentSweep"))->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(view->sessions()->count() == 4, kWalkTimeout_ms);
        QVERIFY2(view->status()->text().startsWith("Done"), qPrintable(view->status()->text()));
        QCOMPARE(view->table()->rowCount(), 4);
        QVERIFY(view->heatMap() != nullptr);
        QCOMPARE(QDir(first).entryList({"*.db"}).size(), 4);
        // A session opens for replay.
        view->sessions()->setCurrentRow(0);
        view->findChild<QPushButton*>("experimentReplay")->click();
        QTRY_VERIFY(!window.findChildren<app::ReplayWindow*>().isEmpty());

        // A second, larger sweep, cancelled once its first walk has ended.
        const QString second = dir.path() + "/second";
        widgets::ExperimentWindow* cancelled = runSweep(window, second, 3, 3);
        QVERIFY(cancelled && cancelled != view);
        auto* progress = cancelled->findChild<QLabel*>("experimentStatus");
        QTRY_VERIFY_WITH_TIMEOUT(progress->text().startsWith("[1/9]") ||
                                     progress->text().startsWith("[2/9]"),
                                 kWalkTimeout_ms);
        cancelled->findChild<QPushButton*>("experimentCancel")->click();
        QTRY_VERIFY_WITH_TIMEOUT(progress->text().startsWith("Cancelled"), kWalkTimeout_ms);
        const int walked = QDir(second).entryList({"*.db"}).size();
        QVERIFY2(walked >= 1 && walked < 9, qPrintable(QString::number(walked)));
        QCOMPARE(cancelled->sessions()->count(), walked);
        QCOMPARE(cancelled->table()->rowCount(), 9);
        int cancelledCells = 0;
        for (int r = 0; r < 9; ++r) {
            const auto* mark = cancelled->table()->item(r, 5);
            cancelledCells += mark && mark->text() == "cancelled";
        }
        QVERIFY(cancelledCells >= 1);
    }
};

QTEST_MAIN(TestExperimentsMenu)
#include "tst_ExperimentsMenu.moc"
