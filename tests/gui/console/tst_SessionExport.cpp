// The session browser and the CSV export in the console (issue 14), offscreen: the browser's dock
// lists the data folder, the file being recorded as "recording"; a row replays in a replay
// window and exports through the file dialog; a one-hour session (360,000 samples) exports in
// the background while the window goes on processing events (a zero-interval QTimer keeps
// ticking: counted, not timed) with its progress shown; Cancel leaves no file; the replay
// window exports the time range its plots show, and of a whole walk played to its end every
// sample, the first included, byte for byte what session::exportSamplesCsv writes. Oracle: the
// sessions are written here (tests/support/tst_SessionFolder.h): sample i arrives at i periods of
// 10 ms, robot time 1 + 0.01 i s, so session time 0.01 i s.
#include "ApplicationSetup.h"
#include "BrowserWiring.h"
#include "ConsoleSession.h"
#include "CsvExportRunner.h"
#include "MainWindow.h"
#include "ReplayWindow.h"

#include "robot/DescriptionLoader.h"
#include "session/CsvExport.h"
#include "session/ReplayPlayer.h"
#include "session/SessionReader.h"
#include "widgets/LivePlots.h"
#include "widgets/PlotExport.h"
#include "widgets/SessionBrowser.h"
#include "widgets/SessionSortProxy.h"
#include "widgets/SessionTableModel.h"

#include "tst_ConsoleWindow.h"
#include "tst_RecordedWalk.h"
#include "tst_SessionFolder.h"
#include "tst_VisibleDialog.h"
#include <QAction>
#include <QDir>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QMenu>
#include <QProgressDialog>
#include <QPushButton>
#include <QSemaphore>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTableView>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <qwt_plot.h>
#include <qwt_scale_div.h>

#include <atomic>
#include <cmath>
#include <sstream>

using namespace zmp;

namespace {

constexpr std::int64_t kHourSamples = 360'000; // one hour at 100 Hz

int rowOf(const widgets::SessionBrowser& b, const QString& fileName) {
    for (int row = 0; row < b.proxy()->rowCount(); ++row) {
        if (b.proxy()->index(row, widgets::SessionTableModel::File).data().toString() == fileName) {
            return row;
        }
    }
    return -1;
}

QList<QByteArray> lines(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        return {};
    }
    QList<QByteArray> all = f.readAll().split('\n');
    if (!all.isEmpty() && all.last().isEmpty()) {
        all.removeLast();
    }
    return all;
}

// Chooses `path` in the export's file dialog.
bool chooseFile(const QString& path) {
    QFileDialog* d = nullptr;
    if (!QTest::qWaitFor([&] { return (d = test::visibleDialog<QFileDialog>("exportCsvDialog")); },
                         20000)) {
        return false;
    }
    d->selectFile(path);
    static_cast<QDialog*>(d)->accept(); // QFileDialog::accept, as its Save button does
    return true;
}

} // namespace

class TestSessionExport : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString hour_;

private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        app::setUpApplication();
        QSettings().clear();
        QVERIFY(dir_.isValid());
        QDir(app::ConsoleSession::dataFolder()).removeRecursively();
        QVERIFY(QDir().mkpath(app::ConsoleSession::dataFolder()));
        for (int k = 1; k <= 2; ++k) {
            test::SessionSpec s;
            s.steps = 4 + k;
            test::writeSession(
                app::ConsoleSession::dataFolder() + QStringLiteral("/earlier-%1.db").arg(k), s);
        }
        hour_ = dir_.filePath("hour.db");
        test::SessionSpec hour;
        hour.steps = 10;
        hour.standingSamples = kHourSamples - 10 * hour.samplesPerStep;
        test::writeSession(hour_, hour);
    }
    void cleanupTestCase() {
        QSettings().clear();
        QDir(app::ConsoleSession::dataFolder()).removeRecursively();
    }

    void browserListsTheDataFolderReplaysAndExports() {
        app::ConsoleSession session(robot::paperRobot(), test::simulated(true));
        QVERIFY(session.recordingPath().startsWith(app::ConsoleSession::dataFolder()));
        app::MainWindow window(session);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto* browser = window.findChild<widgets::SessionBrowser*>();
        QVERIFY(browser);
        QVERIFY(window.findChild<QDockWidget*>("sessionBrowserDock"));
        QVERIFY(window.findChild<QAction*>("actionOpenSessionFolder"));
        QVERIFY(window.findChild<QAction*>("actionSessionBrowser"));
        QTRY_COMPARE_WITH_TIMEOUT(browser->proxy()->rowCount(), 3, 20000);
        const int recording = rowOf(*browser, QFileInfo(session.recordingPath()).fileName());
        QVERIFY(recording >= 0);
        QCOMPARE(
            browser->proxy()->index(recording, widgets::SessionTableModel::Ended).data().toString(),
            QStringLiteral("recording"));

        // Replay: a replay window of the row's file.
        const int row = rowOf(*browser, "earlier-1.db");
        browser->view()->selectRow(row);
        test::button(*browser, "replaySession")->click();
        app::ReplayWindow* replay = nullptr;
        QTRY_VERIFY((replay = window.findChild<app::ReplayWindow*>()) != nullptr);
        QVERIFY(replay->path().endsWith("earlier-1.db"));
        replay->close();

        // Export: the file dialog, then the CSV: a header and a line a sample (5 steps of 50).
        auto* runner = window.findChild<app::CsvExportRunner*>();
        QVERIFY(runner);
        QSignalSpy ended(runner, &app::CsvExportRunner::ended);
        test::button(*browser, "exportSession")->click();
        const QString out = dir_.filePath("earlier-1.csv");
        QVERIFY(chooseFile(out));
        QVERIFY(ended.wait(60000));
        QVERIFY2(ended.first().at(0).toString().startsWith("Exported 250 samples"),
                 qPrintable(ended.first().at(0).toString()));
        QCOMPARE(lines(out).size(), 251);
        QVERIFY(window.statusBar()->currentMessage().startsWith("Exported 250 samples"));
    }

    void oneHourExportsWithoutFreezingTheWindow() {
        QWidget window;
        window.show();
        app::CsvExportRunner runner(&window, nullptr);
        QSignalSpy ended(&runner, &app::CsvExportRunner::ended);
        QSignalSpy progressed(&runner.job(), &session::SessionExportJob::progressed);
        int ticks = 0;
        QTimer tick;
        tick.setInterval(0);
        connect(&tick, &QTimer::timeout, [&ticks] { ++ticks; });
        int shownWhileRunning = 0;
        connect(&runner.job(), &session::SessionExportJob::progressed, &window,
                [&](int p) { shownWhileRunning += p < 1000 && runner.progress()->isVisible(); });
        const QString out = dir_.filePath("hour.csv");
        tick.start();
        QVERIFY(runner.start(hour_, out, session::SampleRange::all()));
        const int ticksAtStart = ticks;
        QVERIFY(runner.progress()->isVisible());
        QVERIFY(ended.wait(300000));
        tick.stop();
        QVERIFY2(ended.first().at(0).toString().startsWith(
                     QStringLiteral("Exported %1 samples").arg(kHourSamples)),
                 qPrintable(ended.first().at(0).toString()));
        // The window went on: its event loop turned many times during the export, and showed
        // the progress as it came.
        QVERIFY2(ticks - ticksAtStart > 100, qPrintable(QString::number(ticks - ticksAtStart)));
        QVERIFY2(shownWhileRunning > 10, qPrintable(QString::number(shownWhileRunning)));
        QVERIFY(!runner.progress()->isVisible());
        const auto csv = lines(out);
        QCOMPARE(csv.size(), kHourSamples + 1);
        QVERIFY(csv.last().startsWith(QByteArray::number((kHourSamples - 1) / 100) + ".99,"));
    }

    void cancelLeavesNoFile() {
        QWidget window;
        window.show();
        app::CsvExportRunner runner(&window, nullptr);
        QSignalSpy ended(&runner, &app::CsvExportRunner::ended);
        // The worker held at its first row until Cancel was clicked: whatever the speed.
        std::atomic<bool> held{false};
        QSemaphore release;
        connect(
            &runner.job(), &session::SessionExportJob::progressed, &runner.job(),
            [&] {
                if (!held.exchange(true)) {
                    release.acquire();
                }
            },
            Qt::DirectConnection);
        const QString out = dir_.filePath("cancelled.csv");
        const QStringList before = QDir(dir_.path()).entryList(QDir::Files);
        QVERIFY(runner.start(hour_, out, session::SampleRange::all()));
        QTRY_VERIFY(held.load());
        auto* cancel = runner.progress()->findChild<QPushButton*>();
        QVERIFY(cancel && cancel->isVisible());
        cancel->click();
        release.release();
        QVERIFY(ended.wait(60000));
        QVERIFY2(ended.first().at(0).toString().startsWith("Export cancelled"),
                 qPrintable(ended.first().at(0).toString()));
        QVERIFY(!QFile::exists(out));
        QCOMPARE(QDir(dir_.path()).entryList(QDir::Files), before); // no temporary file
    }

    void replayExportsTheShownRange() {
        const QString path = dir_.filePath("minute.db");
        test::SessionSpec s;
        s.steps = 12;
        s.samplesPerStep = 500; // 60 s
        test::writeSession(path, s);
        app::ReplayWindow replay(path, robot::paperRobot());
        replay.show();
        QVERIFY(QTest::qWaitForWindowExposed(&replay));
        replay.player().seek(41.0); // the replay's clock is the robot's: 1 + session time
        // The plots show [t - window, t] on the robot's clock.
        const double window = replay.plots()->timeWindow();
        QwtPlot* plot = replay.plots()->zmpPlot();
        QTRY_VERIFY_WITH_TIMEOUT(
            std::abs(plot->axisScaleDiv(QwtPlot::xBottom).upperBound() - 41.0) < 0.02, 20000);
        const QwtScaleDiv axis = plot->axisScaleDiv(QwtPlot::xBottom);
        int first = -1;
        int last = -1;
        for (int i = 0; i < 6000; ++i) {
            const double t = 1.0 + 0.01 * i;
            if (t >= axis.lowerBound() && t <= axis.upperBound()) {
                first = first < 0 ? i : first;
                last = i;
            }
        }
        QVERIFY(first > 0 && last > first);
        QVERIFY(std::abs((last - first) * 0.01 - window) < 0.05);

        auto* runner = replay.findChild<app::CsvExportRunner*>();
        QVERIFY(runner);
        QSignalSpy ended(runner, &app::CsvExportRunner::ended);
        auto* action = replay.findChild<QAction*>("actionExportShownCsv");
        QVERIFY(action);
        action->trigger();
        const QString out = dir_.filePath("shown.csv");
        QVERIFY(chooseFile(out));
        QVERIFY(ended.wait(60000));
        const auto csv = lines(out);
        QCOMPARE(csv.size(), last - first + 2);
        QCOMPARE(csv.at(1).left(csv.at(1).indexOf(',')).toDouble(), 0.01 * first);
        QCOMPARE(csv.last().left(csv.last().indexOf(',')).toDouble(), 0.01 * last);
        // The plots too, from the replay's File menu.
        QVERIFY(replay.findChild<QMenu*>("replayFileMenu")
                    ->actions()
                    .contains(replay.plots()->exporter()->action()));
    }

    void theShownRangeOfAWholeWalkIsTheWholeSession() {
        // A real walk of the simulator (lock-step), recorded by the live loop: its first sample
        // is stamped at robot time 0.01 s, and the plots' left bound, 0.01 + 20 - 20 in
        // doubles, lies a rounding after it (finding 9b: the export began at the second).
        const QString path = dir_.filePath("walk.db");
        const QString failed = test::recordPlainWalk(path, 2);
        QVERIFY2(failed.isEmpty(), qPrintable(failed));
        session::SessionReader reader(path.toStdString(), session::SessionReader::Depth::Full);
        std::ostringstream whole;
        const std::size_t samples =
            session::exportSamplesCsv(reader, session::SampleRange::all(), whole);
        QVERIFY(samples > 100);

        app::ReplayWindow replay(path, robot::paperRobot());
        replay.show();
        QVERIFY(QTest::qWaitForWindowExposed(&replay));
        QSignalSpy played(&replay.player(), &session::ReplayPlayer::finished);
        QVERIFY(replay.player().setSpeed(session::ReplayPlayer::kMaxSpeed));
        replay.player().play(); // to the end, as the operator did
        QVERIFY(played.wait(120000));
        // The plots show the whole walk: every sample is on them.
        QCOMPARE(replay.history().size(), samples);
        const QwtScaleDiv axis = replay.plots()->zmpPlot()->axisScaleDiv(QwtPlot::xBottom);
        QVERIFY(axis.upperBound() >= replay.history().latestTime());
        QVERIFY(axis.lowerBound() - replay.history().earliestTime() < 1e-9);

        auto* runner = replay.findChild<app::CsvExportRunner*>();
        QVERIFY(runner);
        QSignalSpy ended(runner, &app::CsvExportRunner::ended);
        replay.findChild<QAction*>("actionExportShownCsv")->trigger();
        const QString out = dir_.filePath("walk-shown.csv");
        QVERIFY(chooseFile(out));
        QVERIFY(ended.wait(60000));
        QFile f(out);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), QByteArray::fromStdString(whole.str()));
    }
};

QTEST_MAIN(TestSessionExport)
#include "tst_SessionExport.moc"
